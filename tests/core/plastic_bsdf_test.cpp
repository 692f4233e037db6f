// `plastic` (and `roughplastic`) against independent references: the diffuse Fresnel
// reflectance F_dr as the integral 2∫F(μ)μ dμ of the Fresnel equations (written out here with
// sines and cosines, Born & Wolf §1.5.2 eq. 21), the reciprocity relation of that integral,
// chi-square tests of the sampling with a control that must fail, reciprocity of eval, the
// albedo by numerical integration over the hemisphere (≤ 1, and 1 up to the F_dr fit's error for
// a white base), the bare Fresnel reflectance for a black base, a white furnace render, and the
// scene builder's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "bsdf_test_helpers.h"
#include "chi2.h"
#include "render_helpers.h"
#include "spectra/bsdfs/plastic.h"
#include "spectra/spectrum_property.h"

namespace spectra {
namespace {

using test::direction_at;
using test::fresnel_reference;

constexpr double kPi = 3.14159265358979323846;
const SurfaceInteraction kSi{};

// 2∫₀¹ F(μ) μ dμ for light going n1 → n2, split at the critical angle (F has a kink there).
double diffuse_fresnel_integral(double n1, double n2) {
  const auto f = [&](double mu) { return 2.0 * fresnel_reference(n1, n2, mu) * mu; };
  if (n1 <= n2) return test::adaptive_simpson(f, 0.0, 1.0, 1e-12, 30);
  const double mu_c = std::sqrt(1.0 - (n2 / n1) * (n2 / n1));
  return mu_c * mu_c + test::adaptive_simpson(f, mu_c, 1.0, 1e-12, 30);
}

std::shared_ptr<const Texture> constant(float v) { return make_constant_texture(make_uniform_spectrum(v)); }

std::shared_ptr<const Texture> rgb(Vec3 c) {
  return make_constant_texture(make_rgb_reflectance_spectrum(c), luminance(c));
}

// ∫ eval dωo over the upper hemisphere (nested adaptive Simpson over cos θo and φo), plus the
// mirror lobe's share F s, found from a sample that picks it: weight × probability.
double albedo(const Bsdf& bsdf, Vec3 wi, SampledWavelengths w, int channel = 0) {
  const auto over_phi = [&](double mu) {
    return test::adaptive_simpson(
        [&](double phi) {
          const double s = std::sqrt(std::max(0.0, 1 - mu * mu));
          const Vec3 wo(float(s * std::cos(phi)), float(s * std::sin(phi)), float(mu));
          return double(bsdf.eval(kSi, wi, wo, w)[channel]);
        },
        0.0, 2 * kPi, 1e-7, 12);
  };
  double total = test::adaptive_simpson(over_phi, 0.0, 1.0, 1e-7, 12);
  const auto mirror = bsdf.sample(kSi, wi, 0.0f, Vec2(0.5f, 0.5f), w);
  if (mirror && mirror->lobe == kBsdfDeltaReflection) total += double(mirror->weight[channel]) * mirror->pdf;
  return total;
}

// -------------------------------------------------------------------------- diffuse Fresnel

TEST(FresnelDiffuseReflectance, FitsMatchTheIntegralWithinTheirStatedAccuracy) {
  struct Case { double n, tolerance_inside, tolerance_outside; };
  // Relative accuracies quoted for the fits (plastic.h), with a little slack.
  for (const Case c : {Case{1.2, 0.0015, 0.0015}, Case{1.49, 0.0015, 0.0015}, Case{1.9, 0.007, 0.0015},
                       Case{2.5, 0.1, 0.0025}}) {
    const double inside = diffuse_fresnel_integral(c.n, 1.0), outside = diffuse_fresnel_integral(1.0, c.n);
    const double fit_inside = fresnel_diffuse_reflectance(1.0 / c.n), fit_outside = fresnel_diffuse_reflectance(c.n);
    std::printf("F_dr n=%.2f: inside integral %.6f fit %.6f (%.3f%%), outside integral %.6f fit %.6f (%.3f%%)\n", c.n,
                inside, fit_inside, 100 * (fit_inside / inside - 1), outside, fit_outside,
                100 * (fit_outside / outside - 1));
    EXPECT_NEAR(fit_inside / inside, 1.0, c.tolerance_inside) << c.n;
    EXPECT_NEAR(fit_outside / outside, 1.0, c.tolerance_outside) << c.n;
    // Reciprocity of the exact integrals: 1 − F_dr,int = (1 − F_dr,ext) / n² (what makes the
    // exact model energy conserving; plastic.h).
    EXPECT_NEAR(1 - inside, (1 - outside) / (c.n * c.n), 1e-9) << c.n;
  }
  // Normal incidence from either side and a matched interface.
  EXPECT_NEAR(fresnel_diffuse_reflectance(1.0), 0.0, 1e-3);
}

// ------------------------------------------------------------------------------------ sampling

// The mirror lobe is a delta: the chi-square test sees those samples as invalid, so the diffuse
// pdf must integrate to the fraction of diffuse samples, which checks the lobe probability too.
test::ChiSquareResult chi2_of(const Bsdf& sampler, const std::function<double(Vec3)>& pdf, Vec3 wi, int tests) {
  test::Chi2Options o;
  o.test_count = tests;
  SampledWavelengths w = SampledWavelengths::sample(0.4f);
  return test::chi2_test(
      [&](Vec2 u, float u1) -> std::optional<Vec3> {
        const auto s = sampler.sample(kSi, wi, u1, u, w);
        if (!s || s->lobe == kBsdfDeltaReflection) return std::nullopt;
        return s->wo;
      },
      pdf, 200000, o);
}

TEST(PlasticSampling, ChiSquareAgainstPdf) {
  const auto defaults = make_plastic_bsdf(1.49f, constant(0.5f), nullptr, false);
  const auto coloured = make_plastic_bsdf(1.9f, rgb({0.94f, 0.271f, 0.361f}), constant(0.3f), true);
  const std::vector<double> angles = {0, 45, 80, 89};
  const int tests = 2 * int(angles.size());
  for (const Bsdf* b : {defaults.get(), coloured.get()}) {
    for (double theta : angles) {
      const Vec3 wi = direction_at(theta);
      const auto r = chi2_of(*b, [&](Vec3 wo) { return double(b->pdf(kSi, wi, wo)); }, wi, tests);
      std::printf("plastic chi2 %s theta_i=%g: X^2=%.1f dof=%d p=%.3g pdf integral=%.5f diffuse fraction=%.5f\n",
                  b == defaults.get() ? "default" : "coloured", theta, r.statistic, r.dof, r.p_value,
                  r.pdf_integral, r.valid_fraction);
      EXPECT_TRUE(r.passed) << r.report;
    }
  }
}

TEST(PlasticSampling, ChiSquareControlFails) {
  // The right lobe probability but a uniform hemisphere instead of the cosine lobe.
  const auto b = make_plastic_bsdf(1.49f, constant(0.5f), nullptr, false);
  const Vec3 wi = direction_at(30);
  const double p_diffuse = b->pdf(kSi, wi, Vec3(0, 0, 1)) * kPi;  // (1 − P_specular) cos θ/π at θ = 0
  const auto r = chi2_of(*b, [&](Vec3 wo) { return wo.z > 0 ? p_diffuse / (2 * kPi) : 0.0; }, wi, 1);
  std::printf("plastic chi2 control: X^2=%.1f dof=%d p=%.3g (%s)\n", r.statistic, r.dof, r.p_value,
              r.passed ? "passed: BAD" : "rejected, as it must be");
  EXPECT_FALSE(r.passed);
}

TEST(PlasticSampling, WeightIsEvalOverPdfAndMirrorCarriesFresnel) {
  const auto b = make_plastic_bsdf(1.6f, rgb({0.8f, 0.4f, 0.1f}), constant(0.7f), true);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  int diffuse = 0, mirror = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 wi = direction_at(89.0 * u(rng), 360.0 * u(rng));
    SampledWavelengths w = SampledWavelengths::sample(u(rng));
    const auto s = b->sample(kSi, wi, u(rng), Vec2(u(rng), u(rng)), w);
    ASSERT_TRUE(s);
    ASSERT_TRUE(s->weight.is_finite());
    if (s->lobe == kBsdfDeltaReflection) {
      ++mirror;
      EXPECT_FLOAT_EQ(s->wo.x, -wi.x);
      EXPECT_FLOAT_EQ(s->wo.z, wi.z);
      const double F = fresnel_reference(1.0, 1.6, wi.z);
      EXPECT_NEAR(s->weight[0] * s->pdf, 0.7 * F, 1e-5 * (1 + F));
    } else {
      ++diffuse;
      const SampledSpectrum f = b->eval(kSi, wi, s->wo, w);
      const float pdf = b->pdf(kSi, wi, s->wo);
      EXPECT_NEAR(s->pdf, pdf, 1e-5f * pdf);
      for (int c = 0; c < kNumWavelengths; ++c) EXPECT_NEAR(s->weight[c], f[c] / pdf, 1e-4f * s->weight[c]);
    }
  }
  EXPECT_GT(diffuse, 100);
  EXPECT_GT(mirror, 100);
  SampledWavelengths w = SampledWavelengths::sample(0.5f);
  EXPECT_FALSE(b->sample(kSi, Vec3(0.6f, 0, -0.8f), 0.5f, Vec2(0.5f, 0.5f), w)) << "one-sided, as Mitsuba";
  EXPECT_TRUE(b->eval(kSi, Vec3(0.6f, 0, -0.8f), Vec3(0, 0, 1), w).is_black());
}

// ------------------------------------------------------------------------------------ physics

TEST(PlasticEval, Reciprocal) {
  // f(wi, wo) = f(wo, wi): eval carries cos θo, so compare eval/cos θo with eval/cos θi swapped.
  const auto b = make_plastic_bsdf(1.7f, rgb({0.2f, 0.6f, 0.9f}), nullptr, true);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SampledWavelengths w = SampledWavelengths::sample(0.3f);
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vec3 a = direction_at(89.9 * u(rng), 360 * u(rng)), c = direction_at(89.9 * u(rng), 360 * u(rng));
    const SampledSpectrum f_ac = b->eval(kSi, a, c, w), f_ca = b->eval(kSi, c, a, w);
    for (int k = 0; k < kNumWavelengths; ++k) {
      const double x = f_ac[k] / c.z, y = f_ca[k] / a.z;
      ASSERT_GT(x, 0.0);
      worst = std::max(worst, std::fabs(x / y - 1));
    }
  }
  std::printf("plastic reciprocity: worst relative difference %.2e\n", worst);
  EXPECT_LT(worst, 1e-5);
}

TEST(PlasticEnergy, AlbedoNeverExceedsOneBeyondTheFitError) {
  // A white base is the upper bound of any base (ρ/(1 − ρ F_dr) and ρ/(1 − F_dr) grow with ρ).
  // With the exact F_dr it is exactly 1 (plastic.h); with the fit the albedo is
  // F + (1 − F)(1 − F_dr,exact)/(1 − F_dr,fit), off by at most (1 − F) |ΔF_dr| / (1 − F_dr), with
  // |ΔF_dr| bounded by the fit's quoted relative error (0.1 % for n ≤ 1.5, 0.6 % to 2).
  struct Case { float n; double rel_fit_error; };
  for (const Case c : {Case{1.2f, 0.001}, Case{1.49f, 0.001}, Case{1.9f, 0.006}}) {
    const double fdr = diffuse_fresnel_integral(c.n, 1.0);
    const double bound = c.rel_fit_error * fdr / (1 - fdr) + 2e-5;  // + quadrature
    for (bool nonlinear : {false, true}) {
      const auto white = make_plastic_bsdf(c.n, constant(1.0f), nullptr, nonlinear);
      const auto grey = make_plastic_bsdf(c.n, constant(0.6f), nullptr, nonlinear);
      const auto black = make_plastic_bsdf(c.n, constant(0.0f), nullptr, nonlinear);
      for (double theta : {0.0, 30.0, 60.0, 85.0, 89.5}) {
        const Vec3 wi = direction_at(theta);
        SampledWavelengths w = SampledWavelengths::sample(0.6f);
        const double a_white = albedo(*white, wi, w), a_grey = albedo(*grey, wi, w), a_black = albedo(*black, wi, w);
        const double F = fresnel_reference(1.0, c.n, wi.z);
        if (!nonlinear && (theta == 0.0 || theta == 85.0))
          std::printf("plastic n=%.2f theta_i=%4.1f: albedo white %.6f (1 - albedo %+.2e, bound %.2e), grey 0.6 %.6f, "
                      "black %.6f (F %.6f)\n",
                      c.n, theta, a_white, 1 - a_white, (1 - F) * bound, a_grey, a_black, F);
        EXPECT_NEAR(a_white, 1.0, (1 - F) * bound) << "n " << c.n << " theta " << theta;
        EXPECT_LE(a_grey, a_white);
        EXPECT_NEAR(a_black, F, 1e-6) << "a black base leaves the bare interface";
      }
    }
  }
}

TEST(PlasticEnergy, NonlinearDarkensAColouredBase) {
  // ρ/(1 − ρ F_dr) < ρ/(1 − F_dr) for ρ < 1; equal for ρ = 1 and 0.
  const float n = 1.5f;
  const double fdr = fresnel_diffuse_reflectance(1.0 / n);
  const auto lin = make_plastic_bsdf(n, constant(0.4f), nullptr, false);
  const auto nonlin = make_plastic_bsdf(n, constant(0.4f), nullptr, true);
  SampledWavelengths w = SampledWavelengths::sample(0.5f);
  const Vec3 wi = direction_at(20), wo = direction_at(50, 170);
  const double ratio = nonlin->eval(kSi, wi, wo, w)[0] / lin->eval(kSi, wi, wo, w)[0];
  EXPECT_NEAR(ratio, (1 - fdr) / (1 - 0.4 * fdr), 1e-6);
}

TEST(PlasticLimits, BlackBaseIsTheBareFresnelMirror) {
  for (float n : {1.2f, 1.49f, 2.4f}) {
    const auto b = make_plastic_bsdf(n, constant(0.0f), nullptr, false);
    for (double theta : {0.0, 20.0, 45.0, 70.0, 85.0, 89.9}) {
      const Vec3 wi = direction_at(theta);
      for (float u1 : {0.0f, 0.5f, 0.999f}) {
        SampledWavelengths w = SampledWavelengths::sample(0.25f);
        const auto s = b->sample(kSi, wi, u1, Vec2(0.3f, 0.7f), w);
        ASSERT_TRUE(s);
        EXPECT_EQ(s->lobe, unsigned(kBsdfDeltaReflection)) << "no diffuse samples from a black base";
        EXPECT_EQ(s->pdf, 1.0f);
        const double F = fresnel_reference(1.0, n, wi.z);
        for (int k = 0; k < kNumWavelengths; ++k) EXPECT_NEAR(s->weight[k], F, 2e-6 + 2e-5 * F) << n << " " << theta;
      }
      SampledWavelengths w = SampledWavelengths::sample(0.1f);
      EXPECT_TRUE(b->eval(kSi, wi, direction_at(40, 200), w).is_black());
    }
  }
  // Normal incidence: ((n − 1)/(n + 1))² = 0.04 for n = 1.5.
  const auto b = make_plastic_bsdf(1.5f, constant(0.0f), nullptr, false);
  SampledWavelengths w = SampledWavelengths::sample(0.5f);
  EXPECT_NEAR(b->sample(kSi, Vec3(0, 0, 1), 0.5f, Vec2(0.5f, 0.5f), w)->weight[0], 0.04, 1e-6);
}

TEST(PlasticFurnace, WhiteSphereUnderUniformSky) {
  // A convex white plastic sphere under a uniform sky reflects the sky's radiance times its
  // albedo, 1 up to the F_dr fit's error (≤ 0.05 % at n = 1.49, PlasticEnergy), so the sphere
  // must match the sky within the noise of 64 spp over 16 pixels (~0.5 %).
  const test::SkyFurnace f = test::sphere_under_sky(
      R"(<bsdf type="plastic"><float name="diffuse_reflectance" value="1"/></bsdf>)", false);
  std::printf("plastic furnace: sphere (%.4f %.4f %.4f) sky (%.4f %.4f %.4f), invalid samples %lld\n", f.centre.x,
              f.centre.y, f.centre.z, f.corners.x, f.corners.y, f.corners.z, (long long)f.invalid_samples);
  EXPECT_EQ(f.invalid_samples, 0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.centre[c] / f.corners[c], 1.0, 0.015) << c;
  // Control: a grey base must be visibly darker.
  const test::SkyFurnace g = test::sphere_under_sky(
      R"(<bsdf type="plastic"><float name="diffuse_reflectance" value="0.5"/></bsdf>)", false);
  EXPECT_LT(g.centre.y / g.corners.y, 0.8);
}

// ------------------------------------------------------------------------------------ builder

std::string scene_with(const std::string& bsdf_xml) {
  return "<scene version=\"3.0.0\">\n"
         "  <sensor type=\"perspective\"><film type=\"hdrfilm\"><integer name=\"width\" value=\"4\"/>"
         "<integer name=\"height\" value=\"4\"/></film></sensor>\n"
         "  <shape type=\"sphere\">\n" + bsdf_xml + "\n  </shape>\n</scene>";
}

void expect_error(const std::string& bsdf_xml, const std::vector<std::string>& needles) {
  const std::string e = test::build_error(scene_with(bsdf_xml));
  for (const std::string& n : needles) EXPECT_NE(e.find(n), std::string::npos) << "'" << n << "' in: " << e;
}

TEST(PlasticBuilder, ErrorsNameFileLineAndParameter) {
  // The bsdf starts on line 4 of scene_with's text; its parameters follow on line 5.
  expect_error("<bsdf type=\"plastic\">\n<float name=\"int_ior\" value=\"-1.5\"/></bsdf>", {"bad.xml:5", "int_ior"});
  expect_error("<bsdf type=\"plastic\">\n<float name=\"int_ior\" value=\"nan\"/></bsdf>", {"bad.xml:5", "int_ior"});
  expect_error("<bsdf type=\"plastic\">\n<float name=\"ext_ior\" value=\"0\"/></bsdf>", {"bad.xml:5", "ext_ior"});
  expect_error("<bsdf type=\"plastic\">\n<float name=\"int_ior\" value=\"10\"/></bsdf>",
               {"bad.xml:5", "int_ior", "[0.1, 3]"});
  expect_error("<bsdf type=\"plastic\">\n<string name=\"int_ior\" value=\"glass:bk7\"/></bsdf>",
               {"bad.xml:5", "int_ior", "dispersive"});
  expect_error("<bsdf type=\"plastic\">\n<string name=\"int_ior\" value=\"kryptonite\"/></bsdf>",
               {"bad.xml:5", "int_ior", "polypropylene"});
  expect_error("<bsdf type=\"plastic\">\n<float name=\"diffuse_reflectance\" value=\"1.5\"/></bsdf>",
               {"bad.xml:5", "diffuse_reflectance"});
  expect_error("<bsdf type=\"plastic\">\n<rgb name=\"specular_reflectance\" value=\"-0.1, 0, 0\"/></bsdf>",
               {"bad.xml:5", "specular_reflectance"});
  expect_error("<bsdf type=\"plastic\">\n<string name=\"nonlinear\" value=\"yes\"/></bsdf>", {"bad.xml:5", "nonlinear"});
  expect_error("<bsdf type=\"plastic\">\n<float name=\"alpha\" value=\"0.1\"/></bsdf>",
               {"bad.xml:5", "unused parameter 'alpha'"});
  // Controls: Mitsuba's own snippets build.
  EXPECT_EQ(test::build_error(scene_with(R"(<bsdf type="plastic"/>)")), "(no error)");
  EXPECT_EQ(test::build_error(scene_with(R"(<bsdf type="plastic"><rgb name="diffuse_reflectance" value="0.940, 0.271, 0.361"/>
      <float name="int_ior" value="1.9"/></bsdf>)")),
            "(no error)");
  EXPECT_EQ(test::build_error(scene_with(R"(<bsdf type="plastic"><string name="int_ior" value="water"/>
      <boolean name="nonlinear" value="true"/><float name="specular_reflectance" value="0.5"/></bsdf>)")),
            "(no error)");
  EXPECT_NE(supported_plugins("bsdf").find("plastic"), std::string::npos);
}

TEST(PlasticBuilder, FactoryRejectsBadInput) {
  EXPECT_THROW(make_plastic_bsdf(0.05f, constant(0.5f), nullptr, false), std::invalid_argument);
  EXPECT_THROW(make_plastic_bsdf(std::nanf(""), constant(0.5f), nullptr, false), std::invalid_argument);
  EXPECT_THROW(make_plastic_bsdf(1.5f, nullptr, nullptr, false), std::invalid_argument);
  EXPECT_NO_THROW(make_plastic_bsdf(1.5f, constant(0.5f), nullptr, false));
}

}  // namespace
}  // namespace spectra
