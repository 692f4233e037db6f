#include "server/scene_reuse.h"

#include "spectra/render/scene_builder.h"

namespace spectra::service {

bool SceneReuse::prepare(const SceneDescription& desc, const CancelToken* cancel) {
  bool reused = false;
  if (scene_ && scene_->geometry_key == geometry_key(desc)) {
    rebuild_materials(*scene_, desc);
    reused = from_a_point_;
  } else {
    scene_.reset();  // free the old BVH before building the next
    scene_ = build_scene(desc, cancel);
  }
  from_a_point_ = true;
  return reused;
}

void SceneReuse::adopt_validated(SceneReuse&& validated) {
  scene_ = std::move(validated.scene_);
  from_a_point_ = false;
}

}  // namespace spectra::service
