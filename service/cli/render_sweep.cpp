#include "render_sweep.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "manifest.h"
#include "png_rgb8.h"
#include "progress_bar.h"
#include "server/render_record.h"
#include "server/scene_reuse.h"
#include "server/sha256.h"
#include "server/text_file.h"
#include "server/sweep.h"
#include "spectra/render/image.h"
#include "spectra/render/one_pass_sweep.h"
#include "spectra/render/scene_builder.h"
#include "sweep_summary.h"

namespace spectra::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The scene's overrides at one point: the -D values and the point's own.
std::map<std::string, std::string> overrides_of(const RenderSweepOptions& o, const service::SweepPoint& point) {
  std::map<std::string, std::string> d = o.defines;
  for (const auto& [name, value] : point) d[name] = value;
  return d;
}

struct Rendered {
  RenderResult result;
  double seconds = 0;  // build and render of this point; a one-pass sweep's share of its pass
  bool reused_geometry = false;
};

}  // namespace

int render_sweep(const RenderSweepOptions& o) {
  for (const SweepArg& axis : o.axes)
    if (o.defines.count(axis.parameter))
      throw UsageError("parameter '" + axis.parameter + "' is both swept and set with -D");
  const std::vector<service::SweepPoint> points = service::expand_sweep(sweep_message(o.axes, o.zip), o.max_points);
  std::vector<ParameterList> parameters(points.begin(), points.end());
  const std::vector<std::string> exr_names = point_file_names(parameters, ".exr");
  const std::vector<std::string> png_names = point_file_names(parameters, ".png");
  fs::create_directories(o.out_dir);
  for (size_t i = 0; i < points.size(); ++i) {
    check_replaceable((fs::path(o.out_dir) / exr_names[i]).string());
    check_replaceable((fs::path(o.out_dir) / png_names[i]).string());
  }

  const auto start = Clock::now();
  std::vector<SceneDescription> descriptions;
  for (const service::SweepPoint& p : points)
    descriptions.push_back(load_scene_description(o.scene, overrides_of(o, p), o.root));
  for (const std::string& w : descriptions[0].warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());

  // One pass when the points qualify and their films fit the memory limit; else point by point.
  std::vector<Rendered> rendered(points.size());
  OnePassSweep one_pass(std::move(descriptions));
  OnePassDecision decision = one_pass.decision();
  if (decision.one_pass) {
    if (o.spectral_bins > 0) one_pass.film().spectral_bins = o.spectral_bins;
    const uint64_t film_bytes = one_pass_film_bytes(one_pass.film()) * points.size();
    if (film_bytes > o.max_film_bytes)
      throw UsageError("the one-pass sweep's " + std::to_string(points.size()) + " films need " +
                       std::to_string(film_bytes >> 20) + " MiB, over --max-film-bytes (" +
                       std::to_string(o.max_film_bytes >> 20) + " MiB): sweep fewer points, or raise the limit");
    std::printf("one pass: %s\n", decision.reason.c_str());
    ProgressBar bar("rendering " + std::to_string(points.size()) + " points in one pass");
    std::vector<RenderResult> results =
        one_pass.render(o.settings, [&](int done, int total) { bar.update(done, total); });
    bar.finish();
    const double share = seconds_since(start) / double(points.size());
    for (size_t i = 0; i < points.size(); ++i) rendered[i] = {std::move(results[i]), share, i > 0};
  } else {
    std::printf("point by point: %s\n", decision.reason.c_str());
    service::SceneReuse scenes;
    for (size_t i = 0; i < points.size(); ++i) {
      const auto t0 = Clock::now();
      const SceneDescription desc = load_scene_description(o.scene, overrides_of(o, points[i]), o.root);
      const bool reused = scenes.prepare(desc);
      if (o.spectral_bins > 0) scenes.scene().film.spectral_bins = o.spectral_bins;
      ProgressBar bar("point " + std::to_string(i + 1) + "/" + std::to_string(points.size()));
      rendered[i].result = render(scenes.scene(), o.settings, [&](int done, int total) { bar.update(done, total); });
      bar.finish();
      rendered[i].seconds = seconds_since(t0);
      rendered[i].reused_geometry = reused;
    }
  }

  // Each point's EXR (with the `spectra` record) and PNG, then manifest.json and the sheet.
  Manifest manifest;
  manifest.scene = o.scene;
  manifest.spp = o.settings.spp;
  manifest.seed = o.settings.seed;
  manifest.combine = o.zip ? "zip" : "grid";
  manifest.one_pass = decision.one_pass;
  manifest.one_pass_reason = decision.reason;
  std::vector<ContactTile> tiles;
  int64_t invalid = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const RenderResult& r = rendered[i].result;
    invalid += r.stats.invalid_samples;
    nlohmann::ordered_json record;
    record["scene"] = o.scene;
    record["point"] = i;
    service::add_render_counts(record, points[i], o.settings.spp, r.stats);
    record["one_pass"] = decision.one_pass;
    const std::map<std::string, std::string> attributes = {{"spectra", service::render_record_text(record)}};
    const std::string exr = (fs::path(o.out_dir) / exr_names[i]).string();
    const std::string png = (fs::path(o.out_dir) / png_names[i]).string();
    write_replacing(exr, [&](const std::string& temp) { write_exr(temp, r.image, attributes); });
    write_replacing(png, [&](const std::string& temp) { write_png_preview(temp, r.image, float(o.exposure)); });
    manifest.points.push_back({uint32_t(i), parameters[i], exr_names[i], fs::file_size(exr),
                               service::sha256_hex_file(exr), rendered[i].seconds, rendered[i].reused_geometry});
    tiles.push_back({point_label(parameters[i]), decode_png_rgb8(service::read_whole_file(png, "preview"), png)});
  }
  write_sweep_summary(o.out_dir, manifest, tiles, "spectra render");
  std::printf("%s: %zu points %s, %.3f s, %lld NaN/Inf samples -> %s (manifest.json%s)\n", o.scene.c_str(),
              points.size(), decision.one_pass ? "in one pass" : "one by one", seconds_since(start),
              (long long)invalid, o.out_dir.c_str(), manifest.contact_sheet.empty() ? "" : ", contact_sheet.png");
  return 0;
}

}  // namespace spectra::cli
