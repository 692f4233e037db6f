#pragma once
// `max_depth` and `rr_depth`, as Mitsuba 3's path-length-limited integrators (`path`, `ptracer`)
// take them: max_depth −1 (no limit) or at least 1, rr_depth at least 1, both within int (the
// integrators count in int; a larger value is refused rather than silently changed). A bad value
// is a SceneError naming the parameter at its file:line.
#include "spectra/scene/scene_description.h"

namespace spectra {

struct DepthParameters {
  int max_depth;  // −1: no limit
  int rr_depth;
};

DepthParameters read_depth_parameters(const SceneNode& node);

}  // namespace spectra
