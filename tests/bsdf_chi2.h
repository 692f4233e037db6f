#pragma once
// The chi-square test of chi2.h for a BSDF: directions drawn by `sampler` at incident direction
// `wi`, counted against the pdf of `density` (the same BSDF for the test itself; another one for a
// control that must fail), both at the hero wavelengths of u = 0.37 and a default surface point.
#include "chi2.h"
#include "spectra/bsdfs/bsdf.h"

namespace spectra::test {

inline ChiSquareResult bsdf_chi2(const Bsdf& sampler, const Bsdf& density, Vec3 wi, int samples,
                                 const Chi2Options& options) {
  static const SurfaceInteraction si{};
  return chi2_test(
      [&](Vec2 u, float u1) -> std::optional<Vec3> {
        SampledWavelengths w = SampledWavelengths::sample(0.37f);
        const auto s = sampler.sample(si, wi, u1, u, w);
        if (!s) return std::nullopt;
        return s->wo;
      },
      [&](Vec3 wo) { return double(density.pdf(si, wi, wo, SampledWavelengths::sample(0.37f))); }, samples, options);
}

}  // namespace spectra::test
