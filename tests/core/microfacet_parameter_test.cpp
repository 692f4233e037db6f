// The scene reader of the microfacet parameters (core/src/bsdfs/microfacet_parameter.cpp): a
// rough plugin that does not name `distribution` must be Beckmann, as in Mitsuba 3.9 (checked
// there with mitsuba.load_dict: roughconductor, roughdielectric and roughplastic all report
// `distribution = beckmann`). The reference is the closed form of the BRDF at the specular
// configuration wi = wo = h, computed here in double from Walter et al. 2007 (D: eq. 25 Beckmann,
// eq. 33 GGX; Smith Λ: eq. 27 via Heitz 2014 eq. 72, and Heitz 2014 eq. 86):
//
//   eval(h, h) = f |cos θo| = F D(h) G1(h)² / (4 cos θ)
//
// The two distributions differ there by a factor of ~30 at θ = 40°, α = 0.3, so the test fails
// if the default is GGX.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bsdf_test_helpers.h"
#include "spectra/bsdfs/roughconductor.h"
#include "spectra/bsdfs/roughdielectric.h"

namespace spectra {
namespace {

constexpr double kPiD = 3.14159265358979323846;
const SurfaceInteraction kSi{};

// D(h) G1(h)² / (4 cos θ) for an isotropic α at polar angle θ of h (= wi = wo).
double specular_peak(bool beckmann, double alpha, double theta) {
  const double c = std::cos(theta), t2 = std::tan(theta) * std::tan(theta);
  double D, lambda;
  if (beckmann) {
    D = std::exp(-t2 / (alpha * alpha)) / (kPiD * alpha * alpha * c * c * c * c);
    const double a = 1 / (alpha * std::sqrt(t2));
    lambda = (std::erf(a) - 1) / 2 + std::exp(-a * a) / (2 * a * std::sqrt(kPiD));
  } else {
    const double q = 1 + t2 / (alpha * alpha);
    D = 1 / (kPiD * alpha * alpha * c * c * c * c * q * q);
    lambda = (-1 + std::sqrt(1 + alpha * alpha * t2)) / 2;
  }
  const double g1 = 1 / (1 + lambda);
  return D * g1 * g1 / (4 * c);
}

Vec3 direction(double theta) { return Vec3(float(std::sin(theta) * 0.6), float(std::sin(theta) * 0.8), float(std::cos(theta))); }

TEST(MicrofacetParameter, RoughConductorDefaultsToBeckmann) {
  // A mirror microsurface (no material: F = 1), so eval is the bare D G1² / (4 cos θ).
  const auto b = build_roughconductor_bsdf(test::bsdf_node(R"(<bsdf type="roughconductor"><float name="alpha" value="0.3"/></bsdf>)"));
  const auto ggx = build_roughconductor_bsdf(
      test::bsdf_node(R"(<bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.3"/></bsdf>)"));
  EXPECT_NE(b->to_string().find("beckmann("), std::string::npos) << b->to_string();
  for (double theta_deg : {20.0, 30.0, 40.0}) {
    const double theta = theta_deg * kPiD / 180;
    const Vec3 w = direction(theta);
    SampledWavelengths wl = SampledWavelengths::sample(0.4f), wg = SampledWavelengths::sample(0.4f);
    const double got = b->eval(kSi, w, w, wl)[0], got_ggx = ggx->eval(kSi, w, w, wg)[0];
    const double beckmann_ref = specular_peak(true, 0.3, theta), ggx_ref = specular_peak(false, 0.3, theta);
    std::printf("theta %.0f: default %.5g, Beckmann closed form %.5g; ggx %.5g, GGX closed form %.5g\n", theta_deg,
                got, beckmann_ref, got_ggx, ggx_ref);
    EXPECT_NEAR(got, beckmann_ref, 2e-4 * beckmann_ref + 1e-7);
    EXPECT_NEAR(got_ggx, ggx_ref, 2e-4 * ggx_ref + 1e-7);  // the explicit name still selects GGX
    // Control: the two closed forms are far apart here, so a GGX default could not pass above.
    EXPECT_GT(std::abs(beckmann_ref - ggx_ref), 0.1 * beckmann_ref);
  }
}

TEST(MicrofacetParameter, RoughDielectricDefaultsToBeckmann) {
  // Reflection at wi = wo = h: the Fresnel factor is the same for both distributions, so the
  // ratio default / ggx must be the ratio of the closed forms.
  const auto b = build_roughdielectric_bsdf(
      test::bsdf_node(R"(<bsdf type="roughdielectric"><float name="alpha" value="0.3"/><float name="int_ior" value="1.5"/></bsdf>)"));
  const auto ggx = build_roughdielectric_bsdf(test::bsdf_node(
      R"(<bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.3"/><float name="int_ior" value="1.5"/></bsdf>)"));
  EXPECT_NE(b->to_string().find("beckmann("), std::string::npos) << b->to_string();
  for (double theta_deg : {20.0, 30.0, 40.0}) {
    const double theta = theta_deg * kPiD / 180;
    const Vec3 w = direction(theta);
    SampledWavelengths wl = SampledWavelengths::sample(0.4f), wg = SampledWavelengths::sample(0.4f);
    const double ratio = double(b->eval(kSi, w, w, wl)[0]) / ggx->eval(kSi, w, w, wg)[0];
    const double ref = specular_peak(true, 0.3, theta) / specular_peak(false, 0.3, theta);
    std::printf("theta %.0f: default / ggx %.5g, Beckmann / GGX closed form %.5g\n", theta_deg, ratio, ref);
    EXPECT_NEAR(ratio, ref, 3e-4 * ref);
    EXPECT_GT(std::abs(ref - 1), 0.1);  // control: a GGX default would give 1
  }
}

}  // namespace
}  // namespace spectra
