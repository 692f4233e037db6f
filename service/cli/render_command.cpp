#include <chrono>
#include <cstdio>
#include <map>
#include <thread>

#include "cli_args.h"
#include "commands.h"
#include "output_file.h"
#include "progress_bar.h"
#include "render_sweep.h"
#include "server/input_limit_flags.h"
#include "server/render_record.h"
#include "spectra/render/film.h"
#include "spectra/render/image.h"
#include "spectra/render/render.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"

namespace spectra::cli {

namespace {

// The `spectra` EXR header attribute: the scene parameters and the render statistics.
std::string stats_json(const std::string& scene_path, const SceneDescription& desc,
                       const RenderResult& r, uint32_t spp) {
  nlohmann::ordered_json record;
  record["scene"] = scene_path;
  service::add_render_counts(record, desc.parameters, spp, r.stats);
  record["seconds"] = r.stats.seconds;
  return service::render_record_text(record);
}

std::string replace_extension(const std::string& path, const std::string& ext) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + ext;
  return path.substr(0, dot) + ext;
}

}  // namespace

int render_command(int argc, char** argv) {
  ArgReader args(argc, argv, 2);
  std::string scene_path, out_path;
  std::map<std::string, std::string> defines;
  RenderSettings settings;
  int spectral_bins = -1;
  double exposure = 0;
  std::string root_dir;  // --root: the folder the scene's files may come from; "": the scene's
  RenderSweepOptions sweep;  // with --sweep: -o names a folder
  bool max_film_bytes_given = false;
  InputLimits limits;  // the defaults, or what the input limit flags set
  bool limits_given = false;
  while (!args.done()) {
    const std::string a = args.next();
    if (a == "--sweep") {
      sweep.axes.push_back(parse_sweep_arg(args.value_of(a)));
    } else if (a == "--zip") {
      sweep.zip = true;
    } else if (a == "--max-film-bytes") {
      sweep.max_film_bytes = uint64_t(parse_integer(a, args.value_of(a), 1 << 20, 1LL << 50));
      max_film_bytes_given = true;
    } else if (a == "-D") {
      defines.insert(parse_define(args.value_of(a)));
    } else if (a.rfind("-D", 0) == 0 && a.size() > 2) {
      defines.insert(parse_define(a.substr(2)));
    } else if (a == "--spp") {
      settings.spp = uint32_t(parse_integer(a, args.value_of(a), 1, 1 << 24));
    } else if (a == "-t" || a == "--threads") {
      settings.threads = int(parse_integer(a, args.value_of(a), 1, 4096));
    } else if (a == "--seed") {
      settings.seed = uint64_t(parse_integer(a, args.value_of(a), 0, (1LL << 62)));
    } else if (a == "--spectral-bins") {
      spectral_bins = int(parse_integer(a, args.value_of(a), 1, 470));
    } else if (a == "--exposure") {
      exposure = parse_number(a, args.value_of(a), -64, 64);
    } else if (a == "-o" || a == "--output") {
      out_path = args.value_of(a);
    } else if (a == "--root") {
      root_dir = args.value_of(a);
    } else if (const service::InputLimitFlag* f = service::find_input_limit_flag(a); f) {
      // The serve command's input limits, for a local scene that needs more (a large texture).
      f->set(limits, parse_integer(a, args.value_of(a), f->min, f->max));
      limits_given = true;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + a + "'");
    } else if (scene_path.empty()) {
      scene_path = a;
    } else {
      throw UsageError("more than one scene given ('" + scene_path + "', '" + a + "')");
    }
  }
  if (scene_path.empty()) throw UsageError("no scene file given");
  if (limits_given && !sweep.axes.empty()) throw UsageError("the input limit flags go with a single render, not --sweep");
  if (sweep.axes.empty() && (sweep.zip || max_film_bytes_given))
    throw UsageError("--zip and --max-film-bytes go with --sweep");
  if (!sweep.axes.empty()) {
    if (out_path.empty()) throw UsageError("no output folder given (-o DIR)");
    sweep.scene = scene_path;
    sweep.root = root_dir;
    sweep.out_dir = out_path;
    sweep.defines = defines;
    sweep.settings = settings;
    sweep.spectral_bins = spectral_bins;
    sweep.exposure = exposure;
    return render_sweep(sweep);
  }
  if (out_path.empty()) throw UsageError("no output given (-o OUT.exr)");
  check_exr_output_name("-o", out_path);
  const std::string png_path = replace_extension(out_path, ".png");
  const std::string spectral_path = replace_extension(out_path, ".spectral.exr");
  for (const std::string& path : {out_path, png_path, spectral_path}) check_replaceable(path);

  // The scene setup every render (and every sweep point) pays, timed apart from the render.
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  auto phase = Clock::now();
  const SceneDescription desc = load_scene_description(scene_path, defines, root_dir, limits);
  const double load_seconds = seconds_since(phase);
  for (const std::string& w : desc.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  phase = Clock::now();
  const auto scene = build_scene(desc);
  const double build_seconds = seconds_since(phase);
  for (const std::string& w : scene->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (spectral_bins > 0) scene->film.spectral_bins = spectral_bins;

  const uint32_t spp = settings.spp ? settings.spp : scene->sampler.sample_count;
  ProgressBar bar("rendering");
  const RenderResult result = render(*scene, settings, [&](int done, int total) { bar.update(done, total); });
  bar.finish();

  const std::map<std::string, std::string> attributes = {{"spectra", stats_json(scene_path, desc, result, spp)}};
  phase = Clock::now();
  try {
    write_replacing(out_path, [&](const std::string& temp) { write_exr(temp, result.image, attributes); });
    write_replacing(png_path, [&](const std::string& temp) { write_png_preview(temp, result.image, float(exposure)); });
    if (scene->film.spectral_bins > 0)
      write_replacing(spectral_path, [&](const std::string& temp) {
        write_spectral_exr(temp, result.image, result.spectral, scene->film.spectral_bins, attributes);
      });
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "spectra render: cannot write the output: %s\n", e.what());
    return 2;
  }
  const double write_seconds = seconds_since(phase);
  const int threads = settings.threads > 0 ? settings.threads : int(std::thread::hardware_concurrency());
  std::printf("%s: %dx%d, %u spp, %.3f s, %.3f Msamples/s, %.2f Mrays/s, %lld NaN/Inf samples, %llu split paths, %d threads -> %s\n",
              scene_path.c_str(), scene->film.width, scene->film.height, spp, result.stats.seconds,
              result.stats.msamples_per_second(), result.stats.seconds > 0 ? result.stats.rays / result.stats.seconds * 1e-6 : 0.0,
              (long long)result.stats.invalid_samples, (unsigned long long)result.stats.secondary_terminated,
              threads, out_path.c_str());
  std::printf("setup: load %.4f s, build %.4f s (BVH %.4f s), write %.4f s\n", load_seconds, build_seconds,
              scene->bvh_build_seconds, write_seconds);
  return 0;
}

}  // namespace spectra::cli
