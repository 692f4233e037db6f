#pragma once
// The base of the BSDFs whose eval_and_sample does all the work, evaluating their spectra once for
// the light sample and the continuation: sample() is that call without a light sample, so such a
// BSDF implements eval_and_sample only (and eval and pdf, which the integrators call on their own).
#include <optional>

#include "spectra/bsdfs/bsdf.h"

namespace spectra {

class OnePassBsdf : public Bsdf {
 public:
  std::optional<BsdfSample> sample(const SurfaceInteraction& si, Vec3 wi, float u1, Vec2 u2,
                                   SampledWavelengths& w) const final {
    return eval_and_sample(si, wi, nullptr, u1, u2, w).sample;
  }
  // Pure again: Bsdf's default calls sample(), which would call back here.
  BsdfVertex eval_and_sample(const SurfaceInteraction& si, Vec3 wi, const Vec3* wo_light, float u1,
                             Vec2 u2, SampledWavelengths& w) const override = 0;
};

}  // namespace spectra
