#pragma once
// Every point of a sweep loaded and built before anything renders, so that bad input is refused
// up front and not found half-way through: the service's SubmitSweep and `spectra sweep plan`.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "server/scene_reuse.h"
#include "server/service_limits.h"
#include "server/sweep.h"
#include "spectra/v1/render.pb.h"

namespace spectra::service {

// Loads and builds the points in order, as their first render would (points that share
// geometry rebuild only their materials, in `scenes`), and checks each built scene against
// `limits`. `between_steps(points_done)` runs before each load and each build and may throw to
// stop (a client gone, a time limit). A bad point is a ServiceError (scene_refusal:
// INVALID_ARGUMENT, or RESOURCE_EXHAUSTED naming an input limit) whose message went through
// `shown` (which hides server paths; may be empty) and names the point when there are several.
void validate_sweep_points(SceneReuse& scenes, const std::string& scene_path, const std::string& sandbox_dir,
                           const std::vector<SweepPoint>& points, const v1::RenderSettings& settings,
                           const ServiceLimits& limits, const std::function<void(size_t)>& between_steps,
                           const std::function<std::string(const std::string&)>& shown);

}  // namespace spectra::service
