// `plastic` (and `roughplastic`) against independent references: the diffuse Fresnel
// reflectance F_dr as the integral 2∫F(μ)μ dμ of the Fresnel equations (written out here with
// sines and cosines, Born & Wolf §1.5.2 eq. 21), the reciprocity relation of that integral,
// chi-square tests of the sampling with a control that must fail, reciprocity of eval, the
// albedo by numerical integration over the hemisphere (≤ 1, and 1 up to the F_dr fit's error for
// a white base), the bare Fresnel reflectance for a black base, a white furnace render, and the
// scene builder's errors. For `roughplastic` (Beckmann and GGX): its coating tables against an
// independent integral over the microfacet normals and their smooth limit (1 − F and F_dr),
// chi-square of its sampling with controls, reciprocity and weight = eval / pdf, the albedo of a
// white base (≤ 1 up to Mitsuba's R_int rule) and the smooth limit against `plastic`, a furnace
// render, and the builder's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "bsdf_test_helpers.h"
#include "chi2.h"
#include "render_helpers.h"
#include "spectra/bsdfs/plastic.h"
#include "spectra/bsdfs/roughdielectric.h"
#include "spectra/bsdfs/roughplastic.h"
#include "spectra/optics/ior.h"
#include "spectra/optics/microfacet.h"
#include "spectra/textures/spectrum_property.h"
#include "shared_data.h"
#include "bsdfs/rough_coating.h"

namespace spectra {
namespace {

using test::direction_at;
using test::fresnel_reference;
using test::sphere_scene_with;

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
      const auto r = chi2_of(*b, [&](Vec3 wo) { return double(b->pdf(kSi, wi, wo, SampledWavelengths::sample(0.5f))); }, wi, tests);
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
  const double p_diffuse = b->pdf(kSi, wi, Vec3(0, 0, 1), SampledWavelengths::sample(0.5f)) * kPi;  // (1 − P_specular) cos θ/π at θ = 0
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
      const float pdf = b->pdf(kSi, wi, s->wo, w);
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

void expect_error(const std::string& bsdf_xml, const std::vector<std::string>& needles) {
  const std::string e = test::build_error(sphere_scene_with(bsdf_xml));
  for (const std::string& n : needles) EXPECT_NE(e.find(n), std::string::npos) << "'" << n << "' in: " << e;
}

TEST(PlasticBuilder, ErrorsNameFileLineAndParameter) {
  // The bsdf starts on line 4 of sphere_scene_with's text; its parameters follow on line 5.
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
  EXPECT_EQ(test::build_error(sphere_scene_with(R"(<bsdf type="plastic"/>)")), "(no error)");
  EXPECT_EQ(test::build_error(sphere_scene_with(R"(<bsdf type="plastic"><rgb name="diffuse_reflectance" value="0.940, 0.271, 0.361"/>
      <float name="int_ior" value="1.9"/></bsdf>)")),
            "(no error)");
  EXPECT_EQ(test::build_error(sphere_scene_with(R"(<bsdf type="plastic"><string name="int_ior" value="water"/>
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

// ------------------------------------------------------------------------------- roughplastic

constexpr MicrofacetType kBeckmann = MicrofacetType::Beckmann, kGgx = MicrofacetType::Ggx;
const char* name_of(MicrofacetType t) { return t == kBeckmann ? "beckmann" : "ggx"; }

MicrofacetDistribution isotropic(MicrofacetType type, float alpha, bool visible = true) {
  return MicrofacetDistribution(alpha, alpha, visible, type);
}

// Single-scattering albedo of the rough interface's transmission (from outside, n) or internal
// reflection (from inside, 1/n) for wi = (√(1 − μ²), 0, μ), written as an integral over the
// hemisphere of microfacet normals, ∫ g(m) G1(wi, m) (wi·m) D(m) / cos θi dωm with g = (1 − F) G1(wt)
// or F G1(wr), by nested adaptive Simpson in (cos θm, φm) with the Fresnel equations and the
// refraction written out in double here: independent of the table's Gauss–Legendre rule over a
// normal sampler. Only D and G1 come from microfacet.h (they are tested in microfacet_test).
double coating_albedo_by_normals(const MicrofacetDistribution& d, double mu, double n, bool transmission) {
  const Vec3 wi(float(std::sqrt(1 - mu * mu)), 0.0f, float(mu));
  const double n1 = transmission ? 1.0 : n, n2 = transmission ? n : 1.0;
  const auto integrand = [&](double cos_m, double phi) {
    const double s = std::sqrt(std::max(0.0, 1 - cos_m * cos_m));
    const Vec3 m(float(s * std::cos(phi)), float(s * std::sin(phi)), float(cos_m));
    const double c = double(wi.x) * m.x + double(wi.z) * m.z;
    if (!(c > 0)) return 0.0;
    const double F = fresnel_reference(n1, n2, std::min(c, 1.0));
    double g;
    if (transmission) {
      // Refraction through m (Walter et al. 2007 eq. 40): wt = (k c − cos θt) m − k wi, k = n1/n2.
      const double k = n1 / n2, cos_t2 = 1 - k * k * (1 - c * c);
      if (cos_t2 <= 0) return 0.0;
      const double a = k * c - std::sqrt(cos_t2);
      const Vec3 wt = normalize(Vec3(float(a * m.x - k * wi.x), float(a * m.y), float(a * m.z - k * wi.z)));
      if (!(wt.z < 0)) return 0.0;
      g = (1 - F) * d.G1(wt, m);
    } else {
      const Vec3 wr(float(2 * c * m.x - wi.x), float(2 * c * m.y), float(2 * c * m.z - wi.z));
      if (!(wr.z > 0)) return 0.0;
      g = F * d.G1(wr, m);
    }
    return g * d.G1(wi, m) * c * d.D(m) / mu;
  };
  return test::adaptive_simpson(
      [&](double cos_m) {
        return test::adaptive_simpson([&](double phi) { return integrand(cos_m, phi); }, 0.0, 2 * kPi, 1e-7, 12, 8);
      },
      0.0, 1.0, 1e-6, 14, 16);
}

TEST(RoughCoating, SmoothLimitIsFresnelAndTheDiffuseFresnelReflectance) {
  const float n = 1.5f;
  for (MicrofacetType type : {kBeckmann, kGgx}) {
    const RoughCoating c = precompute_rough_coating(isotropic(type, 1e-4f), n);
    double worst = 0, rule = 0, worst_mu = 0;
    for (int j = 0; j < RoughCoating::kResolution; ++j) {
      const double mu = std::max(1e-6, j / 63.0);
      rule += 2 * mu * fresnel_reference(n, 1.0, mu) / RoughCoating::kResolution;
      // At μ = 1e-6 (node 0) α tan θ = 100: no coating is smooth at grazing incidence.
      if (j == 0) continue;
      const double e = std::fabs(c.external_transmittance[size_t(j)] - (1 - fresnel_reference(1.0, n, mu)));
      if (e > worst) worst = e, worst_mu = mu;
    }
    const double exact = diffuse_fresnel_integral(n, 1.0);
    std::printf("rough coating %s alpha=1e-4 n=1.5: max |T - (1 - F)| %.2e at mu %.4f; R_int %.6f, Mitsuba's 64-node rule on "
                "the smooth F %.6f, exact F_dr %.6f (rule %+.2f%%)\n",
                name_of(type), worst, worst_mu, c.internal_reflectance, rule, exact, 100 * (rule / exact - 1));
    EXPECT_LT(worst, 2e-3);
    EXPECT_NEAR(c.internal_reflectance, rule, 2e-3);
    EXPECT_NEAR(c.internal_reflectance, exact, 0.02 * exact) << "the rule's bias stays small";
    // Linear interpolation between the nodes.
    EXPECT_NEAR(c.transmittance(0.5f / 63), 0.5 * (c.external_transmittance[0] + c.external_transmittance[1]), 1e-6);
    EXPECT_EQ(c.transmittance(1.0f), c.external_transmittance.back());
    EXPECT_EQ(c.transmittance(2.0f), c.external_transmittance.back());
  }
}

TEST(RoughCoating, TablesMatchAnIntegralOverNormals) {
  const int nodes[] = {3, 12, 32, 50, 63};
  for (MicrofacetType type : {kBeckmann, kGgx}) {
    for (float alpha : {0.1f, 0.3f, 0.7f}) {
      const MicrofacetDistribution d = isotropic(type, alpha, /*visible=*/false);  // tables ignore it
      const RoughCoating c = precompute_rough_coating(d, 1.5f);
      double worst_t = 0, worst_r = 0, rule = 0;
      for (int j : nodes) {
        const double mu = j / 63.0;
        const double t = coating_albedo_by_normals(d, mu, 1.5, true), r = coating_albedo_by_normals(d, mu, 1.5, false);
        worst_t = std::max(worst_t, std::fabs(c.external_transmittance[size_t(j)] - t));
        worst_r = std::max(worst_r, std::fabs(c.internal_albedo[size_t(j)] - r));
        EXPECT_NEAR(c.external_transmittance[size_t(j)], t, 1e-3) << name_of(type) << " " << alpha << " " << mu;
        EXPECT_NEAR(c.internal_albedo[size_t(j)], r, 1e-3) << name_of(type) << " " << alpha << " " << mu;
      }
      for (int j = 0; j < RoughCoating::kResolution; ++j)
        rule += 2 * std::max(1e-6, j / 63.0) * c.internal_albedo[size_t(j)] / RoughCoating::kResolution;
      std::printf("rough coating %s alpha=%.1f n=1.5: worst |table - integral over normals| T %.1e, R %.1e at "
                  "mu = j/63, j in {3,12,32,50,63}; T(0.5) %.5f, T(1) %.5f, R_int %.5f\n",
                  name_of(type), alpha, worst_t, worst_r, c.transmittance(0.5f), c.external_transmittance.back(),
                  c.internal_reflectance);
      EXPECT_NEAR(c.internal_reflectance, rule, 1e-6);  // Mitsuba's rule over the nodes
    }
  }
  // Control: the two distributions give measurably different tables at the same alpha.
  const RoughCoating b = precompute_rough_coating(isotropic(kBeckmann, 0.7f), 1.5f);
  const RoughCoating g = precompute_rough_coating(isotropic(kGgx, 0.7f), 1.5f);
  EXPECT_GT(std::fabs(b.external_transmittance[6] - g.external_transmittance[6]), 5e-3);
  EXPECT_GT(std::fabs(b.internal_reflectance - g.internal_reflectance), 0.05);
}

std::unique_ptr<Bsdf> roughplastic(MicrofacetType type, float alpha, bool visible = true, float rho = 0.5f,
                                   bool nonlinear = false, float n = 1.5f) {
  return make_roughplastic_bsdf(n, isotropic(type, alpha, visible), constant(rho), nullptr, nonlinear);
}

test::ChiSquareResult rough_chi2(const Bsdf& b, const std::function<double(Vec3)>& pdf, Vec3 wi, int tests) {
  test::Chi2Options o;
  o.cos_theta_bins = 60;
  o.phi_bins = 80;
  o.test_count = tests;
  o.integration_eps = 1e-7;
  o.integration_max_depth = 10;
  SampledWavelengths w = SampledWavelengths::sample(0.4f);
  return test::chi2_test(
      [&](Vec2 u, float u1) -> std::optional<Vec3> {
        const auto s = b.sample(kSi, wi, u1, u, w);
        if (!s) return std::nullopt;
        return s->wo;
      },
      pdf, 300000, o);
}

TEST(RoughPlasticSampling, ChiSquareAgainstPdf) {
  const std::vector<double> angles = {0, 45, 80};
  std::vector<std::unique_ptr<Bsdf>> bsdfs;
  bsdfs.push_back(roughplastic(kBeckmann, 0.1f));
  bsdfs.push_back(roughplastic(kBeckmann, 0.4f, true, 0.8f, true));
  bsdfs.push_back(roughplastic(kGgx, 0.1f));
  bsdfs.push_back(roughplastic(kGgx, 0.3f, true, 0.8f, true));
  bsdfs.push_back(roughplastic(kGgx, 0.3f, false, 0.2f));
  bsdfs.push_back(make_roughplastic_bsdf(1.9f, isotropic(kBeckmann, 0.2f), rgb({0.94f, 0.271f, 0.361f}),
                                         constant(0.3f), false));
  const int tests = int(bsdfs.size() * angles.size());
  for (size_t i = 0; i < bsdfs.size(); ++i) {
    for (double theta : angles) {
      const Vec3 wi = direction_at(theta);
      const Bsdf& b = *bsdfs[i];
      const auto r = rough_chi2(b, [&](Vec3 wo) { return double(b.pdf(kSi, wi, wo, SampledWavelengths::sample(0.5f))); }, wi, tests);
      std::printf("roughplastic chi2 %s theta_i=%g: X^2=%.1f dof=%d p=%.3g pdf integral=%.5f valid=%.5f\n",
                  b.to_string().c_str(), theta, r.statistic, r.dof, r.p_value, r.pdf_integral, r.valid_fraction);
      EXPECT_TRUE(r.passed) << r.report;
    }
  }
}

TEST(RoughPlasticSampling, ChiSquareControlsFail) {
  const Vec3 wi = direction_at(30);
  // The sampler of alpha 0.1 against the pdf of alpha 0.15, and Beckmann's sampler against GGX's
  // pdf at the same alpha.
  const auto sampler = roughplastic(kBeckmann, 0.1f), wrong_alpha = roughplastic(kBeckmann, 0.15f);
  const auto ggx_pdf = roughplastic(kGgx, 0.1f);
  for (const Bsdf* wrong : {wrong_alpha.get(), ggx_pdf.get()}) {
    const auto r = rough_chi2(*sampler, [&](Vec3 wo) { return double(wrong->pdf(kSi, wi, wo, SampledWavelengths::sample(0.5f))); }, wi, 1);
    std::printf("roughplastic chi2 control (pdf of %s): X^2=%.1f dof=%d p=%.3g (%s)\n", wrong->to_string().c_str(),
                r.statistic, r.dof, r.p_value, r.passed ? "passed: BAD" : "rejected, as it must be");
    EXPECT_FALSE(r.passed);
  }
}

TEST(RoughPlasticEval, ReciprocalAndWeightIsEvalOverPdf) {
  for (MicrofacetType type : {kBeckmann, kGgx}) {
    const auto b = make_roughplastic_bsdf(1.6f, isotropic(type, 0.2f), rgb({0.2f, 0.6f, 0.9f}), constant(0.8f), true);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    SampledWavelengths w = SampledWavelengths::sample(0.3f);
    double worst = 0;
    int samples = 0;
    for (int i = 0; i < 1000; ++i) {
      const Vec3 a = direction_at(89.9 * u(rng), 360 * u(rng)), c = direction_at(89.9 * u(rng), 360 * u(rng));
      const SampledSpectrum f_ac = b->eval(kSi, a, c, w), f_ca = b->eval(kSi, c, a, w);
      for (int k = 0; k < kNumWavelengths; ++k) {
        ASSERT_GT(f_ac[k], 0.0f);
        worst = std::max(worst, std::fabs((double(f_ac[k]) / c.z) / (double(f_ca[k]) / a.z) - 1));
      }
      const auto s = b->sample(kSi, a, float(u(rng)), Vec2(float(u(rng)), float(u(rng))), w);
      if (!s) continue;
      ++samples;
      const SampledSpectrum f = b->eval(kSi, a, s->wo, w);
      EXPECT_NEAR(s->pdf, b->pdf(kSi, a, s->wo, w), 1e-4f * s->pdf);
      for (int k = 0; k < kNumWavelengths; ++k) EXPECT_NEAR(s->weight[k], f[k] / s->pdf, 1e-4f * s->weight[k]);
    }
    std::printf("roughplastic %s reciprocity: worst relative difference %.2e; %d samples\n", name_of(type), worst,
                samples);
    EXPECT_LT(worst, 1e-4);
    EXPECT_GT(samples, 900);
    EXPECT_FALSE(b->sample(kSi, Vec3(0.6f, 0, -0.8f), 0.5f, Vec2(0.5f, 0.5f), w)) << "one-sided, as Mitsuba";
    EXPECT_TRUE(b->eval(kSi, Vec3(0.6f, 0, -0.8f), Vec3(0, 0, 1), w).is_black());
  }
}

// The directional albedo by the BSDF's own sampler (checked by the chi-square tests above): the
// mean sample weight over a jittered 256 × 256 grid, and its standard error. The narrow glossy
// lobes at small alpha defeat the quadrature of `albedo` above.
struct SampledAlbedo {
  double mean = 0, standard_error = 0;
};
SampledAlbedo albedo_by_sampling(const Bsdf& b, Vec3 wi, float wavelength_u = 0.6f) {
  constexpr int kGrid = 256;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  double sum = 0, sum2 = 0;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      SampledWavelengths w = SampledWavelengths::sample(wavelength_u);
      const auto s = b.sample(kSi, wi, u(rng), Vec2((i + u(rng)) / kGrid, (j + u(rng)) / kGrid), w);
      const double x = s ? double(s->weight[0]) : 0.0;
      sum += x;
      sum2 += x * x;
    }
  const double n = double(kGrid) * kGrid, mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

TEST(RoughPlasticEnergy, WhiteAlbedoAtMostOneAndLossGrowsWithRoughness) {
  const double thetas[] = {0.0, 45.0, 80.0};
  for (MicrofacetType type : {kBeckmann, kGgx}) {
    double previous[3] = {2, 2, 2};
    for (float alpha : {0.05f, 0.2f, 0.5f}) {
      const auto white_bsdf = roughplastic(type, alpha, true, 1.0f), black_bsdf = roughplastic(type, alpha, true, 0.0f);
      for (int t = 0; t < 3; ++t) {
        const double theta = thetas[t];
        const Vec3 wi = direction_at(theta);
        const SampledAlbedo white = albedo_by_sampling(*white_bsdf, wi), black = albedo_by_sampling(*black_bsdf, wi);
        std::printf("roughplastic %s alpha=%.2f theta_i=%2.0f: albedo white %.4f ± %.4f, black (glossy only) %.4f\n",
                    name_of(type), alpha, theta, white.mean, white.standard_error, black.mean);
        // Single-scattering microfacets lose the energy of masked paths, so ≤ 1, up to Mitsuba's
        // 64-node rule for R_int (≤ 1.5 %, RoughCoating) on the diffuse part.
        EXPECT_LE(white.mean, 1.0 + 0.015 * (1 - black.mean) + 4 * white.standard_error);
        EXPECT_LE(black.mean, white.mean);
        // The loss grows with roughness: each crossing of the coating and each internal reflection
        // loses the light that microfacets mask (rough_bsdf_test bounds it for roughdielectric).
        EXPECT_LT(white.mean, previous[t] + 4 * white.standard_error) << name_of(type) << " " << alpha << " " << theta;
        previous[t] = white.mean;
      }
    }
  }
}

TEST(RoughPlasticEval, GlossyLobeIsTheRoughDielectricReflection) {
  // With a black base only the coating's reflection is left, which must be `roughdielectric`'s
  // reflection lobe for the same distribution and indices (F D G / (4 cos θi), Walter eq. 20, in
  // another plugin's code).
  for (MicrofacetType type : {kBeckmann, kGgx}) {
    const MicrofacetDistribution d = isotropic(type, 0.25f);
    const auto plastic = make_roughplastic_bsdf(1.5f, d, constant(0.0f), nullptr, false);
    const auto glass = make_roughdielectric_bsdf(d, make_constant(1.5), make_constant(1.0), nullptr, nullptr);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double worst = 0;
    int compared = 0;
    for (int i = 0; i < 500; ++i) {
      const Vec3 wi = direction_at(89 * u(rng), 360 * u(rng)), wo = direction_at(89 * u(rng), 360 * u(rng));
      SampledWavelengths w1 = SampledWavelengths::sample(0.5f), w2 = w1;
      const double p = plastic->eval(kSi, wi, wo, w1)[0], g = glass->eval(kSi, wi, wo, w2)[0];
      if (g == 0) {  // masked (G = 0): nothing in either
        EXPECT_EQ(p, 0.0);
        continue;
      }
      ++compared;
      worst = std::max(worst, std::fabs(p / g - 1));
    }
    std::printf("roughplastic %s black base vs roughdielectric reflection: %d pairs, worst relative difference %.2e\n",
                name_of(type), compared, worst);
    EXPECT_GT(compared, 400);
    EXPECT_LT(worst, 1e-4);
  }
}

TEST(RoughPlasticEnergy, SmoothLimitIsPlastic) {
  // The diffuse lobe of roughplastic(1e-4) is plastic's, up to R_int (the rule) against F_dr (the
  // fit), ~1 %.
  for (MicrofacetType type : {kBeckmann, kGgx}) {
    const auto rough = roughplastic(type, 1e-4f, true, 0.5f);
    const auto smooth = make_plastic_bsdf(1.5f, constant(0.5f), nullptr, false);
    SampledWavelengths w = SampledWavelengths::sample(0.2f);
    for (double ti : {0.0, 40.0, 75.0}) {
      for (double to : {10.0, 55.0, 85.0}) {
        const Vec3 wi = direction_at(ti, 0), wo = direction_at(to, 100);
        EXPECT_NEAR(rough->eval(kSi, wi, wo, w)[0] / smooth->eval(kSi, wi, wo, w)[0], 1.0, 0.025) << ti << " " << to;
      }
    }
  }
}

TEST(RoughPlasticFurnace, WhiteSphereUnderUniformSkyShowsItsAlbedo) {
  // A convex white sphere under a uniform sky: each camera ray scatters once into the sky (base
  // and coating are one BSDF), so the centre shows the albedo near normal incidence, through the
  // path integrator's light sampling, MIS and BSDF sampling.
  for (MicrofacetType type : {kBeckmann, kGgx}) {
    const test::SkyFurnace f = test::sphere_under_sky(
        std::string(R"(<bsdf type="roughplastic"><float name="alpha" value="0.3"/><string name="distribution" value=")") +
            name_of(type) + R"("/><float name="diffuse_reflectance" value="1"/></bsdf>)",
        false);
    const SampledAlbedo a =
        albedo_by_sampling(*roughplastic(type, 0.3f, true, 1.0f, false, 1.49f / 1.000277f), direction_at(8.0));
    std::printf("roughplastic %s furnace alpha 0.3: sphere/sky (%.4f %.4f %.4f), albedo at 8 deg %.4f, invalid %lld\n",
                name_of(type), f.centre.x / f.corners.x, f.centre.y / f.corners.y, f.centre.z / f.corners.z, a.mean,
                (long long)f.invalid_samples);
    EXPECT_EQ(f.invalid_samples, 0);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.centre[c] / f.corners[c], a.mean, 0.02) << c;
  }
}

TEST(RoughPlasticBuilder, DefaultIsBeckmannAsMitsuba) {
  const std::string xml = R"(<scene version="3.0.0"><bsdf type="roughplastic" id="p"/></scene>)";
  const SceneDescription desc = parse_scene_description(xml, "inline.xml");
  const auto b = build_roughplastic_bsdf(*desc.root->children.at(0));
  EXPECT_NE(b->to_string().find("beckmann(alpha=0.1"), std::string::npos) << b->to_string();
  // The default's eval equals the Beckmann factory's and differs from GGX's at the same alpha:
  // wo mirrors wi about a normal 5° off the macro normal, where Beckmann's D is 1.45 times GGX's
  // and the glossy lobe outweighs the diffuse one.
  SampledWavelengths w1 = SampledWavelengths::sample(0.5f), w2 = w1, w3 = w1;
  const Vec3 wi = direction_at(50, 0), m = direction_at(5, 90);
  const Vec3 wo = m * (2 * dot(wi, m)) - wi;
  const float eta = 1.49f / 1.000277f;
  const auto beckmann = make_roughplastic_bsdf(eta, isotropic(kBeckmann, 0.1f), constant(0.5f), nullptr, false);
  const auto ggx = make_roughplastic_bsdf(eta, isotropic(kGgx, 0.1f), constant(0.5f), nullptr, false);
  const float f = b->eval(kSi, wi, wo, w1)[0], f_beckmann = beckmann->eval(kSi, wi, wo, w2)[0];
  const float f_ggx = ggx->eval(kSi, wi, wo, w3)[0];
  std::printf("roughplastic default: eval %.5f, Beckmann factory %.5f, GGX factory %.5f\n", f, f_beckmann, f_ggx);
  EXPECT_NEAR(f, f_beckmann, 1e-5f * f_beckmann);
  EXPECT_GT(std::fabs(f_ggx / f_beckmann - 1), 0.2f);
}

TEST(RoughPlasticBuilder, ErrorsNameFileLineAndParameter) {
  // The bsdf starts on line 4 of sphere_scene_with's text; its parameters follow on line 5.
  expect_error("<bsdf type=\"roughplastic\">\n<float name=\"int_ior\" value=\"1\"/><float name=\"ext_ior\" value=\"1\"/></bsdf>",
               {"bad.xml:5", "int_ior", "differ"});
  expect_error("<bsdf type=\"roughplastic\">\n<string name=\"distribution\" value=\"phong\"/></bsdf>",
               {"bad.xml:5", "distribution", "phong", "beckmann"});
  expect_error("<bsdf type=\"roughplastic\">\n<float name=\"alpha\" value=\"-0.1\"/></bsdf>", {"bad.xml:5", "alpha"});
  expect_error("<bsdf type=\"roughplastic\">\n<float name=\"alpha\" value=\"inf\"/></bsdf>", {"bad.xml:5", "alpha"});
  expect_error("<bsdf type=\"roughplastic\">\n<float name=\"alpha_u\" value=\"0.1\"/><float name=\"alpha_v\" value=\"0.2\"/></bsdf>",
               {"bad.xml:5", "alpha_u", "anisotropic"});
  expect_error("<bsdf type=\"roughplastic\">\n<texture type=\"checkerboard\" name=\"alpha\"/></bsdf>",
               {"bad.xml:5", "alpha", "texture"});
  expect_error("<bsdf type=\"roughplastic\">\n<string name=\"int_ior\" value=\"glass:sf11\"/></bsdf>",
               {"bad.xml:5", "int_ior", "dispersive"});
  expect_error("<bsdf type=\"roughplastic\">\n<float name=\"int_ior\" value=\"10\"/></bsdf>",
               {"bad.xml:5", "int_ior", "[0.1, 3]"});
  expect_error("<bsdf type=\"roughplastic\">\n<float name=\"diffuse_reflectance\" value=\"-1\"/></bsdf>",
               {"bad.xml:5", "diffuse_reflectance"});
  expect_error("<bsdf type=\"roughplastic\">\n<float name=\"alhpa\" value=\"0.1\"/></bsdf>",
               {"bad.xml:5", "unused parameter 'alhpa'"});
  // Controls: Mitsuba's forms build.
  EXPECT_EQ(test::build_error(sphere_scene_with(R"(<bsdf type="roughplastic"/>)")), "(no error)");
  EXPECT_EQ(test::build_error(sphere_scene_with(R"(<bsdf type="roughplastic"><float name="alpha" value="0.01"/>
      <string name="distribution" value="ggx"/><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/>
      <boolean name="nonlinear" value="true"/><boolean name="sample_visible" value="false"/></bsdf>)")),
            "(no error)");
  EXPECT_EQ(test::build_error(sphere_scene_with(R"(<bsdf type="roughplastic"><string name="distribution" value="beckmann"/>
      <rgb name="diffuse_reflectance" value="0.1, 0.27, 0.36"/><float name="specular_reflectance" value="0.5"/></bsdf>)")),
            "(no error)");
  EXPECT_NE(supported_plugins("bsdf").find("roughplastic"), std::string::npos);
  EXPECT_THROW(make_roughplastic_bsdf(1.0f, isotropic(kBeckmann, 0.1f), constant(0.5f), nullptr, false),
               std::invalid_argument);
  EXPECT_THROW(make_roughplastic_bsdf(1.5f, MicrofacetDistribution(0.1f, 0.2f), constant(0.5f), nullptr, false),
               std::invalid_argument);
  EXPECT_THROW(make_roughplastic_bsdf(1.5f, isotropic(kGgx, 0.1f), nullptr, nullptr, false), std::invalid_argument);
}

TEST(RoughPlasticBuilder, ThirdPartyStaircaseBuilds) {
  // bb_staircase2 (Mitsuba 0.5 syntax, upgraded in memory) has two GGX roughplastic materials
  // with JPEG textures; it stopped at the unknown plugin before roughplastic existed.
  const std::string path = SPECTRA_SHARED_DIR "/thirdparty-scenes/bb_staircase2/staircase2/scene.xml";
  if (test::shared_data_missing(path)) GTEST_SKIP() << "no " << path << " (the project's ../shared)";
  std::string error = "(no error)";
  try {
    build_scene(load_scene_description(path));
  } catch (const std::exception& e) {
    error = e.what();
  }
  EXPECT_EQ(error, "(no error)");
}

}  // namespace
}  // namespace spectra
