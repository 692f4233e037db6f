#include "server/point_render.h"

#include <algorithm>

#include "server/scene_request.h"
#include "spectra/render/film.h"
#include "spectra/render/image.h"

namespace spectra::service {

namespace {

// The film writes spectral bins only for a spectral output: render() reads them from the
// built scene's film, so they are set there, per point (a rebuilt scene keeps its film).
void select_film_outputs(FilmSettings& film, const v1::RenderSettings& settings) {
  const std::vector<v1::OutputKind> kinds = output_kinds(settings);
  if (std::find(kinds.begin(), kinds.end(), v1::SPECTRAL_EXR) == kinds.end()) {
    film.spectral_bins = 0;
  } else if (film.spectral_bins == 0) {
    film.spectral_bins = settings.spectral_bins() ? int(settings.spectral_bins()) : 16;
  }
}

RenderSettings core_settings(const v1::RenderSettings& settings) {
  RenderSettings rs;
  rs.spp = settings.spp();
  if (settings.has_seed()) rs.seed = settings.seed();
  rs.threads = 0;  // the arena the caller runs in
  return rs;
}

}  // namespace

std::vector<v1::OutputKind> output_kinds(const v1::RenderSettings& settings) {
  std::vector<v1::OutputKind> kinds;
  for (int k : settings.outputs())
    if (k != v1::OUTPUT_KIND_UNSPECIFIED) kinds.push_back(v1::OutputKind(k));
  if (kinds.empty()) kinds.push_back(v1::RGB_EXR);
  return kinds;
}

const char* output_extension(v1::OutputKind kind) {
  return kind == v1::SPECTRAL_EXR ? ".spectral.exr" : kind == v1::PNG_PREVIEW ? ".png" : ".exr";
}

std::optional<RenderedPoint> render_point(SceneReuse& scenes, const std::string& scene_path,
                                          const std::string& sandbox_dir, const SweepPoint& point,
                                          const v1::RenderSettings& settings, const InputLimits& limits,
                                          const CancelToken* cancel, const PointHooks& hooks) {
  const auto stopped = [cancel] { return cancel && cancel->cancelled(); };
  if (stopped()) return std::nullopt;
  const SceneDescription desc = load_point_description(scene_path, sandbox_dir, point, settings, limits);
  if (stopped()) return std::nullopt;  // before the BVH build
  RenderedPoint out;
  try {
    out.reused_geometry = scenes.prepare(desc, cancel);
  } catch (const Cancelled&) {
    return std::nullopt;
  }
  RenderScene& scene = scenes.scene();
  if (hooks.check_scene) hooks.check_scene(scene);
  if (stopped()) return std::nullopt;
  select_film_outputs(scene.film, settings);
  out.result = render(scene, core_settings(settings), hooks.progress, cancel);
  if (out.result.stats.cancelled || stopped()) return std::nullopt;
  out.spp = settings.spp() ? settings.spp() : scene.sampler.sample_count;
  out.spectral_bins = scene.film.spectral_bins;
  return out;
}

std::unique_ptr<OnePassSweep> prepare_one_pass(const std::string& scene_path, const std::string& sandbox_dir,
                                               const std::vector<SweepPoint>& points,
                                               const v1::RenderSettings& settings, const InputLimits& limits,
                                               const CancelToken* cancel) {
  std::vector<SceneDescription> descriptions;
  for (const SweepPoint& point : points) {
    if (cancel && cancel->cancelled()) throw Cancelled();
    descriptions.push_back(load_point_description(scene_path, sandbox_dir, point, settings, limits));
  }
  auto sweep = std::make_unique<OnePassSweep>(std::move(descriptions), cancel);
  if (sweep->decision().one_pass) select_film_outputs(sweep->film(), settings);
  return sweep;
}

std::optional<std::vector<RenderedPoint>> render_one_pass(const OnePassSweep& sweep, const v1::RenderSettings& settings,
                                                          const CancelToken* cancel, const ProgressCallback& progress) {
  std::vector<RenderResult> results = sweep.render(core_settings(settings), progress, cancel);
  if (cancel && cancel->cancelled()) return std::nullopt;
  std::vector<RenderedPoint> points(results.size());
  for (size_t i = 0; i < results.size(); ++i) {
    if (results[i].stats.cancelled) return std::nullopt;
    points[i].result = std::move(results[i]);
    points[i].reused_geometry = i > 0;
    points[i].spp = settings.spp() ? settings.spp() : sweep.scene().sampler.sample_count;
    points[i].spectral_bins = sweep.scene().film.spectral_bins;
  }
  return points;
}

void write_point_output(const std::string& path, v1::OutputKind kind, const RenderedPoint& point,
                        const v1::RenderSettings& settings, const std::string& record) {
  const std::map<std::string, std::string> attributes = {{"spectra", record}};
  if (kind == v1::PNG_PREVIEW) write_png_preview(path, point.result.image, settings.exposure_stops());
  else if (kind == v1::SPECTRAL_EXR)
    write_spectral_exr(path, point.result.image, point.result.spectral, point.spectral_bins, attributes);
  else write_exr(path, point.result.image, attributes);
}

}  // namespace spectra::service
