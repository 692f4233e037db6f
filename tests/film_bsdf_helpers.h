#pragma once
// Helpers shared by the suites of the coatings and their bases (thinfilm_bsdf_test,
// multilayer_bsdf_test, coated_rough_bsdf_test, bsdf_pdf_wavelengths_test): the BSDF of a <bsdf>
// written inline, and a delta BSDF's reflectance and transmittance read from its two lobes.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "bsdf_test_helpers.h"
#include "spectra/bsdfs/bsdf.h"
#include "spectra/bsdfs/conductor.h"
#include "spectra/bsdfs/dielectric.h"
#include "spectra/bsdfs/multilayer.h"
#include "spectra/bsdfs/roughconductor.h"
#include "spectra/bsdfs/roughdielectric.h"
#include "spectra/bsdfs/thinfilm.h"

namespace spectra::test {

// A `multilayer`, `thinfilm`, `dielectric`, `conductor`, `roughdielectric` or `roughconductor`
// BSDF from its XML, built by its plugin's
// builder (not the scene builder), so that each suite compares plugins side by side.
inline std::unique_ptr<Bsdf> bsdf_from(const std::string& xml) {
  const SceneNode& node = bsdf_node(xml);
  if (node.type == "multilayer") return build_multilayer_bsdf(node);
  if (node.type == "thinfilm") return build_thinfilm_bsdf(node);
  if (node.type == "dielectric") return build_dielectric_bsdf(node);
  if (node.type == "conductor") return build_conductor_bsdf(node);
  if (node.type == "roughdielectric") return build_roughdielectric_bsdf(node);
  if (node.type == "roughconductor") return build_roughconductor_bsdf(node);
  throw std::invalid_argument("bsdf_from: no builder for bsdf type '" + node.type + "'");
}

// R(λ) and T(λ)·(radiance factor) of a delta BSDF, read from its two lobes: a sample's weight
// times its lobe probability is the lobe's power at each wavelength.
struct Lobes {
  SampledSpectrum R, T;
  Vec3 wo_r, wo_t;
  float eta_t = 1;
  bool has_t = false;
};
// u1 = 0 picks reflection and u1 → 1 transmission wherever the BSDF transmits; both lobes are seen
// at the hero wavelengths of u_lambda.
inline Lobes lobes(const Bsdf& bsdf, Vec3 wi, float u_lambda) {
  const SurfaceInteraction si{};
  Lobes out;
  for (float u1 : {0.0f, 0.999999f}) {
    SampledWavelengths w = SampledWavelengths::sample(u_lambda);
    const auto s = bsdf.sample(si, wi, u1, Vec2(0.5f, 0.5f), w);
    if (!s) continue;
    EXPECT_TRUE(s->weight.is_finite());
    if (s->lobe == kBsdfDeltaReflection) {
      out.R = s->weight * s->pdf;
      out.wo_r = s->wo;
    } else {
      out.T = s->weight * s->pdf;
      out.wo_t = s->wo;
      out.eta_t = s->eta;
      out.has_t = true;
    }
  }
  return out;
}

}  // namespace spectra::test
