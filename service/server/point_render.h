#pragma once
// One sweep point, from its scene file to its image and files: the rules shared by everything
// that renders points (the service's runners and `spectra sweep run`).
//
//  1. load the point's description: its `$name` values and the request's resolution override,
//     within the input limits (scene_request.h);
//  2. build its scene, or rebuild the previous point's materials (scene_reuse.h);
//  3. set the film's outputs and map spectra.v1.RenderSettings to the core's RenderSettings;
//  4. render;
//  5. write each output kind under a name the caller chooses, EXRs with the `spectra` record.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "server/scene_reuse.h"
#include "server/service_limits.h"
#include "server/sweep.h"
#include "spectra/scene/cancel_token.h"
#include "spectra/render/one_pass_sweep.h"
#include "spectra/render/render.h"
#include "spectra/v1/render.pb.h"

namespace spectra::service {

// The outputs asked for, in request order; RGB_EXR when none.
std::vector<v1::OutputKind> output_kinds(const v1::RenderSettings& settings);
// ".exr", ".spectral.exr" or ".png".
const char* output_extension(v1::OutputKind kind);

struct RenderedPoint {
  RenderResult result;
  bool reused_geometry = false;
  uint32_t spp = 0;       // samples per pixel rendered: the request's, else the scene's
  int spectral_bins = 0;  // of result.spectral
};

struct PointHooks {
  // Between the steps, with the scene built (the service checks its limits here); may throw.
  std::function<void(const RenderScene&)> check_scene;
  ProgressCallback progress;  // per finished tile, from worker threads
};

// Renders `point` of the sweep over `scene_path` (its files under `sandbox_dir`) on the
// calling thread's TBB arena. nullopt when `cancel` was raised before the image was complete:
// it is checked between the steps, inside the scene build and between tiles. SceneError for a
// bad scene; std::runtime_error for what the core or the disk refuse.
std::optional<RenderedPoint> render_point(SceneReuse& scenes, const std::string& scene_path,
                                          const std::string& sandbox_dir, const SweepPoint& point,
                                          const v1::RenderSettings& settings, const InputLimits& limits,
                                          const CancelToken* cancel, const PointHooks& hooks = {});

// The points of a sweep prepared to render in one pass: every point's description loaded as
// render_point loads it, then OnePassSweep (spectra/render/one_pass_sweep.h) built, with the film's
// outputs set. Its decision() says whether they qualify. SceneError, and Cancelled.
std::unique_ptr<OnePassSweep> prepare_one_pass(const std::string& scene_path, const std::string& sandbox_dir,
                                               const std::vector<SweepPoint>& points,
                                               const v1::RenderSettings& settings, const InputLimits& limits,
                                               const CancelToken* cancel);
// Renders a prepared one-pass sweep that qualifies: one RenderedPoint per point, or nullopt
// when `cancel` was raised before the images were complete.
std::optional<std::vector<RenderedPoint>> render_one_pass(const OnePassSweep& sweep, const v1::RenderSettings& settings,
                                                          const CancelToken* cancel, const ProgressCallback& progress);

// Writes output `kind` of a rendered point to `path` (PNG with the request's exposure; EXRs
// with `record` as their `spectra` attribute, render_record.h).
void write_point_output(const std::string& path, v1::OutputKind kind, const RenderedPoint& point,
                        const v1::RenderSettings& settings, const std::string& record);

}  // namespace spectra::service
