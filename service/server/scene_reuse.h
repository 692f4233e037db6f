#pragma once
// The scene that the points of one sweep share. A point whose description has the previous
// point's geometry (the same geometry_key) keeps its shapes and BVH and rebuilds only its
// materials and emitters; any other point builds afresh, after the old BVH is freed.
#include <memory>

#include "spectra/scene/cancel_token.h"
#include "spectra/render/render_scene.h"
#include "spectra/scene/scene_description.h"

namespace spectra::service {

class SceneReuse {
 public:
  // The scene for `desc`, built or rebuilt. Returns whether an earlier point's geometry was
  // kept; a scene handed over by adopt_validated() counts as no earlier point (render.proto's
  // reused_geometry). SceneError for a bad scene; Cancelled when `cancel` stops the build, and
  // then nothing is kept.
  bool prepare(const SceneDescription& desc, const CancelToken* cancel = nullptr);

  RenderScene& scene() { return *scene_; }
  bool empty() const { return !scene_; }
  void release() { scene_.reset(); }
  // Takes over the last scene that validating a sweep built, so that the first point need not
  // build it again.
  void adopt_validated(SceneReuse&& validated);

 private:
  std::unique_ptr<RenderScene> scene_;
  bool from_a_point_ = false;
};

}  // namespace spectra::service
