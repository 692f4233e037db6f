// The GGX and Beckmann distributions (core/src/optics/microfacet.cpp) against their defining identities,
// computed here by numerical quadrature in double:
//   - normalisation of the microfacet area, ∫ D(m) cos θm dωm = 1 (Heitz 2014 eq. 4), and the
//     closed-form CDF of θm for isotropic GGX, tan²θ / (α² + tan²θ) (Walter et al. 2007 eq. 35);
//   - normalisation of the visible normals, ∫ G1(wi, m) max(0, wi·m) D(m) dωm = cos θi (Heitz
//     2014 eq. 8, the equation that defines Smith's G1 for a given D), with a control showing
//     that the integral without G1 violates it;
// and chi-square tests (tests/chi2.h) of visible-normal sampling (GGX: Heitz 2018; Beckmann: Heitz &
// d'Eon 2014) and of D(m) cos θm sampling against their densities, with wrong densities that must
// fail, and the Beckmann sampler's finiteness and monotonicity at extreme α, wi and u.
#include "spectra/optics/microfacet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <stdexcept>
#include <string>

#include "chi2.h"

namespace spectra {
namespace {

constexpr double kPiD = 3.14159265358979323846;

Vec3 direction(double theta_degrees, double phi_degrees) {
  const double t = theta_degrees * kPiD / 180, p = phi_degrees * kPiD / 180;
  return Vec3(float(std::sin(t) * std::cos(p)), float(std::sin(t) * std::sin(p)), float(std::cos(t)));
}

// ∫ₐᵇ f by composite 8-point Gauss–Legendre on `panels` panels graded as (j/N)^grading from a
// (Abramowitz & Stegun Table 25.4). The integrands are float functions, so a fixed rule is used
// rather than an adaptive one, which would chase float round-off.
template <class F>
double gauss_legendre(const F& f, double a, double b, int panels, double grading = 1.0) {
  static const double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                              0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                              0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  double total = 0;
  for (int j = 0; j < panels; ++j) {
    const double t0 = a + (b - a) * std::pow(double(j) / panels, grading);
    const double t1 = a + (b - a) * std::pow(double(j + 1) / panels, grading);
    for (int i = 0; i < 8; ++i) total += w[i] * 0.5 * (t1 - t0) * f(0.5 * (t0 + t1) + 0.5 * (t1 - t0) * x[i]);
  }
  return total;
}

// ∫ f(m) dωm over the upper hemisphere, as ∫₀^{π/2} sin θ dθ ∫₀^{2π} dφ. The θ panels are graded
// as (j/N)³ so that a peak of width α ≥ 0.05 at θ = 0 spans several panels.
template <class F>
double integrate_hemisphere(const F& f) {
  return gauss_legendre(
      [&](double theta) {
        const double st = std::sin(theta), ct = std::cos(theta);
        return st * gauss_legendre(
                        [&](double phi) {
                          return double(f(Vec3(float(st * std::cos(phi)), float(st * std::sin(phi)), float(ct))));
                        },
                        0.0, 2 * kPiD, 64);
      },
      0.0, kPiD / 2, 64, 3.0);
}

struct Alphas {
  float u, v;
};
const Alphas kAlphas[] = {{0.05f, 0.05f}, {0.2f, 0.2f}, {0.5f, 0.5f}, {1.0f, 1.0f}, {0.1f, 0.4f}, {0.8f, 0.25f}};

const MicrofacetType kTypes[] = {MicrofacetType::Ggx, MicrofacetType::Beckmann};

TEST(Ggx, ProjectedMicrofacetAreaIsOne) {
  for (MicrofacetType type : kTypes)
  for (const Alphas& a : kAlphas) {
    const MicrofacetDistribution d(a.u, a.v, true, type);
    const double area = integrate_hemisphere([&](Vec3 m) { return double(d.D(m)) * m.z; });
    std::printf("%s: integral of D cos = %.7f\n", d.to_string().c_str(), area);
    EXPECT_NEAR(area, 1.0, 2e-4) << d.to_string();
  }
}

// P(θm ≤ theta_max_degrees) of an isotropic D, ∫ D(m) cos θm dωm over the cone: the φ integral is
// 2π D(θ), and z = cos θ runs from 1 down to cos θmax on panels graded towards the peak at z = 1.
double isotropic_theta_cdf(const MicrofacetDistribution& d, double theta_max_degrees) {
  const double z0 = std::cos(theta_max_degrees * kPiD / 180);
  return gauss_legendre(
      [&](double x) {
        const double z = 1 - x;
        const Vec3 m(float(std::sqrt(1 - z * z)), 0.0f, float(z));
        return 2 * kPiD * double(d.D(m)) * z;
      },
      0.0, 1 - z0, 256, 3.0);
}

TEST(Ggx, IsotropicThetaCdfMatchesWalterEq35) {
  for (float alpha : {0.1f, 0.3f, 0.9f}) {
    const MicrofacetDistribution d(alpha, alpha);
    for (double theta_max : {5.0, 20.0, 45.0, 70.0}) {
      const double cdf = isotropic_theta_cdf(d, theta_max);
      const double t2 = std::pow(std::tan(theta_max * kPiD / 180), 2);
      EXPECT_NEAR(cdf, t2 / (double(alpha) * alpha + t2), 1e-4) << "alpha " << alpha << ", theta " << theta_max;
    }
  }
}

TEST(Beckmann, IsotropicThetaCdfMatchesWalterEq28) {
  // P(θm ≤ θ) = 1 − exp(−tan²θ / α²).
  for (float alpha : {0.1f, 0.3f, 0.9f}) {
    const MicrofacetDistribution d(alpha, alpha, true, MicrofacetType::Beckmann);
    for (double theta_max : {5.0, 20.0, 45.0, 70.0}) {
      const double cdf = isotropic_theta_cdf(d, theta_max);
      const double t2 = std::pow(std::tan(theta_max * kPiD / 180), 2);
      EXPECT_NEAR(cdf, 1 - std::exp(-t2 / (double(alpha) * alpha)), 1e-4) << "alpha " << alpha << ", theta " << theta_max;
    }
  }
}

TEST(Ggx, DAtTheNormalIsOneOverPiAlphaSquared) {
  const MicrofacetDistribution d(0.3f, 0.6f);
  EXPECT_NEAR(d.D(Vec3(0, 0, 1)), 1.0 / (kPiD * 0.3 * 0.6), 1e-5);
  EXPECT_NEAR(MicrofacetDistribution(0.3f, 0.6f, true, MicrofacetType::Beckmann).D(Vec3(0, 0, 1)),
              1.0 / (kPiD * 0.3 * 0.6), 1e-5);
  EXPECT_EQ(d.D(Vec3(0, 0, -1)), 0.0f);
  EXPECT_EQ(d.D(Vec3(1, 0, 0)), 0.0f);
}

TEST(Ggx, VisibleNormalsIntegrateToCosThetaI) {
  // For Beckmann this checks its erf form of Λ, and that its pdf() is D_wi.
  for (MicrofacetType type : kTypes)
  for (const Alphas& a : kAlphas) {
    const MicrofacetDistribution d(a.u, a.v, true, type);
    for (double theta_i : {0.0, 30.0, 60.0, 80.0, 89.0}) {
      for (double phi_i : {0.0, 50.0}) {
        const Vec3 wi = direction(theta_i, phi_i);
        const double projected = integrate_hemisphere(
            [&](Vec3 m) { return double(d.G1(wi, m)) * std::max(0.0, double(dot(wi, m))) * d.D(m); });
        EXPECT_NEAR(projected, wi.z, 5e-4 * std::max(0.05f, wi.z))
            << d.to_string() << " theta_i " << theta_i << " phi_i " << phi_i;
        // The same integral of the sampling pdf, which is the visible-normal one, is 1.
        const double total = integrate_hemisphere([&](Vec3 m) { return double(d.pdf(wi, m)); });
        EXPECT_NEAR(total, 1.0, 1e-3) << d.to_string() << " theta_i " << theta_i;
      }
    }
  }
}

TEST(Ggx, VisibleNormalsWithoutMaskingDoNotIntegrateToCosThetaI) {
  // Control: drop G1 and the projected area seen from a grazing direction exceeds cos θi by far,
  // so the identity above is a real check of G1.
  const MicrofacetDistribution d(1.0f, 1.0f);
  const Vec3 wi = direction(80.0, 0.0);
  const double unmasked =
      integrate_hemisphere([&](Vec3 m) { return std::max(0.0, double(dot(wi, m))) * d.D(m); });
  std::printf("alpha 1, theta_i 80: projected area without G1 %.4f vs cos theta_i %.4f\n", unmasked, wi.z);
  EXPECT_GT(unmasked, 1.5 * wi.z);
}

TEST(Ggx, MaskingLimits) {
  const MicrofacetDistribution d(0.5f, 0.5f);
  const Vec3 m(0, 0, 1);
  EXPECT_FLOAT_EQ(d.G1(Vec3(0, 0, 1), m), 1.0f);  // seen from above, nothing is masked
  EXPECT_EQ(d.G1(Vec3(1, 0, 0), m), 0.0f);        // grazing: everything is
  // A direction above the surface that sees the back of a steep microfacet.
  EXPECT_EQ(d.G1(Vec3(0.8f, 0, 0.6f), normalize(Vec3(-1, 0, 0.3f))), 0.0f);
  // Below the surface (inside a dielectric) the front of m is the side facing down.
  EXPECT_GT(d.G1(Vec3(0.6f, 0, -0.8f), m), 0.0f);
  EXPECT_EQ(d.G1(Vec3(0.6f, 0, -0.8f), m), d.G1(Vec3(-0.6f, 0, 0.8f), m));
  // Smith's G1 decreases towards grazing.
  float previous = 1.0f;
  for (double theta : {10.0, 30.0, 50.0, 70.0, 85.0, 89.9}) {
    const float g = d.G1(direction(theta, 0), m);
    EXPECT_LT(g, previous);
    EXPECT_GT(g, 0.0f);
    previous = g;
  }
}

TEST(Ggx, RejectsBadRoughness) {
  EXPECT_THROW(MicrofacetDistribution(-0.1f, 0.1f), std::invalid_argument);
  EXPECT_THROW(MicrofacetDistribution(0.1f, std::nanf("")), std::invalid_argument);
  EXPECT_THROW(MicrofacetDistribution(INFINITY, 0.1f), std::invalid_argument);
  EXPECT_EQ(MicrofacetDistribution(0.0f, 0.0f).alpha_u(), 1e-4f);  // Mitsuba's lower clamp
}

// ----------------------------------------------------------------------------------- sampling

constexpr int kSamples = 400000;
// GGX: 6 α × 4 θi visible, 3 × 2 types D cos θm; Beckmann: 5 α × 5 θi visible, 2 at cos θi = 1e-4.
constexpr int kPassingChi2Tests = 6 * 4 + 3 * 2 + 5 * 5 + 2;

test::Chi2Options options_for(float alpha_min) {
  test::Chi2Options o;
  o.test_count = kPassingChi2Tests;
  // A lobe of width α in θ covers ~α²/2 of the cos θ range; keep it over a few bins.
  o.cos_theta_bins = alpha_min < 0.15f ? 400 : (alpha_min < 0.4f ? 100 : 40);
  o.phi_bins = 36;
  // The pdfs are float functions: an absolute tolerance per bin far below float round-off of the
  // bin's integral would only make the adaptive quadrature recurse to its limit.
  o.integration_eps = 1e-7;
  o.integration_max_depth = 10;
  return o;
}

test::ChiSquareResult vndf_chi2(const MicrofacetDistribution& d, Vec3 wi, const std::function<double(Vec3)>& pdf) {
  return test::chi2_test([&](Vec2 u, float) { return std::optional<Vec3>(d.sample(wi, u)); }, pdf, kSamples,
                         options_for(std::min(d.alpha_u(), d.alpha_v())));
}

void expect_visible_sampling_follows_pdf(MicrofacetType type, std::initializer_list<Alphas> alphas,
                                         std::initializer_list<double> thetas_i) {
  for (const Alphas& a : alphas) {
    const MicrofacetDistribution d(a.u, a.v, true, type);
    ASSERT_TRUE(d.samples_visible_normals());
    for (double theta_i : thetas_i) {
      const Vec3 wi = direction(theta_i, 30.0);
      const auto r = vndf_chi2(d, wi, [&](Vec3 m) { return double(d.pdf(wi, m)); });
      std::printf("VNDF %s theta_i %4.1f: p = %.3g, pdf integral %.5f\n", d.to_string().c_str(), theta_i, r.p_value,
                  r.pdf_integral);
      EXPECT_TRUE(r.passed) << d.to_string() << " theta_i " << theta_i << "\n" << r.report;
    }
  }
}

TEST(GgxSampling, VisibleNormalsFollowTheirDensity) {
  expect_visible_sampling_follows_pdf(
      MicrofacetType::Ggx, {{0.1f, 0.1f}, {0.3f, 0.3f}, {1.0f, 1.0f}, {0.15f, 0.6f}, {0.7f, 0.2f}, {2.0f, 2.0f}},
      {0.0, 45.0, 75.0, 88.0});
}

TEST(BeckmannSampling, VisibleNormalsFollowTheirDensity) {
  expect_visible_sampling_follows_pdf(MicrofacetType::Beckmann,
                                      {{0.1f, 0.1f}, {0.3f, 0.3f}, {1.0f, 1.0f}, {0.15f, 0.6f}, {0.7f, 0.2f}},
                                      {0.0, 45.0, 75.0, 85.0, 89.0});
}

TEST(BeckmannSampling, VisibleNormalsFollowTheirDensityAtCosThetaI1e4) {
  // Where the support x < cot θ of the slope marginal in the α = 1 configuration shrinks to
  // x < 1e-4.
  const Vec3 wi = normalize(Vec3(1.0f, 0.3f, 1.0445e-4f));  // cos θi = 1e-4
  for (const Alphas& a : {Alphas{1.0f, 1.0f}, Alphas{0.4f, 0.9f}}) {
    const MicrofacetDistribution d(a.u, a.v, true, MicrofacetType::Beckmann);
    const auto r = vndf_chi2(d, wi, [&](Vec3 m) { return double(d.pdf(wi, m)); });
    std::printf("VNDF %s cos theta_i %.2g: p = %.3g, pdf integral %.5f\n", d.to_string().c_str(), wi.z, r.p_value,
                r.pdf_integral);
    EXPECT_TRUE(r.passed) << d.to_string() << "\n" << r.report;
  }
}

TEST(MicrofacetSampling, WithoutSampleVisibleNormalsFollowDCosTheta) {
  for (MicrofacetType type : kTypes)
  for (const Alphas& a : {Alphas{0.2f, 0.2f}, Alphas{0.5f, 0.9f}, Alphas{1.0f, 1.0f}}) {
    const MicrofacetDistribution d(a.u, a.v, /*sample_visible=*/false, type);
    EXPECT_FALSE(d.samples_visible_normals());
    const Vec3 wi = direction(60.0, 10.0);  // ignored when not sampling visible normals
    const Vec3 m = normalize(Vec3(0.2f, -0.1f, 1.0f));
    EXPECT_EQ(d.pdf(wi, m), d.D(m) * m.z);
    const auto r = vndf_chi2(d, wi, [&](Vec3 n) { return double(d.D(n)) * std::max(0.0f, n.z); });
    std::printf("D cos %s: p = %.3g\n", d.to_string().c_str(), r.p_value);
    EXPECT_TRUE(r.passed) << d.to_string() << "\n" << r.report;
    EXPECT_NEAR(r.pdf_integral, 1.0, 2e-3);
  }
}

TEST(BeckmannSampling, WrongDensitiesFail) {
  const MicrofacetDistribution d(0.3f, 0.3f, true, MicrofacetType::Beckmann);
  const Vec3 wi = direction(85.0, 30.0);
  // The visible normals tested against the plain D cos θm, against another roughness and against
  // GGX's visible normals of the same α; and D cos θm samples against the visible density.
  const auto plain = vndf_chi2(d, wi, [&](Vec3 m) { return double(d.D(m)) * std::max(0.0f, m.z); });
  const MicrofacetDistribution other(0.33f, 0.33f, true, MicrofacetType::Beckmann), ggx(0.3f, 0.3f);
  const auto rougher = vndf_chi2(d, wi, [&](Vec3 m) { return double(other.pdf(wi, m)); });
  const auto as_ggx = vndf_chi2(d, wi, [&](Vec3 m) { return double(ggx.pdf(wi, m)); });
  const MicrofacetDistribution unseen(0.3f, 0.3f, false, MicrofacetType::Beckmann);
  const auto not_visible = vndf_chi2(unseen, wi, [&](Vec3 m) { return double(d.pdf(wi, m)); });
  std::printf("Beckmann controls: against D cos p = %.3g, against alpha 0.33 p = %.3g, against GGX p = %.3g, "
              "D cos samples against D_wi p = %.3g\n",
              plain.p_value, rougher.p_value, as_ggx.p_value, not_visible.p_value);
  EXPECT_FALSE(plain.passed);
  EXPECT_FALSE(rougher.passed);
  EXPECT_FALSE(as_ggx.passed);
  EXPECT_FALSE(not_visible.passed);
}

TEST(BeckmannSampling, FiniteFrontFacingAndMonotoneAtExtremes) {
  const float below_one = 0x1.fffffep-1f;  // the largest float below 1
  const float us[] = {0.0f, 1e-7f, 0.25f, 0.5f, 0.75f, 1.0f - 1e-7f, below_one};
  for (const Alphas& a : {Alphas{1e-4f, 1e-4f}, Alphas{0.01f, 0.01f}, Alphas{0.25f, 0.25f}, Alphas{1.0f, 1.0f},
                          Alphas{1e-4f, 1.0f}, Alphas{0.05f, 0.6f}}) {
    const MicrofacetDistribution d(a.u, a.v, true, MicrofacetType::Beckmann);
    for (float cos_theta : {1.0f, 0.5f, 1e-2f, 1e-4f}) {
      for (float phi_degrees : {0.0f, 120.0f}) {
        const float sin_theta = std::sqrt(1 - cos_theta * cos_theta), phi = phi_degrees * float(kPiD) / 180;
        const Vec3 wi(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
        const std::string where = d.to_string() + " cos theta_i " + std::to_string(cos_theta) + " phi " +
                                  std::to_string(phi_degrees);
        float previous_mx = INFINITY;
        for (float ux : us) {
          for (float uy : us) {
            const Vec3 m = d.sample(wi, Vec2(ux, uy));
            const float pdf = d.pdf(wi, m);
            ASSERT_TRUE(is_finite(m) && std::isfinite(pdf) && pdf >= 0) << where << " u " << ux << ", " << uy;
            EXPECT_NEAR(norm(m), 1.0f, 1e-6f) << where;
            EXPECT_GT(m.z, 0.0f) << where;
            // Only normals that wi sees are drawn (up to float rounding of the unstretch).
            EXPECT_GE(dot(wi, m), -1e-6f) << where << " u " << ux << ", " << uy;
          }
          // With wi in the xz plane and the y slope 0, m.x = −αu x falls as u.x raises x (an
          // inverse CDF is non-decreasing).
          if (phi_degrees == 0.0f) {
            const float mx = d.sample(wi, Vec2(ux, 0.5f)).x;
            EXPECT_LE(mx, previous_mx) << where << " u " << ux;
            previous_mx = mx;
          }
        }
      }
    }
  }
}

TEST(GgxSampling, WrongDensitiesFail) {
  const MicrofacetDistribution d(0.5f, 0.5f);
  const Vec3 wi = direction(60.0, 30.0);
  // The visible normals tested against the plain D cos θm, and against another roughness.
  const auto plain = vndf_chi2(d, wi, [&](Vec3 m) { return double(d.D(m)) * std::max(0.0f, m.z); });
  const MicrofacetDistribution other(0.55f, 0.55f);
  const auto rougher = vndf_chi2(d, wi, [&](Vec3 m) { return double(other.visible_pdf(wi, m)); });
  std::printf("controls: against D cos p = %.3g, against alpha 0.55 p = %.3g\n", plain.p_value, rougher.p_value);
  EXPECT_FALSE(plain.passed);
  EXPECT_FALSE(rougher.passed);
}

}  // namespace
}  // namespace spectra
