#include "spectra/render/one_pass_sweep.h"

#include <optional>

#include "render/one_pass/one_pass_integrator.h"
#include "render/one_pass/sampling_probe.h"
#include "render/one_pass/sweep_points.h"
#include "render/render_tiles.h"
#include "spectra/render/integrator.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_files.h"

namespace spectra {

namespace {

OnePassDecision no(std::string reason) { return {false, std::move(reason)}; }

// The materials `scene` holds now, as one point's.
PointMaterials materials_of(const RenderScene& scene) {
  PointMaterials m;
  for (const auto& shape : scene.shapes()) {
    m.shape_bsdfs.push_back(shape->bsdf);
    m.shape_emitters.push_back(shape->emitter);
  }
  m.emitters = scene.emitters();
  return m;
}

// Point k's objects where its keys differ from point 0's, point 0's where they are equal, so
// that SweepPoints sees what varies.
PointMaterials share_unchanged(const PointMaterials& first, const MaterialKeys& first_keys, PointMaterials mine,
                               const MaterialKeys& my_keys) {
  for (size_t i = 0; i < mine.shape_bsdfs.size(); ++i) {
    if (my_keys.shape_bsdfs[i] == first_keys.shape_bsdfs[i]) mine.shape_bsdfs[i] = first.shape_bsdfs[i];
    if (my_keys.shape_emitters[i] == first_keys.shape_emitters[i]) mine.shape_emitters[i] = first.shape_emitters[i];
  }
  for (size_t e = 0; e < mine.emitters.size(); ++e)
    if (my_keys.emitters[e] == first_keys.emitters[e]) mine.emitters[e] = first.emitters[e];
  // An area emitter is both a shape's and one of emitters(): keep the two the same object.
  for (size_t i = 0, e = 0; i < mine.shape_emitters.size(); ++i)
    if (mine.shape_emitters[i]) {
      while (e < mine.emitters.size() && mine.emitters[e] != mine.shape_emitters[i] &&
             mine.emitters[e] != first.shape_emitters[i])
        ++e;
      if (e < mine.emitters.size()) mine.emitters[e] = mine.shape_emitters[i];
    }
  return mine;
}

std::string shape_name(const RenderScene& scene, int shape) {
  const Shape& s = *scene.shapes()[size_t(shape)];
  return s.id.empty() ? "shape " + std::to_string(shape) + " (" + s.to_string() + ")" : "shape '" + s.id + "'";
}

}  // namespace

OnePassDecision decide_one_pass(const std::vector<SceneDescription>& points) {
  if (points.empty()) return no("the sweep has no points");
  if (points.size() == 1) return {true, "a single point"};
  for (const auto& child : points[0].root->children)
    if (child->category == "shape" && child->type == "shapegroup")
      return no("the scene has a shapegroup, whose shapes the one-pass sweep does not follow, so each point renders on its own");
  const std::string key = geometry_key(points[0]);
  const std::vector<std::string> files = referenced_files(points[0]);
  for (size_t k = 1; k < points.size(); ++k) {
    if (geometry_key(points[k]) != key)
      return no("point " + std::to_string(k) +
                " changes more than BSDF and emitter values (geometry, the camera, the film, the sampler or "
                "the integrator), so each point renders on its own");
    if (referenced_files(points[k]) != files || points[k].files_read != points[0].files_read)
      return no("point " + std::to_string(k) + " reads other files than point 0, so each point renders on its own");
  }
  return {true, "every point differs only in BSDF and emitter values"};
}

uint64_t one_pass_film_bytes(const FilmSettings& film) {
  // Film accumulators: X, Y, Z, weight in double and the spectral bins in float, per pixel (the
  // tiles' filter margins add a little); the developed RGB image; the spectral image.
  const uint64_t pixels = uint64_t(std::max(film.width, 0)) * uint64_t(std::max(film.height, 0));
  return pixels * (4 * sizeof(double) + 3 * sizeof(float) + 2 * sizeof(float) * uint64_t(film.spectral_bins));
}

OnePassSweep::OnePassSweep(std::vector<SceneDescription> points, const CancelToken* cancel)
    : point_count_(points.size()) {
  decision_ = decide_one_pass(points);
  if (!decision_.one_pass) return;
  scene_ = build_scene(points[0], cancel);
  integrator_ = scene_->integrator->one_pass();
  if (!integrator_) {
    decision_ = no("the integrator " + scene_->integrator->to_string() +
                   " has no one-pass form, so each point renders on its own");
    return;
  }
  std::vector<PointMaterials> materials{materials_of(*scene_)};
  const MaterialKeys first_keys = material_keys(points[0]);
  for (size_t k = 1; k < points.size(); ++k) {
    if (cancel && cancel->cancelled()) throw Cancelled();
    const MaterialKeys keys = material_keys(points[k]);
    rebuild_materials(*scene_, points[k]);
    materials.push_back(share_unchanged(materials[0], first_keys, materials_of(*scene_), keys));
  }
  scene_->replace_materials(materials[0].shape_bsdfs, materials[0].shape_emitters, materials[0].emitters);
  points_ = std::make_unique<SweepPoints>(*scene_, std::move(materials));
  for (int s = 0; s < int(scene_->shapes().size()); ++s) {
    if (points_->bsdf_varies(s)) {
      const std::string why = bsdf_sampling_difference(*points_, s);
      if (!why.empty()) {
        decision_ = no("the BSDF of " + shape_name(*scene_, s) + ": " + why);
        return;
      }
    }
  }
  for (int e = 0; e < int(scene_->emitters().size()); ++e) {
    if (points_->emitter_varies(e)) {
      const std::string why = emitter_sampling_difference(*points_, *scene_, e);
      if (!why.empty()) {
        decision_ = no("emitter " + std::to_string(e) + " (" + scene_->emitters()[size_t(e)]->to_string() + "): " + why);
        return;
      }
    }
  }
}

OnePassSweep::~OnePassSweep() = default;

std::vector<RenderResult> OnePassSweep::render(const RenderSettings& settings, const ProgressCallback& progress,
                                               const CancelToken* cancel) const {
  if (!decision_.one_pass || !points_) throw std::logic_error("OnePassSweep::render: " + decision_.reason);
  std::deque<Film> films;
  for (int k = 0; k < points_->count(); ++k) films.emplace_back(scene_->film);
  // The samples every point shares go to one more film, which each point's film adds: with one
  // point there is nothing to share.
  std::optional<Film> shared;
  if (points_->count() > 1) {
    shared.emplace(scene_->film);
    for (Film& film : films) film.add_shared(*shared);
  }
  const RenderStats stats = render_tiles(
      *scene_, settings, films, shared ? &*shared : nullptr,
      [&](const Ray* rays, SampledWavelengths* w, Sampler* const* samplers, int count, SampledSpectrum* L, bool* same,
          PathStats& ps) { integrator_->Li_packet(*scene_, *points_, rays, w, samplers, count, L, same, ps); },
      progress, cancel);
  std::vector<RenderResult> results;
  for (const Film& film : films) results.push_back(develop_result(film, stats));
  return results;
}

}  // namespace spectra
