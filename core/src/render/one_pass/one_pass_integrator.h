#pragma once
// The form of an integrator that renders every point of a one-pass sweep from the same paths
// (one_pass_sweep.h): each path makes its sampling decisions once, and carries each point's own
// throughput f_k / pdf to each point's own estimate.
#include <memory>

#include "spectra/render/integrator.h"

namespace spectra {

class SweepPoints;

class OnePassIntegrator {
 public:
  virtual ~OnePassIntegrator() = default;
  // The radiance along `ray` for every point, into L[0..points.count()). For one point it is
  // what the integrator's Li gives, bit for bit.
  virtual void Li(const RenderScene& scene, const SweepPoints& points, const Ray& ray, SampledWavelengths& w,
                  Sampler& sampler, PathStats& stats, SampledSpectrum* L) const = 0;
  // Li for `count` ≤ kRayPacketSize camera rays, as Integrator::Li_packet: ray i's radiance for
  // point k goes to L[i * points.count() + k], and for one point it is Li_packet's bit for bit.
  // same[i] says whether ray i met nothing that differs between points, so that its radiance is
  // the same for all.
  virtual void Li_packet(const RenderScene& scene, const SweepPoints& points, const Ray* rays, SampledWavelengths* w,
                         Sampler* const* samplers, int count, SampledSpectrum* L, bool* same,
                         PathStats& stats) const = 0;
};

// `path`'s one-pass form, with its parameters (integrator.h).
std::unique_ptr<OnePassIntegrator> make_one_pass_path_integrator(int max_depth, int rr_depth, bool hide_emitters);

}  // namespace spectra
