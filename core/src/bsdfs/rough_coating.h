#pragma once
// The rough coating's precomputed terms T(μ) and R_int of `roughplastic` (their definition is in
// spectra/bsdfs/roughplastic.h). Internal to core; plastic_bsdf_test checks the tables.
#include <array>

#include "spectra/optics/microfacet.h"

namespace spectra {

// The precomputed coating terms.
struct RoughCoating {
  static constexpr int kResolution = 64;                // Mitsuba's MI_ROUGH_TRANSMITTANCE_RES
  std::array<float, kResolution> external_transmittance;  // T(μ_j), μ_j = j / 63
  std::array<float, kResolution> internal_albedo;         // R(μ_j), from inside
  float internal_reflectance = 0;                         // R_int = 2 mean_j(μ_j R(μ_j))
  // T at any μ in [0, 1], linear between the nodes.
  float transmittance(float cos_theta) const;
};
// The tables for the distribution's type and alpha (its sample_visible flag does not matter).
RoughCoating precompute_rough_coating(const MicrofacetDistribution& distribution, float eta);

}  // namespace spectra
