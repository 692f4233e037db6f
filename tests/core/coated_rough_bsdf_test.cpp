// `thinfilm` and `multilayer` over a `roughconductor` or `roughdielectric` base (the coating's
// R(λ), T(λ) at each microfacet's angle replace the base's Fresnel term, fresnel_term.h):
// chi-square tests of the sampling against the pdf (gold and glass, outside and inside, several
// roughnesses, anisotropic, Beckmann, dispersive substrate, multilayer), with wrong pdfs that must
// fail; sample weights against eval / pdf; d = 0 against the bare base's own Fresnel code;
// a one-layer multilayer (transfer matrix) against the thin film (Airy sum); white furnaces
// (a lossless film over a mirror microsurface keeps the bare albedo, an absorbing one loses);
// the smooth limit against the independent tmm values (tmm_reference_cases.h: R, and R + T + A = 1
// with the absorption A of the stack) and against the smooth coated conductor; dispersion; a
// render-level furnace; and the builder's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "bsdf_test_helpers.h"
#include "film_bsdf_helpers.h"
#include "chi2.h"
#include "render_helpers.h"
#include "spectra/bsdfs/conductor.h"
#include "spectra/bsdfs/multilayer.h"
#include "spectra/bsdfs/roughconductor.h"
#include "spectra/bsdfs/roughdielectric.h"
#include "spectra/bsdfs/thinfilm.h"
#include "spectra/optics/ior.h"
#include "tmm_reference_cases.h"

namespace spectra {
namespace {

constexpr double kPiD = 3.14159265358979323846;
const SurfaceInteraction kSi{};

using test::direction_at;

using test::bsdf_from;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

// The distribution is always named: the default may change (microfacet_parameter.cpp).
std::string roughness(float au, float av, const char* distribution = "ggx") {
  return std::string(R"(<string name="distribution" value=")") + distribution + R"("/><float name="alpha_u" value=")" +
         num(au) + R"("/><float name="alpha_v" value=")" + num(av) + R"("/>)";
}
std::string rough_gold(float au, float av, const char* distribution = "ggx") {
  return R"(<bsdf type="roughconductor"><string name="material" value="Au"/>)" + roughness(au, av, distribution) +
         "</bsdf>";
}
std::string rough_glass(float au, float av, const std::string& int_ior = "1.5", const char* distribution = "ggx") {
  const bool named = int_ior.find(':') != std::string::npos;
  return R"(<bsdf type="roughdielectric"><)" + std::string(named ? "string" : "float") + R"( name="int_ior" value=")" +
         int_ior + R"("/>)" + roughness(au, av, distribution) + "</bsdf>";
}
// A film of `d` nm and index `n` over `base`; `extra` adds parameters (film_k, ext_ior).
std::string film(double d, double n, const std::string& base, const std::string& extra = "") {
  return R"(<bsdf type="thinfilm"><float name="thickness" value=")" + num(d) + R"("/><float name="film_ior" value=")" +
         num(n) + R"("/>)" + extra + base + "</bsdf>";
}
// A TiO2/SiO2 pair repeated: a Bragg-like stack with strongly wavelength- and angle-dependent R.
std::string stack(const std::string& base) {
  return R"(<bsdf type="multilayer"><integer name="repeat" value="3"/>
      <bsdf type="layer"><float name="ior" value="2.35"/><float name="thickness" value="58"/></bsdf>
      <bsdf type="layer"><float name="ior" value="1.46"/><float name="thickness" value="94"/></bsdf>)" +
         base + "</bsdf>";
}

// ---------------------------------------------------------------------------------- chi-square

constexpr int kSamples = 300000;
constexpr int kPassingChi2Tests = 6 + 8 + 5;
// The chi-square density at this wavelength set is pdf(); at other sets it is eval_and_sample's
// pdf_light, so that both are tested against the sampler.
constexpr float kPdfLambdaU = 0.125f;

test::Chi2Options options_for(float alpha_min) {
  test::Chi2Options o;
  o.test_count = kPassingChi2Tests;
  // Enough rows to resolve the narrowest lobe (α = 0.1 spans ~0.02 in cos θ near the normal);
  // each bin's pdf integral costs film evaluations, so no more than needed.
  o.cos_theta_bins = alpha_min < 0.2f ? 100 : alpha_min < 0.4f ? 50 : 30;
  o.phi_bins = 36;
  o.integration_eps = 1e-6;  // the pdfs are float functions, each evaluation a film term
  o.integration_max_depth = 10;
  return o;
}

// The samples of `sampler` against the pdf of `density`, both at the wavelengths of u_lambda:
// pdf() when u_lambda is kPdfLambdaU, else the pdf_light of eval_and_sample.
test::ChiSquareResult bsdf_chi2(const Bsdf& sampler, const Bsdf& density, Vec3 wi, float alpha_min,
                                float u_lambda = kPdfLambdaU) {
  return test::chi2_test(
      [&](Vec2 u, float u1) -> std::optional<Vec3> {
        SampledWavelengths w = SampledWavelengths::sample(u_lambda);
        const auto s = sampler.sample(kSi, wi, u1, u, w);
        if (!s) return std::nullopt;
        return s->wo;
      },
      [&](Vec3 wo) {
        SampledWavelengths w = SampledWavelengths::sample(u_lambda);
        if (u_lambda == kPdfLambdaU) return double(density.pdf(kSi, wi, wo, w));
        return double(density.eval_and_sample(kSi, wi, &wo, 0.5f, Vec2(0.5f, 0.5f), w).pdf_light);
      },
      kSamples, options_for(alpha_min));
}

// Each roughness (isotropic 0.1, 0.3, 0.5 and anisotropic 0.1 × 0.4) at two of the incidence
// angles, so that every angle meets a narrow and a wide lobe.
struct Roughness {
  float u, v;
  std::vector<double> theta_outside, theta_inside;
};
const Roughness kRoughness[] = {{0.1f, 0.1f, {0.0}, {60.0}},
                                {0.3f, 0.3f, {60.0}, {30.0}},
                                {0.5f, 0.5f, {0.0}, {60.0}},
                                {0.1f, 0.4f, {60.0}, {30.0}}};

TEST(CoatedRoughChi2, FilmOverRoughGoldFollowsPdf) {
  // The coating changes the conductor's weights, not its sampling: the pdf is the bare one's, so
  // this checks that the coated path keeps it (the bare lobes are tested in rough_bsdf_test).
  const double thetas[][2] = {{0.0, 75.0}, {40.0, -1}, {75.0, -1}, {0.0, 40.0}};  // -1: none
  for (int j = 0; j < 4; ++j) {
    const Roughness& a = kRoughness[j];
    const auto b = bsdf_from(film(230, 2.6, rough_gold(a.u, a.v)));
    for (double theta : thetas[j]) {
      if (theta < 0) continue;
      const auto r = bsdf_chi2(*b, *b, direction_at(theta), std::min(a.u, a.v));
      std::printf("film over roughconductor Au (%.2f, %.2f) theta_i %4.1f: p = %.3g, pdf integral %.4f, valid %.4f\n",
                  a.u, a.v, theta, r.p_value, r.pdf_integral, r.valid_fraction);
      EXPECT_TRUE(r.passed) << b->to_string() << " theta_i " << theta << "\n" << r.report;
    }
  }
}

TEST(CoatedRoughChi2, FilmOverRoughGlassFollowsPdfFromBothSides) {
  // A high-index film (n = 2.0, 180 nm) reflects 5-25 % with a strong spectral swing, so the lobe
  // probability differs clearly from the bare Fresnel term. From inside, 60° is past the critical
  // angle (41.8°) of the smooth interface.
  for (const Roughness& a : kRoughness) {
    const auto b = bsdf_from(film(180, 2.0, rough_glass(a.u, a.v)));
    for (bool inside : {false, true})
      for (double theta : inside ? a.theta_inside : a.theta_outside) {
        const auto r = bsdf_chi2(*b, *b, direction_at(theta, 30.0, inside), std::min(a.u, a.v));
        std::printf("film over roughdielectric (%.2f, %.2f) %s theta_i %4.1f: p = %.3g, pdf integral %.4f, valid %.4f\n",
                    a.u, a.v, inside ? "inside " : "outside", theta, r.p_value, r.pdf_integral, r.valid_fraction);
        EXPECT_TRUE(r.passed) << b->to_string() << (inside ? " inside" : " outside") << " theta_i " << theta << "\n"
                              << r.report;
      }
  }
}

TEST(CoatedRoughChi2, MultilayerBeckmannDispersiveAndOtherWavelengths) {
  struct Case {
    const char* label;
    std::string xml;
    Vec3 wi;
    float alpha_min, u_lambda;
  };
  const Case cases[] = {
      {"6-layer stack over roughconductor Au 0.3, 40 deg", stack(rough_gold(0.3f, 0.3f)), direction_at(40.0), 0.3f,
       kPdfLambdaU},
      {"6-layer stack over roughdielectric 0.3, inside 30 deg", stack(rough_glass(0.3f, 0.3f)),
       direction_at(30.0, 30.0, true), 0.3f, kPdfLambdaU},
      {"film over Beckmann roughdielectric 0.3, 50 deg", film(180, 2.0, rough_glass(0.3f, 0.3f, "1.5", "beckmann")),
       direction_at(50.0), 0.3f, kPdfLambdaU},
      // The path's own wavelengths, through eval_and_sample.
      {"film over roughdielectric (0.2, 0.4), inside 35 deg, u_lambda 0.71", film(180, 2.0, rough_glass(0.2f, 0.4f)),
       direction_at(35.0, 30.0, true), 0.2f, 0.71f},
      // A dispersive substrate: the hero wavelength's index and lobe probability.
      {"film over roughdielectric sf11 0.3, 35 deg, u_lambda 0.37", film(180, 2.0, rough_glass(0.3f, 0.3f, "glass:sf11")),
       direction_at(35.0), 0.3f, 0.37f},
  };
  for (const Case& c : cases) {
    const auto b = bsdf_from(c.xml);
    const auto r = bsdf_chi2(*b, *b, c.wi, c.alpha_min, c.u_lambda);
    std::printf("%s: p = %.3g, pdf integral %.4f, valid %.4f\n", c.label, r.p_value, r.pdf_integral, r.valid_fraction);
    EXPECT_TRUE(r.passed) << b->to_string() << "\n" << r.report;
  }
}

TEST(CoatedRoughChi2, WrongPdfsFail) {
  // Controls: the coated glass's samples against the bare glass's pdf (lobes chosen with F instead
  // of the film's P_r), against a film of another thickness, and the coated gold's samples
  // against a rougher gold's pdf.
  const auto coated = bsdf_from(film(180, 2.0, rough_glass(0.3f, 0.3f)));
  const auto bare = bsdf_from(rough_glass(0.3f, 0.3f));
  const auto other_d = bsdf_from(film(120, 2.0, rough_glass(0.3f, 0.3f)));
  const auto vs_bare = bsdf_chi2(*coated, *bare, direction_at(40.0), 0.3f);
  const auto vs_d = bsdf_chi2(*coated, *other_d, direction_at(40.0), 0.3f);
  const auto gold3 = bsdf_from(film(230, 2.6, rough_gold(0.3f, 0.3f)));
  const auto gold35 = bsdf_from(film(230, 2.6, rough_gold(0.35f, 0.35f)));
  const auto vs_alpha = bsdf_chi2(*gold3, *gold35, direction_at(40.0), 0.3f);
  std::printf("controls: coated vs bare pdf p = %.3g (%s); d 180 vs 120 p = %.3g; alpha 0.3 vs 0.35 p = %.3g\n",
              vs_bare.p_value, vs_bare.failure.c_str(), vs_d.p_value, vs_alpha.p_value);
  EXPECT_FALSE(vs_bare.passed);
  EXPECT_FALSE(vs_d.passed);
  EXPECT_FALSE(vs_alpha.passed);
  EXPECT_LT(vs_bare.p_value, 1e-6);
}

// ------------------------------------------------------------------- weights, eval, pdf agree

TEST(CoatedRoughBsdf, SampleWeightIsEvalOverPdf) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  struct Case {
    std::string xml;
    bool inside;
  };
  const Case cases[] = {
      {film(230, 2.6, rough_gold(0.3f, 0.3f)), false},
      {film(230, 2.6, rough_gold(0.1f, 0.5f, "beckmann")), false},
      {film(180, 2.0, rough_glass(0.3f, 0.3f)), false},
      {film(180, 2.0, rough_glass(0.3f, 0.3f)), true},
      {film(40, 2.0, rough_glass(0.1f, 0.6f), R"(<float name="film_k" value="0.5"/>)"), true},
      {film(180, 2.0, rough_glass(0.3f, 0.3f, "glass:sf11")), false},
      {stack(rough_glass(0.2f, 0.2f)), true},
  };
  for (const Case& c : cases) {
    const auto b = bsdf_from(c.xml);
    int checked = 0, transmitted = 0;
    for (int j = 0; j < 3000; ++j) {
      const Vec3 wi = direction_at(89.0 * U(rng), 360.0 * U(rng), c.inside);
      const float u_lambda = j % 4 == 0 ? kPdfLambdaU : U(rng);
      SampledWavelengths w = SampledWavelengths::sample(u_lambda);
      const auto s = b->sample(kSi, wi, U(rng), Vec2(U(rng), U(rng)), w);
      if (!s) continue;
      ASSERT_TRUE(s->weight.is_finite() && std::isfinite(s->pdf) && s->pdf > 0);
      SampledWavelengths we = SampledWavelengths::sample(u_lambda), wv = SampledWavelengths::sample(u_lambda);
      const SampledSpectrum f = b->eval(kSi, wi, s->wo, we);
      const BsdfVertex v = b->eval_and_sample(kSi, wi, &s->wo, 0.5f, Vec2(0.5f, 0.5f), wv);
      EXPECT_EQ(we.secondary_terminated(), w.secondary_terminated());
      EXPECT_NEAR(v.pdf_light, s->pdf, 2e-3f * s->pdf + 1e-6f) << b->to_string();
      EXPECT_NEAR(b->pdf(kSi, wi, s->wo, w), s->pdf, 2e-3f * s->pdf + 1e-6f) << b->to_string();
      for (int i = 0; i < kNumWavelengths; ++i) {
        EXPECT_NEAR(s->weight[i], f[i] / s->pdf, 2e-3f * s->weight[i] + 1e-6f) << b->to_string();
        EXPECT_NEAR(v.f_light[i], f[i], 1e-5f * f[i] + 1e-9f);
      }
      transmitted += (s->lobe == kBsdfGlossyTransmission);
      EXPECT_EQ(s->eta != 1.0f, s->lobe == kBsdfGlossyTransmission);
      ++checked;
    }
    EXPECT_GT(checked, 1500) << b->to_string();
    std::printf("%s%s: %d samples checked, %d transmitted\n", b->to_string().c_str(), c.inside ? " (inside)" : "",
                checked, transmitted);
  }
}

// ------------------------------------------------------------- d = 0 and one layer: other code

Vec3 uniform_sphere(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double z = 1 - 2 * U(rng), phi = 2 * kPiD * U(rng), s = std::sqrt(std::max(0.0, 1 - z * z));
  return Vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), float(z));
}

// Refraction pairs where wi or wo grazes the generalized half vector h ∝ n_i wi + n_o wo sit at
// the critical angle of their microfacet, where T ∝ √cos θt amplifies the ~1e-7 float error of
// the directions and of each Fresnel code by ~1/|w·h|² (see bsdf_reciprocity_test): they say
// nothing about the model and are skipped. eta = n_int / n_ext.
bool grazes_half_vector(Vec3 wi, Vec3 wo, double eta) {
  const double n_i = wi.z > 0 ? 1.0 : eta, n_o = wo.z > 0 ? 1.0 : eta;
  const double h[3] = {n_i * wi.x + n_o * wo.x, n_i * wi.y + n_o * wo.y, n_i * wi.z + n_o * wo.z};
  const double len = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  if (!(len > 0)) return true;
  const double wi_h = (wi.x * h[0] + wi.y * h[1] + wi.z * h[2]) / len, wo_h = (wo.x * h[0] + wo.y * h[1] + wo.z * h[2]) / len;
  return std::min(std::fabs(wi_h), std::fabs(wo_h)) < 0.05;
}

// Largest relative difference of f(wi, wo) between two BSDFs over random pairs on the sphere, and
// how many pairs had a non-zero value. `eta` (n_int / n_ext at the hero wavelength; 0 for an opaque
// base) locates the ill-conditioned refraction pairs.
struct Agreement {
  double worst = 0;
  int nonzero = 0, transmission = 0, skipped = 0;
};
Agreement compare_eval(const Bsdf& a, const Bsdf& b, float u_lambda, double eta = 0.0, int pairs = 20000) {
  std::mt19937_64 rng(99);
  Agreement g;
  for (int j = 0; j < pairs; ++j) {
    const Vec3 wi = uniform_sphere(rng), wo = uniform_sphere(rng);
    SampledWavelengths wa = SampledWavelengths::sample(u_lambda), wb = SampledWavelengths::sample(u_lambda);
    const SampledSpectrum fa = a.eval(kSi, wi, wo, wa), fb = b.eval(kSi, wi, wo, wb);
    EXPECT_EQ(wa.secondary_terminated(), wb.secondary_terminated());
    if (eta > 0 && wi.z * wo.z < 0 && grazes_half_vector(wi, wo, eta)) {
      ++g.skipped;
      continue;
    }
    if (fb.is_black()) {
      EXPECT_TRUE(fa.is_black()) << a.to_string();
      continue;
    }
    ++g.nonzero;
    g.transmission += wi.z * wo.z < 0;
    for (int i = 0; i < kNumWavelengths; ++i) {
      const double d = std::fabs(double(fa[i]) - fb[i]) / std::max(1e-12, double(fb[i]));
      if (fb[i] > 1e-20f) g.worst = std::max(g.worst, d);
      EXPECT_NEAR(fa[i], fb[i], 2e-4 * fb[i] + 1e-9) << a.to_string() << "\n  wi (" << wi.x << ", " << wi.y << ", "
                                                     << wi.z << "), wo (" << wo.x << ", " << wo.y << ", " << wo.z << ")";
    }
  }
  return g;
}

TEST(CoatedRough, ZeroThicknessEqualsTheBareBase) {
  // At d = 0 the Airy sum of the film must reduce to the bare interface, which the rough bases
  // compute with their own Fresnel code (fresnel_conductor, fresnel_dielectric): f(wi, wo) must
  // agree everywhere (the pdfs differ: the coated lobe choice is the defensive mixture).
  struct Case {
    std::string coated, bare;
    float u_lambda;
    double eta;
  };
  const double sf11 = make_named_glass("sf11")->eta(SampledWavelengths::sample(0.45f).lambda_nm(0));
  const Case cases[] = {
      {film(0, 2.6, rough_gold(0.3f, 0.3f)), rough_gold(0.3f, 0.3f), 0.3f, 0.0},
      {film(0, 1.45, rough_gold(0.1f, 0.5f, "beckmann")), rough_gold(0.1f, 0.5f, "beckmann"), 0.8f, 0.0},
      {film(0, 1.8, rough_glass(0.3f, 0.3f)),
       R"(<bsdf type="roughdielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/>)" +
           roughness(0.3f, 0.3f) + "</bsdf>",
       0.3f, 1.5},
      {film(0, 1.8, rough_glass(0.15f, 0.6f), R"(<float name="ext_ior" value="1.33"/>)"),
       R"(<bsdf type="roughdielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1.33"/>)" +
           roughness(0.15f, 0.6f) + "</bsdf>",
       0.6f, 1.5 / 1.33},
      {film(0, 1.8, rough_glass(0.3f, 0.3f, "glass:sf11")),
       R"(<bsdf type="roughdielectric"><string name="int_ior" value="glass:sf11"/><float name="ext_ior" value="1"/>)" +
           roughness(0.3f, 0.3f) + "</bsdf>",
       0.45f, sf11},
  };
  for (const Case& c : cases) {
    const auto coated = bsdf_from(c.coated), bare = bsdf_from(c.bare);
    const Agreement g = compare_eval(*coated, *bare, c.u_lambda, c.eta);
    std::printf("d = 0 %s: %d non-zero pairs (%d transmitted, %d at a critical angle skipped), worst relative "
                "difference %.2e\n",
                coated->to_string().c_str(), g.nonzero, g.transmission, g.skipped, g.worst);
    EXPECT_GT(g.nonzero, 3000);
  }
}

TEST(CoatedRough, OneLayerMultilayerEqualsTheFilm) {
  // The transfer matrix of one layer (transfer_matrix_stack.h) and the Airy sum (airy_film.h) are separate
  // code: over the same rough bases they must give the same f(wi, wo).
  const std::string layer = R"(<bsdf type="layer"><float name="ior" value="2.0"/><float name="thickness" value="180"/></bsdf>)";
  for (const auto& [base, eta] : {std::pair{rough_glass(0.3f, 0.3f), 1.5}, std::pair{rough_gold(0.2f, 0.4f), 0.0}}) {
    const auto ml = bsdf_from(R"(<bsdf type="multilayer">)" + layer + base + "</bsdf>");
    const auto tf = bsdf_from(film(180, 2.0, base));
    const Agreement g = compare_eval(*ml, *tf, 0.55f, eta, 10000);
    std::printf("one layer vs film over %s: worst relative difference %.2e over %d pairs\n", base.c_str(), g.worst,
                g.nonzero);
    EXPECT_GT(g.nonzero, 1500);
  }
}

// ------------------------------------------------------------------------------- white furnace

TEST(CoatedRoughFurnace, LosslessFilmOverAMirrorMicrosurfaceKeepsTheBareAlbedo) {
  // On the ideal mirror (n = 0, k = 1, R = 1 at every angle) a lossless film reflects everything,
  // so the coated albedo is the bare one (the single-scatter masking loss of the microsurface);
  // an absorbing film (film_k > 0) must lose energy at every wavelength, more at grazing angles.
  const SampledWavelengths w = SampledWavelengths::sample(0.3f);
  for (float alpha : {0.1f, 0.5f})
    for (double theta : {0.0, 60.0}) {
      const std::string mirror = R"(<bsdf type="roughconductor">)" + roughness(alpha, alpha) + "</bsdf>";
      const auto bare = bsdf_from(mirror);
      const auto lossless = bsdf_from(film(300, 1.5, mirror));
      const auto absorbing = bsdf_from(film(300, 1.5, mirror, R"(<float name="film_k" value="0.05"/>)"));
      const test::Albedo b = test::albedo(*bare, direction_at(theta), w),
                         l = test::albedo(*lossless, direction_at(theta), w),
                         a = test::albedo(*absorbing, direction_at(theta), w);
      std::printf("mirror alpha %.1f theta %2.0f: bare %.5f, lossless film %.5f, absorbing film %.4f %.4f %.4f %.4f\n",
                  alpha, theta, b.total[0], l.total[0], a.total[0], a.total[1], a.total[2], a.total[3]);
      for (int i = 0; i < kNumWavelengths; ++i) {
        EXPECT_LE(b.total[i], 1.0f + 1e-4f);
        EXPECT_NEAR(l.total[i], b.total[i], 2e-4 * b.total[i]) << "alpha " << alpha << " theta " << theta;
        EXPECT_LT(a.total[i], 0.995f * b.total[i]) << "alpha " << alpha << " theta " << theta;
      }
    }
}

TEST(CoatedRoughFurnace, CoatedGlassNeverExceedsOneAndAbsorbingFilmsLoseEnergy) {
  // Per microfacet R + T + A = 1; the microsurface adds its masking loss. A lossless film stays
  // ≤ 1 and near the bare glass (it moves energy between the lobes, whose masking differs: within
  // 0.04 here, printed); an absorbing film (A ≈ 0.3) ends below both.
  for (bool inside : {false, true})
    for (float alpha : {0.1f, 0.3f, 0.5f}) {
      const double theta = inside ? 30.0 : 50.0;
      const SampledWavelengths w = SampledWavelengths::sample(0.6f);
      const auto bare = bsdf_from(rough_glass(alpha, alpha));
      const auto lossless = bsdf_from(film(180, 2.0, rough_glass(alpha, alpha)));
      const auto absorbing = bsdf_from(film(40, 2.0, rough_glass(alpha, alpha), R"(<float name="film_k" value="0.5"/>)"));
      const Vec3 wi = direction_at(theta, 30.0, inside);
      const test::Albedo b = test::albedo(*bare, wi, w), l = test::albedo(*lossless, wi, w),
                         a = test::albedo(*absorbing, wi, w);
      std::printf("glass alpha %.1f %s theta %2.0f: bare R %.4f R+T %.4f; lossless film R %.4f R+T %.4f; absorbing "
                  "film R %.4f R+T %.4f\n",
                  alpha, inside ? "inside " : "outside", theta, b.reflected[0], b.total[0], l.reflected[0], l.total[0],
                  a.reflected[0], a.total[0]);
      for (int i = 0; i < kNumWavelengths; ++i) {
        EXPECT_LE(l.total[i], 1.0f + 2e-3f);
        EXPECT_NEAR(l.total[i], b.total[i], 0.05) << "alpha " << alpha;
        EXPECT_LT(a.total[i], b.total[i] - 0.05f) << "alpha " << alpha;
        EXPECT_LT(a.total[i], l.total[i] - 0.05f) << "alpha " << alpha;
      }
    }
}

// The hero wavelength set at exactly `lambda_nm` (uniform sampling maps u linearly onto
// [360, 830] nm).
SampledWavelengths at_wavelength(double lambda_nm) {
  return SampledWavelengths::sample(float((lambda_nm - 360.0) / 470.0), WavelengthSampling::Uniform);
}

const tmm_reference::Case& tmm_case(const std::string& name) {
  for (const auto& c : tmm_reference::cases())
    if (name == c.name) return c;
  ADD_FAILURE() << "no tmm case " << name;
  return tmm_reference::cases().front();
}

TEST(CoatedRoughFurnace, SmoothLimitOfCoatedRoughGoldIsTheTmmReflectance) {
  // MgF2 (n 1.38, 100 nm) on gold (0.27 + 2.9i) at 650 nm: as α → 0 the rough base's albedo is the
  // stack's reflectance, computed independently by the tmm package (tmm_reference_cases.h).
  for (const char* name : {"mgf2_on_gold_normal", "mgf2_on_gold_30", "mgf2_on_gold_70"}) {
    const tmm_reference::Case& c = tmm_case(name);
    const std::string gold = R"(<bsdf type="roughconductor"><float name="eta" value=")" + num(c.substrate.real()) +
                             R"("/><float name="k" value=")" + num(c.substrate.imag()) + R"("/>)" +
                             roughness(0.005f, 0.005f) + "</bsdf>";
    const auto b = bsdf_from(film(c.layers[0].thickness_nm, c.layers[0].n, gold));
    const SampledWavelengths w = at_wavelength(c.wavelength_nm);
    const double theta = c.theta_i_rad * 180 / kPiD;
    const test::Albedo a = test::albedo(*b, direction_at(theta), w);
    const double R = 0.5 * (c.R_s + c.R_p);
    std::printf("%s (alpha 0.005, %.1f nm): albedo %.5f, tmm R %.5f\n", name, w.lambda_nm(0), a.total[0], R);
    EXPECT_NEAR(a.total[0], R, 3e-3 * R) << name;
  }
}

TEST(CoatedRoughFurnace, SmoothLimitOfCoatedRoughGoldIsTheSmoothCoatedConductor) {
  // Tabulated Au under titania at every hero wavelength: the rough base at α = 0.005 against the
  // smooth `conductor` under the same film (a delta lobe whose weight is R).
  const auto rough = bsdf_from(film(230, 2.6, rough_gold(0.005f, 0.005f)));
  const auto smooth = bsdf_from(film(230, 2.6, R"(<bsdf type="conductor"><string name="material" value="Au"/></bsdf>)"));
  for (float u : {0.1f, 0.6f})
    for (double theta : {0.0, 45.0, 75.0}) {
      const SampledWavelengths w = SampledWavelengths::sample(u);
      SampledWavelengths ws = w;
      const auto s = smooth->sample(kSi, direction_at(theta), 0.5f, Vec2(0.5f, 0.5f), ws);
      ASSERT_TRUE(s);
      const test::Albedo a = test::albedo(*rough, direction_at(theta), w, 128);
      for (int i = 0; i < kNumWavelengths; ++i)
        EXPECT_NEAR(a.total[i], s->weight[i], 4e-3 * s->weight[i]) << "theta " << theta << " lambda " << w.lambda_nm(i);
      std::printf("Au under titania theta %2.0f, %.0f nm: rough (0.005) %.4f, smooth %.4f\n", theta, w.lambda_nm(0),
                  a.total[0], s->weight[0]);
    }
}

TEST(CoatedRoughFurnace, SmoothLimitOfCoatedRoughGlassIsRPlusTPlusAOne) {
  // Films on glass at α = 0.005 against tmm: the reflected albedo is the stack's R, the total is
  // R + T, so the absorption A = 1 − R − T of the stack is the only energy missing. From inside,
  // titania-like 1.7 between the glass and air reflects totally (tir_at_substrate).
  struct Case {
    const char* name;
    bool inside;
  };
  for (const Case& k : {Case{"soap_on_glass_normal", false}, Case{"soap_on_glass_45", false},
                        Case{"absorbing_film_on_glass", false}, Case{"absorbing_film_normal", false},
                        Case{"tir_at_substrate", true}}) {
    const tmm_reference::Case& c = tmm_case(k.name);
    // From inside, tmm's ambient is our substrate and its substrate our exterior.
    const double n_int = k.inside ? c.eta_ambient : c.substrate.real(), n_ext = k.inside ? c.substrate.real() : c.eta_ambient;
    const std::string glass = R"(<bsdf type="roughdielectric"><float name="int_ior" value=")" + num(n_int) + R"("/>)" +
                              roughness(0.005f, 0.005f) + "</bsdf>";
    const auto b = bsdf_from(film(c.layers[0].thickness_nm, c.layers[0].n, glass,
                                  R"(<float name="film_k" value=")" + num(c.layers[0].k) +
                                      R"("/><float name="ext_ior" value=")" + num(n_ext) + R"("/>)"));
    const SampledWavelengths w = at_wavelength(c.wavelength_nm);
    const double theta = c.theta_i_rad * 180 / kPiD;
    const test::Albedo a = test::albedo(*b, direction_at(theta, 30.0, k.inside), w, 384);
    const double R = 0.5 * (c.R_s + c.R_p), T = 0.5 * (c.T_s + c.T_p);
    std::printf("%s (alpha 0.005%s): R %.5f (tmm %.5f), R + T %.5f (tmm %.5f, A = %.4f)\n", k.name,
                k.inside ? ", inside" : "", a.reflected[0], R, a.total[0], R + T, 1 - R - T);
    // The lobe choice is random: 4 standard deviations of the reflected estimate (P_r ≥ 1/4),
    // plus 1 % of R for the spread of microfacet angles.
    const double sigma = R * std::sqrt(3.0 / (384.0 * 384.0));
    EXPECT_NEAR(a.reflected[0], R, 4 * sigma + 0.01 * R + 1e-4) << k.name;
    EXPECT_NEAR(a.total[0], R + T, 4 * sigma + 3e-3) << k.name;
  }
}

TEST(CoatedRoughFurnace, SpheresUnderConstantSky) {
  // Through the path integrator (light sampling, MIS with pdf_light, BSDF sampling): a lossless
  // film over a mirror microsurface shows the bare mirror's albedo; a coated rough glass sphere
  // loses a little at each interaction and stays below the sky.
  const std::string mirror = R"(<bsdf type="roughconductor">)" + roughness(0.6f, 0.6f) + "</bsdf>";
  const auto coated_mirror = test::sphere_under_sky(film(300, 1.5, mirror), false, 10);
  const auto bare_mirror = bsdf_from(mirror);
  const double e = test::albedo(*bare_mirror, direction_at(8.0), SampledWavelengths::sample(0.5f)).total[0];
  const auto glass = test::sphere_under_sky(film(350, 1.33, rough_glass(0.3f, 0.3f)), false, 100);
  std::printf("coated rough mirror sphere: centre/sky %.4f (bare albedo at 8 deg %.4f); coated rough glass sphere: "
              "centre/sky %.4f\n",
              coated_mirror.centre.y / coated_mirror.corners.y, e, glass.centre.y / glass.corners.y);
  test::expect_rough_spheres_furnace(coated_mirror, e, glass);
}

// ---------------------------------------------------------------------------------- dispersion

TEST(CoatedRough, OnlyADispersiveSubstrateTerminates) {
  // A dispersive film over constant-index glass bends nothing differently per wavelength: all four
  // wavelengths stay, in reflection and refraction. A dispersive substrate terminates at every
  // call, as the bare rough glass does.
  const auto dispersive_film = bsdf_from(R"(<bsdf type="thinfilm"><float name="thickness" value="300"/>
      <string name="film_ior" value="glass:sf11"/>)" + rough_glass(0.3f, 0.3f) + "</bsdf>");
  const auto dispersive_base = bsdf_from(film(300, 1.33, rough_glass(0.3f, 0.3f, "glass:sf11")));
  int reflected = 0, transmitted = 0;
  for (int j = 0; j < 64; ++j) {
    const float u1 = (j + 0.5f) / 64;
    SampledWavelengths w = SampledWavelengths::sample(0.3f);
    const auto s = dispersive_film->sample(kSi, direction_at(35), u1, Vec2(0.3f, 0.6f), w);
    ASSERT_TRUE(s);
    EXPECT_FALSE(w.secondary_terminated());
    for (int i = 0; i < kNumWavelengths; ++i) EXPECT_GT(s->weight[i], 0.0f);
    (s->lobe == kBsdfGlossyReflection ? reflected : transmitted)++;
    SampledWavelengths wd = SampledWavelengths::sample(0.3f);
    const auto sd = dispersive_base->sample(kSi, direction_at(35), u1, Vec2(0.3f, 0.6f), wd);
    ASSERT_TRUE(sd);
    EXPECT_TRUE(wd.secondary_terminated());
    EXPECT_GT(sd->weight[0], 0.0f);
    for (int i = 1; i < kNumWavelengths; ++i) EXPECT_EQ(sd->weight[i], 0.0f);
  }
  EXPECT_GT(reflected, 8);
  EXPECT_GT(transmitted, 8);
}

// ------------------------------------------------------------------------------- builder errors

TEST(CoatedRoughBuilder, ErrorsNameFileLineAndParameter) {
  // The base sits on line 5 of sphere_scene_with's text: its own ext_ior conflicts with the coating's.
  const std::string glass_ext = "\n" R"(<bsdf type="roughdielectric"><float name="ext_ior" value="1.2"/>)" +
                                roughness(0.2f, 0.2f) + "</bsdf>";
  const std::string gold_ext = "\n" R"(<bsdf type="roughconductor"><string name="material" value="Au"/>
      <float name="ext_ior" value="1.33"/>)" + roughness(0.2f, 0.2f) + "</bsdf>";
  struct Case {
    std::string bsdf;
    std::vector<const char*> needles;
  };
  const Case cases[] = {
      {film(100, 1.33, glass_ext), {"bad.xml:5", "'ext_ior'", "coating"}},
      {film(100, 1.33, gold_ext), {"bad.xml:6", "'ext_ior'", "coating"}},
      {stack(glass_ext), {"bad.xml:", "'ext_ior'", "coating"}},
      {film(100, 1.33, R"(<bsdf type="roughdielectric"><float name="alpha" value="-0.2"/></bsdf>)"), {"bad.xml:", "'alpha'"}},
      {film(100, 1.33, R"(<bsdf type="roughconductor"><string name="material" value="Unobtainium"/></bsdf>)"),
       {"bad.xml:", "Unobtainium"}},
      {film(100, 1.33, rough_gold(0.2f, 0.2f) + rough_glass(0.2f, 0.2f)), {"bad.xml:", "second"}},
      {film(100, 1.33, R"(<bsdf type="roughdielectric"><float name="alpah" value="0.2"/></bsdf>)"), {"alpah"}},
  };
  for (const Case& c : cases) {
    const std::string e = test::build_error(test::sphere_scene_with(c.bsdf));
    for (const char* n : c.needles) EXPECT_NE(e.find(n), std::string::npos) << "'" << n << "' not in: " << e;
  }
  for (const std::string& ok : {film(100, 1.33, rough_gold(0.2f, 0.2f)), film(100, 1.33, rough_glass(0.1f, 0.3f)),
                                stack(rough_gold(0.2f, 0.2f)), stack(rough_glass(0.2f, 0.2f, "glass:bk7")),
                                film(100, 1.33, R"(<bsdf type="roughconductor">)" + roughness(0.2f, 0.2f) + "</bsdf>")})
    EXPECT_EQ(test::build_error(test::sphere_scene_with(ok)), "(no error)") << ok;
  // A bare rough conductor has no ext_ior at all: an unused parameter, still an error.
  EXPECT_NE(test::build_error(test::sphere_scene_with(gold_ext)), "(no error)");
}

}  // namespace
}  // namespace spectra
