#pragma once
// The checks of a SubmitSweep request that do not need the job: limits (RESOURCE_EXHAUSTED
// naming the flag), settings and asset names (INVALID_ARGUMENT), and loading one sweep point's
// scene description with the request's resolution override.
#include <string>

#include "server/service_error.h"
#include "server/service_limits.h"
#include "server/sweep.h"
#include "spectra/render/render_scene.h"
#include "spectra/scene/scene_description.h"
#include "spectra/v1/render.pb.h"

namespace spectra::service {

// Request size, spp, resolution override, time budget, spectral bins and output kinds.
void check_request_limits(const v1::SubmitSweepRequest& request, const ServiceLimits& limits);
// The scene file name, "scene.xml" when empty; INVALID_ARGUMENT unless a safe relative path.
std::string checked_scene_name(const v1::SubmitSweepRequest& request);
// INVALID_ARGUMENT for an absolute path, a `..` component, an empty or duplicate name;
// RESOURCE_EXHAUSTED for more files and folders than --max-upload-files.
void check_asset_names(const v1::SubmitSweepRequest& request, const std::string& scene_name,
                       const ServiceLimits& limits);
// A relative path that stays inside its folder: no leading '/', no '..', '.' or empty
// components, no backslash or NUL. Returns the problem, or "" when the name is safe.
std::string relative_path_problem(const std::string& name);

// The point's `$name` values as overrides, with the film width and height of the resolution
// override, loaded within `limits` (the server's --max-* input flags). SceneError for anything
// wrong with the scene.
SceneDescription load_point_description(const std::string& scene_path, const std::string& sandbox_dir,
                                        const SweepPoint& point, const v1::RenderSettings& settings,
                                        const InputLimits& limits);
// A refusal of the core, as the client gets it: RESOURCE_EXHAUSTED naming the flag when it is
// over one of the server's input limits, else INVALID_ARGUMENT.
ServiceError scene_refusal(std::string message);
// The built scene's resolution and sample count against the limits.
void check_scene_limits(const RenderScene& scene, const v1::RenderSettings& settings, const ServiceLimits& limits);
// "thickness_nm=350, temperature=4000"
std::string describe_point(const SweepPoint& point);

}  // namespace spectra::service
