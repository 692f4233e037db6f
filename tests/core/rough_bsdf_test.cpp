// `roughconductor` and `roughdielectric` (GGX, Walter et al. 2007): chi-square tests of their
// sampling against their pdf for reflection and transmission (several roughnesses, anisotropic,
// incidence from outside and from inside the glass), with wrong pdfs that must fail; sample
// weights against eval / pdf; white furnaces that state and bound the single-scatter energy loss;
// the smooth limit against the closed-form Fresnel reflectance (Born & Wolf §1.5.2, §14.2);
// dispersion; a render-level furnace; and the scene builder's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "bsdf_test_helpers.h"
#include "bsdf_chi2.h"
#include "chi2.h"
#include "render_helpers.h"
#include "spectra/bsdfs/roughconductor.h"
#include "spectra/bsdfs/roughdielectric.h"
#include "spectra/optics/ior.h"
#include "spectra/render/scene_builder.h"

namespace spectra {
namespace {

using test::Albedo;
using test::direction_at;
using test::fresnel_reference;

constexpr double kPiD = 3.14159265358979323846;
const SurfaceInteraction kSi{};

std::unique_ptr<Bsdf> rough_metal(float au, float av, std::shared_ptr<Spectrum> eta = nullptr,
                                  std::shared_ptr<Spectrum> k = nullptr, bool visible = true) {
  return make_roughconductor_bsdf(MicrofacetDistribution(au, av, visible), std::move(eta), std::move(k), nullptr);
}
std::unique_ptr<Bsdf> gold(float au, float av) {
  // Au near 550 nm (n ≈ 0.35, k ≈ 2.7): a coloured, strongly angle-dependent Fresnel term.
  return rough_metal(au, av, make_uniform_spectrum(0.35f), make_uniform_spectrum(2.7f));
}
std::unique_ptr<Bsdf> rough_glass(float au, float av, double n_int = 1.5, double n_ext = 1.0, bool visible = true) {
  return make_roughdielectric_bsdf(MicrofacetDistribution(au, av, visible), make_constant(n_int), make_constant(n_ext),
                                   nullptr, nullptr);
}

// ---------------------------------------------------------------------------------- chi-square

constexpr int kSamples = 300000;
constexpr int kPassingChi2Tests = 12 + 1 + 24 + 2 + 1 + 3;

test::Chi2Options options_for(float alpha_min) {
  test::Chi2Options o;
  o.test_count = kPassingChi2Tests;
  o.cos_theta_bins = alpha_min < 0.4f ? 100 : 40;
  o.phi_bins = 36;
  // The pdfs are float functions: a per-bin tolerance far below their round-off would only make
  // the adaptive quadrature recurse to its limit.
  o.integration_eps = 1e-7;
  o.integration_max_depth = 10;
  return o;
}

test::ChiSquareResult bsdf_chi2(const Bsdf& sampler, const Bsdf& density, Vec3 wi, float alpha_min) {
  return test::bsdf_chi2(sampler, density, wi, kSamples, options_for(alpha_min));
}

struct Roughness {
  float u, v;
};
const Roughness kRoughness[] = {{0.2f, 0.2f}, {0.5f, 0.5f}, {1.0f, 1.0f}, {0.15f, 0.5f}};

TEST(RoughChi2, ConductorSamplingFollowsPdf) {
  for (const Roughness& a : kRoughness) {
    const auto b = gold(a.u, a.v);
    for (double theta : {0.0, 40.0, 75.0}) {
      const auto r = bsdf_chi2(*b, *b, direction_at(theta), std::min(a.u, a.v));
      std::printf("roughconductor (%.2f, %.2f) theta_i %4.1f: p = %.3g, pdf integral %.4f, valid %.4f\n", a.u, a.v,
                  theta, r.p_value, r.pdf_integral, r.valid_fraction);
      EXPECT_TRUE(r.passed) << b->to_string() << " theta_i " << theta << "\n" << r.report;
    }
  }
  const auto plain = rough_metal(0.3f, 0.3f, nullptr, nullptr, /*visible=*/false);
  const auto r = bsdf_chi2(*plain, *plain, direction_at(50.0), 0.3f);
  EXPECT_TRUE(r.passed) << plain->to_string() << "\n" << r.report;
  const auto beckmann = make_roughconductor_bsdf(MicrofacetDistribution(0.2f, 0.45f, true, MicrofacetType::Beckmann),
                                                 make_uniform_spectrum(0.35f), make_uniform_spectrum(2.7f), nullptr);
  const auto rb = bsdf_chi2(*beckmann, *beckmann, direction_at(50.0), 0.2f);
  EXPECT_TRUE(rb.passed) << beckmann->to_string() << "\n" << rb.report;
}

TEST(RoughChi2, DielectricReflectionAndTransmissionFollowPdf) {
  for (const Roughness& a : kRoughness) {
    const auto b = rough_glass(a.u, a.v);
    for (bool inside : {false, true}) {
      // From inside, 50° and 75° are past the critical angle (41.8°) of the smooth interface.
      for (double theta : inside ? std::vector<double>{20.0, 50.0, 75.0} : std::vector<double>{0.0, 40.0, 75.0}) {
        const auto r = bsdf_chi2(*b, *b, direction_at(theta, 30.0, inside), std::min(a.u, a.v));
        std::printf("roughdielectric (%.2f, %.2f) %s theta_i %4.1f: p = %.3g, pdf integral %.4f, valid %.4f\n", a.u,
                    a.v, inside ? "inside " : "outside", theta, r.p_value, r.pdf_integral, r.valid_fraction);
        EXPECT_TRUE(r.passed) << b->to_string() << (inside ? " inside" : " outside") << " theta_i " << theta << "\n"
                              << r.report;
      }
    }
  }
  const auto plain = rough_glass(0.4f, 0.4f, 1.5, 1.0, /*visible=*/false);
  const auto beckmann = make_roughdielectric_bsdf(MicrofacetDistribution(0.3f, 0.3f, true, MicrofacetType::Beckmann),
                                                  make_constant(1.5), make_constant(1.0), nullptr, nullptr);
  for (bool inside : {false, true}) {
    const auto r = bsdf_chi2(*plain, *plain, direction_at(inside ? 30.0 : 50.0, 30.0, inside), 0.4f);
    EXPECT_TRUE(r.passed) << plain->to_string() << "\n" << r.report;
    const auto rb = bsdf_chi2(*beckmann, *beckmann, direction_at(inside ? 30.0 : 50.0, 30.0, inside), 0.3f);
    EXPECT_TRUE(rb.passed) << beckmann->to_string() << "\n" << rb.report;
  }
}

TEST(RoughChi2, DispersiveGlassFollowsTheHeroWavelengthPdf) {
  // With a dispersive index the direction depends on the hero wavelength; the pdf of that
  // wavelength comes from eval_and_sample (pdf() of the same wavelengths in
  // bsdf_pdf_wavelengths_test).
  const auto b = make_roughdielectric_bsdf(MicrofacetDistribution(0.3f, 0.3f), make_named_glass("sf11"), make_constant(1.0),
                                           nullptr, nullptr);
  const Vec3 wi = direction_at(35.0);
  const float u_lambda = 0.11f;
  const auto r = test::chi2_test(
      [&](Vec2 u, float u1) -> std::optional<Vec3> {
        SampledWavelengths w = SampledWavelengths::sample(u_lambda);
        const auto s = b->sample(kSi, wi, u1, u, w);
        if (!s) return std::nullopt;
        return s->wo;
      },
      [&](Vec3 wo) {
        SampledWavelengths w = SampledWavelengths::sample(u_lambda);
        return double(b->eval_and_sample(kSi, wi, &wo, 0.5f, Vec2(0.5f, 0.5f), w).pdf_light);
      },
      kSamples, options_for(0.3f));
  EXPECT_TRUE(r.passed) << r.report;
}

TEST(RoughChi2, WrongPdfsFail) {
  // Controls: the samples of one BSDF against the pdf of a slightly different one.
  const auto glass15 = rough_glass(0.5f, 0.5f, 1.5), glass16 = rough_glass(0.5f, 0.5f, 1.6);
  const auto wrong_eta = bsdf_chi2(*glass15, *glass16, direction_at(40.0), 0.5f);
  const auto metal5 = gold(0.5f, 0.5f), metal6 = gold(0.6f, 0.6f);
  const auto wrong_alpha = bsdf_chi2(*metal5, *metal6, direction_at(40.0), 0.5f);
  const auto aniso = gold(0.15f, 0.5f), swapped = gold(0.5f, 0.15f);
  const auto wrong_axis = bsdf_chi2(*aniso, *swapped, direction_at(40.0), 0.15f);
  std::printf("controls: eta 1.5 vs 1.6 p = %.3g (%s), alpha 0.5 vs 0.6 p = %.3g, swapped axes p = %.3g\n",
              wrong_eta.p_value, wrong_eta.failure.c_str(), wrong_alpha.p_value, wrong_axis.p_value);
  EXPECT_FALSE(wrong_eta.passed);
  EXPECT_FALSE(wrong_alpha.passed);
  EXPECT_FALSE(wrong_axis.passed);
}

// ------------------------------------------------------------------- weights, eval, pdf agree

TEST(RoughBsdf, SampleWeightIsEvalOverPdf) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  struct Case {
    std::shared_ptr<Bsdf> bsdf;
    bool inside;
  };
  const Case cases[] = {{gold(0.3f, 0.3f), false},           {gold(0.1f, 0.6f), false},
                        {rough_glass(0.3f, 0.3f), false},    {rough_glass(0.3f, 0.3f), true},
                        {rough_glass(0.1f, 0.6f), true},     {rough_glass(0.4f, 0.4f, 1.5, 1.0, false), true},
                        {rough_metal(0.4f, 0.4f, nullptr, nullptr, false), false},
                        {make_roughdielectric_bsdf(MicrofacetDistribution(0.3f, 0.5f, true, MicrofacetType::Beckmann),
                                                   make_constant(1.5), make_constant(1.0), nullptr, nullptr),
                         true}};
  for (const Case& c : cases) {
    int checked = 0, transmitted = 0;
    for (int j = 0; j < 4000; ++j) {
      const Vec3 wi = direction_at(89.0 * U(rng), 360.0 * U(rng), c.inside);
      SampledWavelengths w = SampledWavelengths::sample(U(rng));
      const auto s = c.bsdf->sample(kSi, wi, U(rng), Vec2(U(rng), U(rng)), w);
      if (!s) continue;
      ASSERT_TRUE(s->weight.is_finite() && std::isfinite(s->pdf) && s->pdf > 0);
      const SampledSpectrum f = c.bsdf->eval(kSi, wi, s->wo, w);
      const float pdf = c.bsdf->pdf(kSi, wi, s->wo, w);
      ASSERT_GT(pdf, 0.0f);
      EXPECT_NEAR(pdf, s->pdf, 2e-3f * s->pdf + 1e-6f);
      for (int i = 0; i < kNumWavelengths; ++i)
        EXPECT_NEAR(s->weight[i], f[i] / pdf, 2e-3f * s->weight[i] + 1e-6f) << c.bsdf->to_string();
      transmitted += (s->lobe == kBsdfGlossyTransmission);
      EXPECT_EQ(s->eta != 1.0f, s->lobe == kBsdfGlossyTransmission);
      ++checked;
    }
    EXPECT_GT(checked, 2000) << c.bsdf->to_string();
    std::printf("%s%s: %d samples checked, %d transmitted\n", c.bsdf->to_string().c_str(), c.inside ? " (inside)" : "",
                checked, transmitted);
  }
}

TEST(RoughBsdf, ConductorIsOneSided) {
  const auto b = gold(0.3f, 0.3f);
  SampledWavelengths w = SampledWavelengths::sample(0.5f);
  EXPECT_FALSE(b->sample(kSi, direction_at(30, 0, true), 0.5f, Vec2(0.3f, 0.6f), w));
  EXPECT_TRUE(b->eval(kSi, direction_at(30, 0, true), direction_at(30, 180, true), w).is_black());
  EXPECT_TRUE(b->eval(kSi, direction_at(30), direction_at(30, 180, true), w).is_black());
  EXPECT_EQ(b->pdf(kSi, direction_at(30), direction_at(30, 180, true), w), 0.0f);
}

// ------------------------------------------------------------------------------- white furnace

// The directional albedo (test::albedo) at the wavelengths of u_lambda = 0.5: it is ≤ 1, and
// 1 − albedo is the energy the single-scatter model loses.
Albedo albedo(const Bsdf& b, Vec3 wi, int n = 256) {
  return test::albedo(b, wi, SampledWavelengths::sample(0.5f), n);
}

TEST(Furnace, MirrorMicrofacetLossGrowsWithRoughness) {
  // material none: F = 1, so everything missing from 1 is the single-scatter loss of Smith GGX.
  for (double theta : {0.0, 60.0}) {
    double previous = -1;
    for (float alpha : {0.01f, 0.05f, 0.2f, 0.5f, 1.0f}) {
      const float e = albedo(*rough_metal(alpha, alpha), direction_at(theta)).total[0];
      const double loss = 1.0 - e;
      std::printf("roughconductor none: alpha %.2f theta_i %2.0f: albedo %.4f, loss %.4f\n", alpha, theta, e, loss);
      EXPECT_LE(e, 1.0f + 1e-4f);
      EXPECT_GT(loss, previous) << "alpha " << alpha;
      previous = loss;
      if (alpha == 0.01f) EXPECT_LT(loss, 2e-3);
    }
  }
}

TEST(Furnace, MirrorAlbedoAtUnitRoughnessHasAClosedForm) {
  // At α = 1, D(m) = 1/π on the whole hemisphere and G1(μ) = 2μ / (1 + μ) (Λ = (1/μ − 1) / 2),
  // every wo above the surface has a valid half vector, so
  //   E(μi) = G1(μi) / (4π μi) ∫ G1(μo) dωo = G1(μi) (1 − ln 2) / μi = 2 (1 − ln 2) / (1 + μi):
  // the single-scatter loss at normal incidence is ln 2 ≈ 0.693 (the height-correlated Smith G
  // gives the same at μi = 1, since Λ(+z) = 0). Kulla & Conty 2017's loss figures are plotted
  // against r = √α, so their r = 1 is this α = 1.
  for (double theta : {0.0, 30.0, 60.0, 80.0}) {
    const double mu = std::cos(theta * kPiD / 180), expected = 2 * (1 - std::log(2.0)) / (1 + mu);
    const float e = albedo(*rough_metal(1.0f, 1.0f), direction_at(theta)).total[0];
    std::printf("alpha 1, theta_i %2.0f: albedo %.4f, closed form %.4f, loss %.4f\n", theta, e, expected, 1 - e);
    EXPECT_NEAR(e, expected, 2e-3) << "theta " << theta;
  }
}

TEST(Furnace, MirrorAlbedoByQuadratureMatchesSampling) {
  // At normal incidence the reflected lobe is centred on +z: integrate eval over the upper
  // hemisphere directly (midpoint rule in cos θ and φ), independently of the sampling routine.
  for (float alpha : {0.5f, 1.0f}) {
    const auto b = rough_metal(alpha, alpha);
    const Vec3 wi(0, 0, 1);
    SampledWavelengths w = SampledWavelengths::sample(0.5f);
    const int nz = 2000, nphi = 8;  // isotropic at normal incidence: φ barely matters
    double sum = 0;
    for (int i = 0; i < nz; ++i)
      for (int j = 0; j < nphi; ++j) {
        const double z = (i + 0.5) / nz, phi = 2 * kPiD * (j + 0.5) / nphi, s = std::sqrt(1 - z * z);
        sum += b->eval(kSi, wi, Vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), float(z)), w)[0];
      }
    const double quadrature = sum * 2 * kPiD / (double(nz) * nphi);
    const double sampled = albedo(*b, wi).total[0];
    std::printf("alpha %.1f normal incidence: albedo by quadrature %.4f, by sampling %.4f\n", alpha, quadrature, sampled);
    EXPECT_NEAR(quadrature, sampled, 2e-3);
  }
}

TEST(Furnace, SmoothLimitOfGoldIsTheFresnelReflectance) {
  // As α → 0 the rough conductor becomes the smooth one: the albedo at normal incidence is the
  // closed-form R = ((n−1)² + k²) / ((n+1)² + k²).
  const double n = 0.35, k = 2.7, R = ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
  const float e = albedo(*gold(0.01f, 0.01f), Vec3(0, 0, 1)).total[0];
  std::printf("gold alpha 0.01: albedo %.5f, Fresnel R %.5f\n", e, R);
  EXPECT_NEAR(e, R, 3e-3 * R);
}

TEST(Furnace, SmoothLimitOfRoughGlassIsFresnelWithRPlusTOne) {
  // At α = 0.005 the rough interface is smooth for all purposes: R is the Fresnel reflectance and
  // R + T = 1 (energy), from both sides, including total internal reflection from inside. This
  // checks the refraction Jacobian and the radiance-mode factor of eval and sample.
  const auto b = rough_glass(0.005f, 0.005f);
  for (bool inside : {false, true})
    for (double theta : {0.0, 30.0, 60.0, 80.0}) {
      const Albedo a = albedo(*b, direction_at(theta, 30.0, inside), 384);
      const double R = inside ? fresnel_reference(1.5, 1.0, std::cos(theta * kPiD / 180))
                              : fresnel_reference(1.0, 1.5, std::cos(theta * kPiD / 180));
      std::printf("glass alpha 0.005 %s theta %2.0f: R %.4f (Fresnel %.4f), R + T %.4f\n", inside ? "inside " : "outside",
                  theta, a.reflected[0], R, a.total[0]);
      // 4 binomial standard deviations of the lobe choice over 384² samples, plus 1% of R.
      EXPECT_NEAR(a.reflected[0], R, 0.01 * R + 4 * std::sqrt(R * (1 - R)) / 384 + 1e-4);
      EXPECT_NEAR(a.total[0], 1.0, 3e-3);
    }
}

// The loss of a rough glass is smaller than the metal's from outside (most light is refracted into
// the glass with little masking at the small refraction angles) and larger from inside, where
// light that total internal reflection would keep is partly shadowed. The bound 0.65 covers the
// worst case listed, α = 1 from inside at normal incidence (printed: ~0.58).
TEST(Furnace, RoughGlassLossGrowsWithRoughnessAndIsBounded) {
  for (bool inside : {false, true})
    for (double theta : {0.0, 60.0}) {
      double previous = -1;
      for (float alpha : {0.05f, 0.2f, 0.5f, 1.0f}) {
        const Albedo a = albedo(*rough_glass(alpha, alpha), direction_at(theta, 30.0, inside));
        const double loss = 1.0 - a.total[0];
        std::printf("roughdielectric 1.5: alpha %.2f %s theta_i %2.0f: R %.4f, R + T %.4f, loss %.4f\n", alpha,
                    inside ? "inside " : "outside", theta, a.reflected[0], a.total[0], loss);
        EXPECT_LE(a.total[0], 1.0f + 1e-3f);
        EXPECT_GT(loss, previous - 1e-3) << "alpha " << alpha;
        EXPECT_LT(loss, alpha <= 0.2f ? 0.15 : 0.65);
        previous = loss;
      }
    }
}

TEST(Furnace, RoughSpheresUnderConstantSky) {
  // A convex mirror-metal sphere (F = 1) under a uniform sky: each camera ray reflects once into
  // the sky, so the sphere shows the albedo E(μ ≈ 1), which must match the BSDF's own albedo
  // (through the path integrator's light sampling, MIS and BSDF sampling). A rough glass sphere
  // loses a little at each of its interactions and must stay below the sky.
  const auto metal = test::sphere_under_sky(
      R"(<bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.6"/></bsdf>)",
      false, 10);
  const double e = albedo(*rough_metal(0.6f, 0.6f), direction_at(8.0)).total[0];
  const auto glass = test::sphere_under_sky(
      R"(<bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.3"/>
          <float name="int_ior" value="1.5"/></bsdf>)",
      false, 100);
  std::printf("rough mirror sphere: centre/sky %.4f (albedo at 8 deg %.4f); rough glass sphere: centre/sky %.4f\n",
              metal.centre.y / metal.corners.y, e, glass.centre.y / glass.corners.y);
  test::expect_rough_spheres_furnace(metal, e, glass);
}

// ---------------------------------------------------------------------------------- dispersion

TEST(RoughDielectric, DispersiveGlassTerminatesAndUsesTheHeroIndex) {
  const auto sf11 = make_named_glass("sf11");
  const auto b = make_roughdielectric_bsdf(MicrofacetDistribution(0.2f, 0.2f), sf11, make_constant(1.0), nullptr, nullptr);
  const Vec3 wi = direction_at(30.0);
  for (float u : {0.05f, 0.4f, 0.8f}) {
    SampledWavelengths w = SampledWavelengths::sample(u);
    const float lambda = w.lambda_nm(0), pdf0 = w.pdf(0);
    // The hero wavelength's rough glass with a constant index: the same numbers on channel 0.
    const auto same = rough_glass(0.2f, 0.2f, sf11->eta(lambda), 1.0);
    for (const Vec3 wo : {direction_at(25.0, 210.0), direction_at(20.0, 200.0, true), direction_at(50.0, 180.0, true)}) {
      SampledWavelengths wd = SampledWavelengths::sample(u), wc = SampledWavelengths::sample(u);
      const SampledSpectrum fd = b->eval(kSi, wi, wo, wd), fc = same->eval(kSi, wi, wo, wc);
      EXPECT_TRUE(wd.secondary_terminated());
      EXPECT_FALSE(wc.secondary_terminated());
      EXPECT_NEAR(wd.pdf(0), pdf0 / kNumWavelengths, 1e-6f * pdf0);
      EXPECT_GT(fc[0], 0.0f);
      EXPECT_NEAR(fd[0], fc[0], 1e-5f * fc[0]);
      for (int i = 1; i < kNumWavelengths; ++i) {
        EXPECT_EQ(fd[i], 0.0f);
        EXPECT_EQ(fc[i], fc[0]);  // a constant index keeps all four
      }
      SampledWavelengths wv = SampledWavelengths::sample(u);
      const BsdfVertex v = b->eval_and_sample(kSi, wi, &wo, 0.7f, Vec2(0.3f, 0.4f), wv);
      EXPECT_NEAR(v.pdf_light, same->pdf(kSi, wi, wo, wc), 1e-5f * v.pdf_light);
    }
    SampledWavelengths ws = SampledWavelengths::sample(u);
    const auto s = b->sample(kSi, wi, 0.9f, Vec2(0.3f, 0.6f), ws);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->lobe, unsigned(kBsdfGlossyTransmission));
    EXPECT_TRUE(ws.secondary_terminated());
    EXPECT_GT(s->weight[0], 0.0f);
    for (int i = 1; i < kNumWavelengths; ++i) EXPECT_EQ(s->weight[i], 0.0f);
  }
}

// ------------------------------------------------------------------------------- builder errors

std::string scene_with(const std::string& bsdf_xml) {
  return R"(<scene version="3.0.0">
    <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
    <shape type="sphere">)" + bsdf_xml + R"(</shape></scene>)";
}

void expect_error(const std::string& bsdf_xml, std::initializer_list<const char*> needles) {
  const std::string e = test::build_error(scene_with(bsdf_xml));
  EXPECT_NE(e, "(no error)") << bsdf_xml;
  EXPECT_NE(e.find("bad.xml:"), std::string::npos) << e;
  for (const char* n : needles) EXPECT_NE(e.find(n), std::string::npos) << "'" << n << "' not in: " << e;
}

TEST(RoughBuilder, ErrorsNameTheParameter) {
  for (const char* type : {"roughconductor", "roughdielectric"}) {
    const std::string open = std::string("<bsdf type=\"") + type + "\">";
    expect_error(open + R"(<float name="alpha" value="-0.1"/></bsdf>)", {"'alpha'", "-0.1"});
    expect_error(open + R"(<float name="alpha" value="nan"/></bsdf>)", {"alpha", "NaN"});
    expect_error(open + R"(<float name="alpha_u" value="0.1"/></bsdf>)", {"'alpha_u'", "alpha_v"});
    expect_error(open + R"(<float name="alpha_v" value="0.1"/></bsdf>)", {"'alpha_v'", "alpha_u"});
    expect_error(open + R"(<float name="alpha" value="0.1"/><float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.1"/></bsdf>)",
                 {"'alpha'", "not both"});
    expect_error(open + R"(<float name="alpha_u" value="0.1"/><float name="alpha_v" value="-2"/></bsdf>)", {"'alpha_v'"});
    expect_error(open + R"(<string name="distribution" value="phong"/></bsdf>)", {"'distribution'", "phong", "beckmann"});
    EXPECT_EQ(test::build_error(scene_with(open + R"(<string name="distribution" value="beckmann"/></bsdf>)")), "(no error)");
    expect_error(open + R"(<texture type="checkerboard" name="alpha"/></bsdf>)", {"'alpha'", "texture"});
    expect_error(open + R"(<float name="alpah" value="0.2"/></bsdf>)", {"alpah"});  // unused = misspelt
    EXPECT_EQ(test::build_error(scene_with(open + "</bsdf>")), "(no error)");
    EXPECT_EQ(test::build_error(scene_with(open + R"(<float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.3"/>
        <boolean name="sample_visible" value="false"/><string name="distribution" value="ggx"/></bsdf>)")),
              "(no error)");
  }
  expect_error(R"(<bsdf type="roughconductor"><string name="material" value="Au"/><float name="eta" value="1"/></bsdf>)",
               {"material", "eta"});
  expect_error(R"(<bsdf type="roughconductor"><string name="material" value="Unobtainium"/></bsdf>)",
               {"material", "Unobtainium", "Cu"});
  expect_error(R"(<bsdf type="roughconductor"><float name="eta" value="1"/><float name="k" value="-2"/></bsdf>)", {"'k'"});
  expect_error(R"(<bsdf type="roughdielectric"><float name="int_ior" value="-1.5"/></bsdf>)", {"int_ior"});
  expect_error(R"(<bsdf type="roughdielectric"><string name="ext_ior" value="kryptonite"/></bsdf>)", {"ext_ior", "bk7"});
  EXPECT_EQ(test::build_error(scene_with(R"(<bsdf type="roughconductor"><string name="material" value="Cu"/>
      <rgb name="specular_reflectance" value="0.9, 0.8, 0.7"/></bsdf>)")), "(no error)");
  EXPECT_EQ(test::build_error(scene_with(R"(<bsdf type="roughdielectric"><string name="int_ior" value="glass:sf11"/>
      <float name="specular_transmittance" value="0.5"/></bsdf>)")), "(no error)");
  EXPECT_NE(supported_plugins("bsdf").find("roughconductor"), std::string::npos);
  EXPECT_NE(supported_plugins("bsdf").find("roughdielectric"), std::string::npos);
}

TEST(RoughBuilder, FactoriesRejectBadInput) {
  EXPECT_THROW(make_roughconductor_bsdf(MicrofacetDistribution(0.1f, 0.1f), make_uniform_spectrum(1.0f), nullptr, nullptr),
               std::invalid_argument);
  EXPECT_THROW(make_roughdielectric_bsdf(MicrofacetDistribution(0.1f, 0.1f), nullptr, make_constant(1.0), nullptr, nullptr),
               std::invalid_argument);
}

}  // namespace
}  // namespace spectra
