#pragma once
// Throughput terms shared by the path integrator and its one-pass form for sweeps.
#include <array>
#include <cmath>
#include <optional>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/color/sampled_spectrum.h"
#include "spectra/color/sampled_wavelengths.h"
#include "spectra/color/spectrum.h"

namespace spectra {

// Beer–Lambert transmittance exp(−σa·t) over a distance t (scene units) inside an absorbing
// medium; t = ∞ (a path or shadow ray leaving to an environment from inside) gives 0 where
// σa > 0 and 1 where σa = 0.
inline SampledSpectrum transmittance(const Spectrum& sigma_a, const SampledWavelengths& w, float t) {
  SampledSpectrum tr = sigma_a.sample(w);
  for (int i = 0; i < kNumWavelengths; ++i) tr[i] = tr[i] > 0 ? std::exp(-tr[i] * t) : 1.0f;
  return tr;
}

// Radiance gathered by a branch of a path that carried its own copy of the wavelengths, expressed
// for the parent's: the film divides by the parent's pdfs, so a branch that dropped its secondary
// wavelengths (pdf 0, hero pdf / N) is rescaled to give the same estimate.
inline SampledSpectrum for_parent_wavelengths(const SampledSpectrum& L, const SampledWavelengths& branch,
                                              const SampledWavelengths& parent) {
  SampledSpectrum out(0.0f);
  for (int i = 0; i < kNumWavelengths; ++i)
    if (branch.pdf(i) > 0) out[i] = L[i] * (parent.pdf(i) / branch.pdf(i));
  return out;
}

// The delta lobes of DeltaLobes (bsdf.h) as a list, for the loops of the integrators' splits.
struct DeltaBranch {
  unsigned lobe;
  const std::optional<BsdfSample>& sample;
  const SampledWavelengths& w;
};
inline std::array<DeltaBranch, 2> branches_of(const DeltaLobes& d) {
  return {DeltaBranch{kBsdfDeltaReflection, d.reflection, d.reflection_w},
          DeltaBranch{kBsdfDeltaTransmission, d.transmission, d.transmission_w}};
}

// The lobe number with which sample() picks delta lobe `lobe` whenever it has any probability.
inline float delta_lobe_u(unsigned lobe) {
  return lobe == kBsdfDeltaTransmission ? DeltaLobes::kTransmissionU : DeltaLobes::kReflectionU;
}

}  // namespace spectra
