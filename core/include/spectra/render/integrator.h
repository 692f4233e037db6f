#pragma once
// Integrators estimate the radiance arriving along a camera ray at the path's hero wavelengths.
#include <cstdint>
#include <memory>
#include <string>

#include "spectra/math/ray.h"
#include "spectra/render/render.h"
#include "spectra/color/sampled_spectrum.h"
#include "spectra/color/sampled_wavelengths.h"

namespace spectra {

class RenderScene;
class Sampler;
class OnePassIntegrator;

// Per-thread counters, summed into the render statistics.
struct PathStats {
  uint64_t rays = 0;                 // intersection + shadow rays traced
  uint64_t secondary_terminated = 0; // paths whose secondary wavelengths were dropped
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual SampledSpectrum Li(const RenderScene& scene, const Ray& ray, SampledWavelengths& w,
                             Sampler& sampler, PathStats& stats) const = 0;
  // Li for `count` ≤ kRayPacketSize camera rays at once, each with its own wavelengths and
  // sampler, into L[0..count). Each result is the one Li gives for that ray and sampler; the
  // default calls Li for each.
  virtual void Li_packet(const RenderScene& scene, const Ray* rays, SampledWavelengths* w, Sampler* const* samplers,
                         int count, SampledSpectrum* L, PathStats& stats) const {
    for (int i = 0; i < count; ++i) L[i] = Li(scene, rays[i], w[i], *samplers[i], stats);
  }
  virtual std::string to_string() const = 0;
  // An integrator whose paths start at the emitters (the particle tracer) makes the whole image
  // itself: render() calls this instead of its tile loop over camera rays, and takes `out` when it
  // returns true. The camera-ray integrators return false.
  virtual bool render_image(const RenderScene& /*scene*/, const RenderSettings& /*settings*/,
                            const ProgressCallback& /*progress*/, const CancelToken* /*cancel*/,
                            RenderResult& /*out*/) const {
    return false;
  }
  // The work a render asks for, in samples per pixel of a path tracer (each about one camera or
  // light path per pixel), for limits such as the service's --max-spp: `spp` for the path
  // integrators, more for an integrator whose own parameters set its work (sppm's iterations and
  // photons per iteration). `pixels` is the film's.
  virtual uint64_t work_in_spp(uint64_t spp, uint64_t /*pixels*/) const { return spp; }
  // The form that renders all points of a one-pass sweep together (core/src/render/one_pass/), or null
  // when this integrator has none (such a sweep renders point by point).
  virtual std::unique_ptr<OnePassIntegrator> one_pass() const;
};

// `path`: unidirectional path tracing with next-event estimation and multiple importance
// sampling (power heuristic), Mitsuba 3's semantics.
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
std::unique_ptr<Integrator> make_path_integrator(int max_depth, int rr_depth, bool hide_emitters);

// `direct`: direct illumination only, by MIS of emitter and BSDF sampling.
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
std::unique_ptr<Integrator> make_direct_integrator(int emitter_samples, int bsdf_samples,
                                                   bool hide_emitters);

// `ptracer`: particle tracing (light tracing), Mitsuba 3's plugin and parameters. Paths start at
// the emitters and every vertex that is not on a delta-only surface connects to the camera and
// splats to the film (core/src/render/integrators/ptracer.cpp). Sees what reaches the camera
// from a diffuse or glossy surface or an emitter: caustics on diffuse surfaces, but not a
// caustic seen through glass or in a mirror, nor a point light itself.
// | parameter | type    | default | meaning                                                      |
// |-----------|---------|---------|--------------------------------------------------------------|
// | max_depth | integer | -1      | longest path in segments, light to camera; -1: no limit      |
// | rr_depth  | integer | 5       | path length from which Russian roulette may end paths        |
// | hide_emitters | boolean | false | emitters seen directly by the camera appear black          |
// | samples_per_pass | integer | -1 | light paths per pixel in each pass; -1: one pass          |
//
//   <integrator type="ptracer"><integer name="max_depth" value="8"/></integrator>
std::unique_ptr<Integrator> make_ptracer_integrator(int max_depth, int rr_depth, bool hide_emitters,
                                                    int samples_per_pass);

// `sppm`: stochastic progressive photon mapping (Hachisuka & Jensen 2009, as pbrt-v4's), for
// caustics seen through glass or in mirrors (core/src/render/integrators/sppm.cpp, which states
// its estimator). Counts −1 take their defaults (one photon per pixel; the sampler's sample
// count of iterations); initial_radius 0 is derived per pixel from the scene (two pixel
// footprints at its first visible point).
// | parameter | type | default | meaning |
// |-----------|------|---------|---------|
// | photons_per_iteration | integer | -1 | photons traced per iteration; -1: one per pixel |
// | iterations | integer | -1 | camera and photon passes; -1: the sampler's sample_count |
// | initial_radius | float | 0 | gather radius each pixel starts with, scene units; 0: derived |
// | max_depth | integer | -1 | longest path in segments, light to camera; -1: no limit |
// | rr_depth  | integer | 5  | path length from which Russian roulette may end paths |
// | alpha     | float   | 2/3 | fraction of each iteration's photons kept as the radius shrinks |
//
//   <integrator type="sppm"><integer name="photons_per_iteration" value="200000"/></integrator>
std::unique_ptr<Integrator> make_sppm_integrator(int64_t photons_per_iteration, int64_t iterations,
                                                 float initial_radius, int max_depth, int rr_depth, float alpha);

}  // namespace spectra
