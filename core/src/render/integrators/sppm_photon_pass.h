#pragma once
// One photon of `sppm`'s photon pass (Hachisuka & Jensen 2009 §4.2; pbrt-v4's SPPMIntegrator,
// "Trace photons and accumulate contributions"): it leaves an emitter chosen uniformly
// (Emitter::sample_emission, as `ptracer`'s light paths do) at the pass's wavelengths and is
// scattered in the adjoint form (light_paths.h) until Russian roulette, max_depth or the scene
// ends it. Every vertex after the first on a surface with a smooth lobe is recorded for the
// visible points to gather; the first is direct light, which the camera pass's light sample
// already has.
#include <cstdint>
#include <vector>

#include "render/integrators/photon_grid.h"
#include "render/integrators/sppm_pixel.h"
#include "spectra/emitters/emitted_ray.h"
#include "spectra/render/integrator.h"
#include "spectra/render/render_scene.h"
#include "spectra/render/sampler.h"

namespace spectra {

// Traces one photon with `sampler` (started at its stream), appending its records to `out`;
// a record whose flux or position is not finite is counted in `invalid` instead.
void trace_photon(const RenderScene& scene, const BoundingSphere& sphere, const SppmParameters& params,
                  const SampledWavelengths& pass, Sampler& sampler, std::vector<PhotonRecord>& out, int64_t& invalid,
                  PathStats& stats);

}  // namespace spectra
