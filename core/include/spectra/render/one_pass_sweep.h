#pragma once
// One-pass sweeps: every point of a parameter sweep rendered from the same camera paths, when
// the points differ only in the values of BSDFs and emitters (a film's thickness or index, a
// base's index or reflectance, a blackbody's temperature, an emitter's scale), not in geometry,
// the camera, the film, the sampler, the integrator, the files read or the set of lobes. The
// paths' directions do not depend on those values, only their weights do, so one path carries
// each point's own estimate (core/src/render/one_pass/one_pass_path.cpp says how, and why each point
// stays unbiased). A point costs one film; the rest of the work is shared.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "spectra/scene/cancel_token.h"
#include "spectra/render/render.h"
#include "spectra/render/render_scene.h"
#include "spectra/scene/scene_description.h"

namespace spectra {

struct OnePassDecision {
  bool one_pass = false;
  std::string reason;  // why, in a sentence a user can act on
};

// From the descriptions alone (cheap, nothing built): the points must have equal geometry
// keys (scene_builder.h) and read the same files. A single point qualifies.
OnePassDecision decide_one_pass(const std::vector<SceneDescription>& points);

// Memory one point's film takes in a one-pass sweep (accumulators and developed image), bytes.
uint64_t one_pass_film_bytes(const FilmSettings& film);

class OnePassIntegrator;
class SweepPoints;

class OnePassSweep {
 public:
  // Builds points[0]'s scene once (its geometry, camera, film and sampler serve every point)
  // and every point's BSDFs and emitters, sharing those that do not change. Throws SceneError
  // for a point that does not build, naming its file:line, and Cancelled. When the points do not
  // qualify (decide_one_pass, an integrator without a one-pass form, a varying BSDF whose lobes
  // or delta directions change, a varying emitter whose samples move), decision() says why,
  // and render() must not be called.
  explicit OnePassSweep(std::vector<SceneDescription> points, const CancelToken* cancel = nullptr);
  ~OnePassSweep();

  const OnePassDecision& decision() const { return decision_; }
  const RenderScene& scene() const { return *scene_; }
  // The film every point's film is made from, which the caller may change before render()
  // (its spectral bins, say).
  FilmSettings& film() { return scene_->film; }
  size_t point_count() const { return point_count_; }

  // One result per point, in order; the statistics are the shared pass's, the invalid sample
  // count each film's own. Progress and cancellation as render().
  std::vector<RenderResult> render(const RenderSettings& settings, const ProgressCallback& progress = {},
                                   const CancelToken* cancel = nullptr) const;

 private:
  OnePassDecision decision_;
  size_t point_count_ = 0;
  std::unique_ptr<RenderScene> scene_;
  std::unique_ptr<SweepPoints> points_;
  std::unique_ptr<OnePassIntegrator> integrator_;
};

}  // namespace spectra
