#pragma once
// Integrators estimate the radiance arriving along a camera ray at the path's hero wavelengths.
#include <cstdint>
#include <memory>
#include <string>

#include "spectra/math/ray.h"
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

}  // namespace spectra
