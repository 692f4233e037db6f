// `principled` and `principledthin` (Mitsuba 3's Disney BSDFs) against independent references:
// chi-square tests of their sampling against their pdf in opaque, glossy-glass and thin
// configurations, with controls that must fail; the pdf's integral; sample weights against
// eval / pdf; reciprocity of the non-transmissive lobes; closed forms (the smooth metal is the
// Schlick reflectance of its base colour; the rough diffuse-only surface at normal incidence is
// Burley's 2012 diffuse in its product form; a smooth spec_trans = 1 surface is the dielectric's
// Fresnel split; a diff_trans = 2 sheet is a Lambertian transmitter); energy bounds; a coating
// of zero thickness and a quarter-wave film on principled; Mitsuba 3.9.1's own eval and pdf at
// 60 direction pairs (principled_mitsuba_values.h, bench/principled_peer_values.py); and the
// builder's errors. Mitsuba's images are compared in peer_image_test.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <algorithm>
#include <functional>
#include <random>
#include <vector>

#include "bsdf_test_helpers.h"
#include "chi2.h"
#include "principled_mitsuba_values.h"
#include "render_helpers.h"
#include "spectra/bsdfs/principled.h"
#include "spectra/bsdfs/principledthin.h"
#include "spectra/bsdfs/thinfilm.h"

namespace spectra {
namespace {

using test::direction_at;
using test::fresnel_reference;

constexpr double kPiD = 3.14159265358979323846;
const SurfaceInteraction kSi{};

std::unique_ptr<Bsdf> principled(const std::string& params) {
  const SceneNode& node = test::bsdf_node("<bsdf type=\"principled\">" + params + "</bsdf>");
  return build_principled_bsdf(node);
}
std::unique_ptr<Bsdf> thin(const std::string& params) {
  const SceneNode& node = test::bsdf_node("<bsdf type=\"principledthin\">" + params + "</bsdf>");
  return build_principledthin_bsdf(node);
}
std::string f(const char* name, double value) {
  char b[128];
  std::snprintf(b, sizeof b, "<float name=\"%s\" value=\"%g\"/>", name, value);
  return b;
}

// ------------------------------------------------------------------------------ Mitsuba's values

TEST(PrincipledPeer, EvalAndPdfMatchMitsubas) {
  // Mitsuba's eval and pdf at fixed directions for five configurations: the default, a metal
  // with anisotropy, sheen and flatness, a clearcoat (Mitsuba's form, principled.h), a glass from
  // both sides and a thin sheet. Differences are float round-off (Mitsuba's Fresnel and GGX code
  // are its own).
  int checked = 0, nonzero = 0;
  for (const test::MitsubaPrincipledValue& v : test::kMitsubaPrincipledValues) {
    const SceneNode& node = test::bsdf_node(v.bsdf_xml);
    const auto b = node.type == "principled" ? build_principled_bsdf(node) : build_principledthin_bsdf(node);
    SampledWavelengths w = SampledWavelengths::sample(0.5f);
    const Vec3 wi(v.wi[0], v.wi[1], v.wi[2]), wo(v.wo[0], v.wo[1], v.wo[2]);
    const double e = b->eval(kSi, wi, wo, w)[0], p = b->pdf(kSi, wi, wo, w);
    EXPECT_NEAR(e, v.f, 1e-6 + 2e-5 * v.f) << v.bsdf_xml << " wi (" << wi.x << ", " << wi.y << ", " << wi.z << ")";
    EXPECT_NEAR(p, v.pdf, 1e-6 + 2e-5 * v.pdf) << v.bsdf_xml << " wo (" << wo.x << ", " << wo.y << ", " << wo.z << ")";
    ++checked;
    nonzero += v.f > 0;
  }
  EXPECT_EQ(checked, 60);
  EXPECT_GT(nonzero, 40);
}

TEST(PrincipledPeer, ControlHalfTheClearcoatDoesNotMatch) {
  // The clearcoat configuration with clearcoat 0.5 for 1.0 must miss Mitsuba's values where the
  // coat reflects.
  int rows = 0, missed = 0;
  for (const test::MitsubaPrincipledValue& v : test::kMitsubaPrincipledValues) {
    std::string xml = v.bsdf_xml;
    const std::string coat = "name=\"clearcoat\" value=\"1.0\"";
    const size_t at = xml.find(coat);
    if (at == std::string::npos) continue;
    xml.replace(at, coat.size(), "name=\"clearcoat\" value=\"0.5\"");
    const auto b = build_principled_bsdf(test::bsdf_node(xml));
    SampledWavelengths w = SampledWavelengths::sample(0.5f);
    const double e = b->eval(kSi, Vec3(v.wi[0], v.wi[1], v.wi[2]), Vec3(v.wo[0], v.wo[1], v.wo[2]), w)[0];
    ++rows;
    missed += std::fabs(e - v.f) > 1e-6 + 2e-5 * v.f;
  }
  std::printf("clearcoat control: %d of %d rows miss Mitsuba's values\n", missed, rows);
  EXPECT_EQ(rows, 12);
  EXPECT_GE(missed, 10);
}

// ---------------------------------------------------------------------------------- chi-square

constexpr int kSamples = 250000;

test::ChiSquareResult chi2_of(const Bsdf& sampler, const Bsdf& density, Vec3 wi, int tests) {
  test::Chi2Options o;
  o.cos_theta_bins = 60;
  o.phi_bins = 80;
  o.test_count = tests;
  o.integration_eps = 1e-7;
  o.integration_max_depth = 10;
  SampledWavelengths w = SampledWavelengths::sample(0.4f);
  return test::chi2_test(
      [&](Vec2 u, float u1) -> std::optional<Vec3> {
        SampledWavelengths ws = w;
        const auto s = sampler.sample(kSi, wi, u1, u, ws);
        if (!s) return std::nullopt;
        return s->wo;
      },
      [&](Vec3 wo) { return double(density.pdf(kSi, wi, wo, w)); }, kSamples, o);
}

struct Config {
  const char* label;
  bool thin;
  std::string params;
  bool from_below;  // also test from inside (transmissive)
};

std::vector<Config> chi2_configs() {
  return {
      {"opaque default", false, "", false},
      {"metal, aniso, clearcoat", false,
       f("metallic", 0.6) + f("roughness", 0.4) + f("anisotropic", 0.6) + f("clearcoat", 0.7) + f("clearcoat_gloss", 0.2),
       false},
      {"glass, sheen", false,
       f("spec_trans", 0.8) + f("roughness", 0.35) + f("eta", 1.45) + f("sheen", 0.5) + f("spec_tint", 0.3), true},
      {"thin", true, f("spec_trans", 0.5) + f("diff_trans", 0.8) + f("roughness", 0.4) + f("eta", 1.33), true},
  };
}

TEST(PrincipledSampling, ChiSquareAgainstPdfAndPdfIntegratesToAtMostOne) {
  const std::vector<Config> configs = chi2_configs();
  const std::vector<double> angles = {10, 60};
  int tests = 0;
  for (const Config& c : configs) tests += int(angles.size()) * (c.from_below ? 2 : 1);
  for (const Config& c : configs) {
    const auto b = c.thin ? thin(c.params) : principled(c.params);
    for (bool below : {false, true}) {
      if (below && !c.from_below) continue;
      for (double theta : angles) {
        const Vec3 wi = direction_at(theta, 30, below);
        const auto r = chi2_of(*b, *b, wi, tests);
        std::printf("principled chi2 %-24s theta_i=%2.0f%s: X^2=%.1f dof=%d p=%.3g pdf integral=%.5f valid=%.5f\n",
                    c.label, theta, below ? " (inside)" : "", r.statistic, r.dof, r.p_value, r.pdf_integral,
                    r.valid_fraction);
        EXPECT_TRUE(r.passed) << c.label << " theta " << theta << (below ? " inside" : "") << "\n" << r.report;
        EXPECT_LE(r.pdf_integral, 1.0 + 2e-3) << c.label;
      }
    }
  }
}

TEST(PrincipledSampling, ChiSquareControlsFail) {
  const Vec3 wi = direction_at(40);
  // The sampler of roughness 0.4 against the pdf of roughness 0.5, and a sampler with a clearcoat
  // against the pdf of the same surface without one.
  const auto sampler = principled(f("metallic", 0.5) + f("roughness", 0.4));
  const auto wrong_roughness = principled(f("metallic", 0.5) + f("roughness", 0.5));
  const auto coated = principled(f("roughness", 0.6) + f("clearcoat", 1.0) + f("clearcoat_gloss", 0.3));
  const auto uncoated = principled(f("roughness", 0.6) + f("clearcoat_gloss", 0.3));
  const std::pair<const Bsdf*, const Bsdf*> controls[] = {{sampler.get(), wrong_roughness.get()},
                                                          {coated.get(), uncoated.get()}};
  for (const auto& [s, p] : controls) {
    const auto r = chi2_of(*s, *p, wi, 1);
    std::printf("principled chi2 control (pdf of %s): X^2=%.1f dof=%d p=%.3g (%s)\n", p->to_string().c_str(),
                r.statistic, r.dof, r.p_value, r.passed ? "passed: BAD" : "rejected, as it must be");
    EXPECT_FALSE(r.passed);
  }
}

// ------------------------------------------------------------------------ weights, reciprocity

TEST(PrincipledSampling, WeightIsEvalOverPdf) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (const Config& c : chi2_configs()) {
    const auto b = c.thin ? thin(c.params) : principled(c.params);
    int samples = 0;
    for (int i = 0; i < 2000; ++i) {
      SampledWavelengths w = SampledWavelengths::sample(u(rng));
      const Vec3 wi = direction_at(89.0 * u(rng), 360.0 * u(rng), c.from_below && u(rng) < 0.5f);
      const auto s = b->sample(kSi, wi, u(rng), Vec2(u(rng), u(rng)), w);
      if (!s) continue;
      ++samples;
      const float pdf = b->pdf(kSi, wi, s->wo, w);
      const SampledSpectrum e = b->eval(kSi, wi, s->wo, w);
      ASSERT_NEAR(s->pdf, pdf, 1e-4f * pdf) << c.label;
      for (int k = 0; k < kNumWavelengths; ++k) ASSERT_NEAR(s->weight[k], e[k] / pdf, 1e-4f * s->weight[k] + 1e-7f) << c.label;
    }
    EXPECT_GT(samples, 1700) << c.label;
  }
}

TEST(PrincipledEval, ReflectionIsReciprocal) {
  // Every reflection lobe (diffuse with retro-reflection and flatness, sheen, the tinted metallic
  // specular, clearcoat) is symmetric in wi and wo: f(a, c) = f(c, a), with eval = f |cos θo|.
  const auto b = principled("<rgb name=\"base_color\" value=\"0.8, 0.3, 0.1\"/>" + f("metallic", 0.3) +
                            f("roughness", 0.45) + f("anisotropic", 0.4) + f("spec_tint", 0.5) + f("sheen", 0.6) +
                            f("sheen_tint", 0.5) + f("flatness", 0.4) + f("clearcoat", 0.8) + f("clearcoat_gloss", 0.6));
  const auto t = thin(f("roughness", 0.3) + f("spec_trans", 0.4) + f("sheen", 0.5) + f("spec_tint", 0.2));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const Bsdf* bsdf : {b.get(), t.get()}) {
    double worst = 0;
    for (int i = 0; i < 2000; ++i) {
      SampledWavelengths w = SampledWavelengths::sample(float(u(rng)));
      const Vec3 a = direction_at(89.5 * u(rng), 360 * u(rng)), c = direction_at(89.5 * u(rng), 360 * u(rng));
      const SampledSpectrum f_ac = bsdf->eval(kSi, a, c, w), f_ca = bsdf->eval(kSi, c, a, w);
      for (int k = 0; k < kNumWavelengths; ++k) {
        ASSERT_GT(f_ac[k], 0.0f);
        worst = std::max(worst, std::fabs((double(f_ac[k]) / c.z) / (double(f_ca[k]) / a.z) - 1));
      }
    }
    std::printf("%s reciprocity: worst relative difference %.2e\n", bsdf->to_string().c_str(), worst);
    EXPECT_LT(worst, 2e-4);
  }
}

// ------------------------------------------------------------------------------- closed forms

// Directional albedo by the BSDF's own sampler (checked above) on a jittered grid, per wavelength,
// with the radiance-mode 1/η² of refraction undone so that it counts energy. The lobe choice u1 is
// stratified too, its n² strata shuffled over the cells (a Latin hypercube in u1): a lobe chosen
// at random would add a binomial noise of several percent to the split between lobes.
struct SampledAlbedo {
  SampledSpectrum reflected, transmitted;
  double standard_error = 0;  // of the first wavelength's total
};
SampledAlbedo albedo_of(const Bsdf& b, Vec3 wi, const SampledWavelengths& wavelengths, int grid = 256) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  SampledAlbedo a;
  double sum = 0, sum2 = 0;
  std::vector<int> strata(size_t(grid) * grid);
  for (size_t i = 0; i < strata.size(); ++i) strata[i] = int(i);
  std::shuffle(strata.begin(), strata.end(), rng);
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j) {
      SampledWavelengths w = wavelengths;
      const float u1 = (strata[size_t(i) * grid + j] + u(rng)) / float(strata.size());
      const auto s = b.sample(kSi, wi, u1, Vec2((i + u(rng)) / grid, (j + u(rng)) / grid), w);
      if (!s) continue;
      const bool reflected = s->wo.z * wi.z > 0;
      const SampledSpectrum e = s->weight * (reflected ? 1.0f : s->eta * s->eta);
      (reflected ? a.reflected : a.transmitted) += e;
      sum += e[0];
      sum2 += double(e[0]) * e[0];
    }
  const double n = double(grid) * grid, mean = sum / n;
  a.reflected *= float(1 / n);
  a.transmitted *= float(1 / n);
  a.standard_error = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
  return a;
}

// A base colour that varies across the spectrum, linear in λ between its two nodes.
const char* kSlopedBase = "<spectrum name=\"base_color\" value=\"360:0.9, 830:0.2\"/>";
double sloped_base(double lambda_nm) { return 0.9 - 0.7 * (lambda_nm - 360) / 470; }

TEST(PrincipledClosedForm, SmoothMetalIsSchlickOfBaseColour) {
  // metallic = 1 leaves only the specular lobe, whose Fresnel term is then Schlick's
  // R0 + (1 − R0)(1 − cos θ)⁵ with R0 = base_color (Burley 2012 §5.2); roughness 0 (α = 0.001)
  // makes it a mirror, whose albedo is that term at cos θi.
  const auto b = principled(std::string(kSlopedBase) + f("metallic", 1) + f("roughness", 0));
  const SampledWavelengths w = SampledWavelengths::sample(0.3f);
  for (double theta : {0.0, 45.0, 75.0}) {
    const SampledAlbedo a = albedo_of(*b, direction_at(theta), w, 64);
    const double w5 = std::pow(1 - std::cos(theta * kPiD / 180), 5);
    for (int k = 0; k < kNumWavelengths; ++k) {
      const double r0 = sloped_base(w.lambda_nm(k)), expected = r0 + (1 - r0) * w5;
      EXPECT_NEAR(a.reflected[k], expected, 2e-3 * expected) << "theta " << theta << " λ " << w.lambda_nm(k);
    }
    EXPECT_TRUE(a.transmitted.is_black());
  }
}

// Burley 2012 §5.3 in its product form: f_d = ρ/π (1 + (F_D90 − 1)(1 − cos θl)⁵)(1 + (F_D90 − 1)
// (1 − cos θv)⁵), F_D90 = 0.5 + 2 roughness cos²θd (Mitsuba writes it as Burley 2015's sum of a
// Lambert and a retro-reflection part, the same function).
double burley_diffuse(double rho, double cos_l, double cos_v, double cos_d, double roughness) {
  const double fd90 = 0.5 + 2 * roughness * cos_d * cos_d;
  return rho / kPiD * (1 + (fd90 - 1) * std::pow(1 - cos_l, 5)) * (1 + (fd90 - 1) * std::pow(1 - cos_v, 5));
}

TEST(PrincipledClosedForm, RoughDiffuseAtNormalIncidenceIsBurleys) {
  // specular = 0 gives η = 1: no specular reflection, so only the diffuse lobe is left.
  const auto b = principled(std::string(kSlopedBase) + f("roughness", 1) + f("specular", 0));
  SampledWavelengths w = SampledWavelengths::sample(0.7f);
  const Vec3 wi(0, 0, 1);
  for (double theta_o : {0.0, 20.0, 50.0, 80.0, 89.0}) {
    const Vec3 wo = direction_at(theta_o, 70);
    const double cos_o = std::cos(theta_o * kPiD / 180), cos_d = std::cos(theta_o * kPiD / 360);
    const SampledSpectrum e = b->eval(kSi, wi, wo, w);
    for (int k = 0; k < kNumWavelengths; ++k) {
      const double expected = burley_diffuse(sloped_base(w.lambda_nm(k)), cos_o, 1, cos_d, 1) * cos_o;
      EXPECT_NEAR(e[k], expected, 1e-5 + 1e-4 * expected) << theta_o;
    }
  }
  // Its albedo at normal incidence, 2π ∫ f cos θ sin θ dθ by the midpoint rule, against the
  // sampler's.
  double integral = 0;
  constexpr int kSteps = 20000;
  for (int i = 0; i < kSteps; ++i) {
    const double t = (i + 0.5) * (kPiD / 2) / kSteps;
    integral += burley_diffuse(1, std::cos(t), 1, std::cos(t / 2), 1) * std::cos(t) * std::sin(t) * (kPiD / 2) / kSteps;
  }
  integral *= 2 * kPiD;
  const SampledAlbedo a = albedo_of(*b, wi, w);
  std::printf("rough diffuse albedo at normal incidence: sampled %.5f ± %.5f (λ %.0f nm), Burley %.5f\n",
              a.reflected[0], a.standard_error, w.lambda_nm(0), integral * sloped_base(w.lambda_nm(0)));
  for (int k = 0; k < kNumWavelengths; ++k)
    EXPECT_NEAR(a.reflected[k], integral * sloped_base(w.lambda_nm(k)), 4 * a.standard_error + 1e-3);
}

TEST(PrincipledClosedForm, SmoothGlassSplitsAsTheDielectricFresnelTerm) {
  // spec_trans = 1 and metallic = 0 leave the two dielectric lobes; at roughness 0 they are the
  // smooth interface: reflection F(θ, η) (Born & Wolf §1.5.2) and transmission (1 − F) times
  // √base_color, which a white base makes 1.
  const auto b = principled(f("spec_trans", 1) + f("roughness", 0) + f("eta", 1.5) + "<float name=\"base_color\" value=\"1\"/>");
  const SampledWavelengths w = SampledWavelengths::sample(0.5f);
  for (bool below : {false, true})
    for (double theta : {0.0, 30.0, 60.0}) {
      const SampledAlbedo a = albedo_of(*b, direction_at(theta, 30, below), w, 64);
      const double F = below ? fresnel_reference(1.5, 1.0, std::cos(theta * kPiD / 180))
                             : fresnel_reference(1.0, 1.5, std::cos(theta * kPiD / 180));
      EXPECT_NEAR(a.reflected[0], F, 3e-3) << theta << (below ? " inside" : "");
      EXPECT_NEAR(a.transmitted[0], 1 - F, 3e-3) << theta << (below ? " inside" : "");
    }
}

TEST(PrincipledThinClosedForm, DiffTransTwoIsALambertianTransmitter) {
  // spec_trans = 0 and diff_trans = 2 (Mitsuba's full range) leave ρ/π |cos θo| on the far side
  // only, from either side.
  const auto b = thin(std::string(kSlopedBase) + f("diff_trans", 2));
  SampledWavelengths w = SampledWavelengths::sample(0.2f);
  for (bool below : {false, true}) {
    const Vec3 wi = direction_at(35, 10, below);
    for (double theta_o : {5.0, 45.0, 85.0}) {
      const SampledSpectrum across = b->eval(kSi, wi, direction_at(theta_o, 200, !below), w);
      const SampledSpectrum back = b->eval(kSi, wi, direction_at(theta_o, 200, below), w);
      for (int k = 0; k < kNumWavelengths; ++k) {
        const double expected = sloped_base(w.lambda_nm(k)) / kPiD * std::cos(theta_o * kPiD / 180);
        EXPECT_NEAR(across[k], expected, 1e-4 * expected);
      }
      EXPECT_TRUE(back.is_black());
    }
  }
}

TEST(PrincipledThinClosedForm, SmoothSpecularSheetReflectsFAndTransmitsTheRest) {
  // spec_trans = 1: reflection F(θ, η) of the sheet's face, straight-through transmission
  // (1 − F) base_color (no second face, as Mitsuba's model); a white base conserves energy.
  const auto b = thin(f("spec_trans", 1) + f("roughness", 0) + f("eta", 1.5) + "<float name=\"base_color\" value=\"1\"/>");
  const SampledWavelengths w = SampledWavelengths::sample(0.5f);
  for (double theta : {0.0, 40.0, 70.0}) {
    const SampledAlbedo a = albedo_of(*b, direction_at(theta, 30, true), w, 64);
    const double F = fresnel_reference(1.0, 1.5, std::cos(theta * kPiD / 180));
    EXPECT_NEAR(a.reflected[0], F, 3e-3) << theta;
    EXPECT_NEAR(a.transmitted[0], 1 - F, 3e-3) << theta;
  }
}

// ------------------------------------------------------------------------------------- energy

TEST(PrincipledEnergy, WhiteFurnaceAtMostOneWhereThePartsConserveEnergy) {
  // The metal (single-scattering microfacets with a Schlick term ≤ 1), the glass (F + (1 − F))
  // and the specular-only surfaces (a black base: the dielectric reflection, the clearcoat) keep
  // their albedo at most 1. The diffuse part does not (next test).
  const SampledWavelengths w = SampledWavelengths::sample(0.5f);
  const std::string white = "<float name=\"base_color\" value=\"1\"/>", black = "<float name=\"base_color\" value=\"0\"/>";
  const std::pair<const char*, std::string> cases[] = {
      {"metal rough 0.5", white + f("metallic", 1) + f("roughness", 0.5)},
      {"metal aniso", white + f("metallic", 1) + f("roughness", 0.3) + f("anisotropic", 0.8)},
      {"glass rough 0.4", white + f("spec_trans", 1) + f("roughness", 0.4)},
      {"black base", black},
      {"black base, clearcoat", black + f("clearcoat", 1) + f("clearcoat_gloss", 1)},
  };
  for (const auto& [label, params] : cases) {
    const auto b = principled(params);
    for (double theta : {0.0, 60.0, 85.0}) {
      const SampledAlbedo a = albedo_of(*b, direction_at(theta), w);
      const double total = a.reflected[0] + a.transmitted[0];
      std::printf("principled furnace %-22s theta_i=%2.0f: albedo %.4f ± %.4f\n", label, theta, total, a.standard_error);
      EXPECT_LE(total, 1.0 + 4 * a.standard_error) << label << " theta " << theta;
      EXPECT_GT(total, 0.0) << label;
    }
  }
}

TEST(PrincipledEnergy, DiffuseAndSheenAlbedoIsBurleysIntegralAtEveryAngle) {
  // Disney's diffuse is not energy-conserving: its retro-reflection exceeds Lambert's towards
  // grazing angles (Burley 2012 §5.3), and the sheen ((1 − cos θd)⁵ with no 1/π, Burley 2012
  // §B.1) adds to it. With specular = 0 (η = 1, no specular lobe) the albedo of a white surface
  // must be the hemispherical integral of burley_diffuse + sheen (1 − cos θd)⁵, by the midpoint
  // rule here, at every incidence: so the excess over 1 is the model's, not the sampler's.
  const SampledWavelengths w = SampledWavelengths::sample(0.5f);
  for (double roughness : {0.5, 1.0})
    for (double sheen : {0.0, 1.0}) {
      const auto b = principled("<float name=\"base_color\" value=\"1\"/>" + f("specular", 0) + f("roughness", roughness) +
                                f("sheen", sheen));
      for (double theta : {0.0, 60.0, 85.0}) {
        const Vec3 wi = direction_at(theta, 0);
        constexpr int kTheta = 300, kPhi = 600;
        double integral = 0;
        for (int i = 0; i < kTheta; ++i) {
          const double t = (i + 0.5) * (kPiD / 2) / kTheta;
          for (int j = 0; j < kPhi; ++j) {
            const double p = (j + 0.5) * 2 * kPiD / kPhi;
            const double wo[3] = {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)};
            double h[3] = {wi.x + wo[0], wi.y + wo[1], wi.z + wo[2]};
            const double len = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
            const double cos_d = (h[0] * wo[0] + h[1] * wo[1] + h[2] * wo[2]) / len;
            const double fr = burley_diffuse(1, wo[2], wi.z, cos_d, roughness) + sheen * std::pow(1 - cos_d, 5);
            integral += fr * wo[2] * std::sin(t);
          }
        }
        integral *= (kPiD / 2 / kTheta) * (2 * kPiD / kPhi);
        const SampledAlbedo a = albedo_of(*b, wi, w);
        std::printf("principled diffuse roughness %.1f sheen %.0f theta_i=%2.0f: albedo %.4f ± %.4f, integral %.4f\n",
                    roughness, sheen, theta, a.reflected[0], a.standard_error, integral);
        EXPECT_NEAR(a.reflected[0], integral, 4 * a.standard_error + 2e-3);
      }
    }
}

// ---------------------------------------------------------------------------- under a coating

TEST(PrincipledCoating, ZeroThicknessFilmIsTheBareSurface) {
  // A thinfilm of d = 0 on a principled base is the bare interface between the ambient (1) and
  // η: the same eval and pdf as the principled alone.
  const std::string base = "<rgb name=\"base_color\" value=\"0.7, 0.4, 0.2\"/>" + f("roughness", 0.3) +
                           f("metallic", 0.2) + f("spec_trans", 0.5) + f("eta", 1.5) + f("clearcoat", 0.4);
  const auto coated = build_thinfilm_bsdf(test::bsdf_node(
      "<bsdf type=\"thinfilm\"><float name=\"thickness\" value=\"0\"/><float name=\"film_ior\" value=\"1.8\"/>"
      "<bsdf type=\"principled\">" + base + "</bsdf></bsdf>"));
  const auto bare = principled(base);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    SampledWavelengths w = SampledWavelengths::sample(float(u(rng)));
    const Vec3 wi = direction_at(85 * u(rng), 360 * u(rng), u(rng) < 0.3);
    const Vec3 wo = direction_at(85 * u(rng), 360 * u(rng), u(rng) < 0.5);
    const SampledSpectrum a = coated->eval(kSi, wi, wo, w), b = bare->eval(kSi, wi, wo, w);
    for (int k = 0; k < kNumWavelengths; ++k) ASSERT_NEAR(a[k], b[k], 1e-5 + 2e-4 * b[k]);
    // The lobe choice uses the coating's reflect_probability, a defensive mixture, so the pdfs
    // differ; both must be valid densities (chi-square below).
  }
  const auto r = chi2_of(*coated, *coated, direction_at(50), 1);
  std::printf("coated principled chi2: X^2=%.1f dof=%d p=%.3g pdf integral=%.5f\n", r.statistic, r.dof, r.p_value, r.pdf_integral);
  EXPECT_TRUE(r.passed) << r.report;
}

TEST(PrincipledCoating, QuarterWaveFilmOnSmoothGlassSurface) {
  // A smooth, black, non-metallic principled (only its dielectric specular reflection is left)
  // under a film of index n1 and thickness d on η = 1.5, at normal incidence: the single-film
  // reflectance |(r01 + r12 e^{2iδ}) / (1 + r01 r12 e^{2iδ})|², δ = 2π n1 d / λ (Born & Wolf
  // §1.6.4, eq. 58), written out here. A quarter-wave film of n1 = √1.5 at 550 nm is the ideal
  // anti-reflection coating, 0 at 550 nm.
  const double n1 = std::sqrt(1.5), d = 550 / (4 * n1);
  char film[256];
  std::snprintf(film, sizeof film,
                "<bsdf type=\"thinfilm\"><float name=\"thickness\" value=\"%.6f\"/><float name=\"film_ior\" value=\"%.6f\"/>",
                d, n1);
  const auto b = build_thinfilm_bsdf(test::bsdf_node(std::string(film) + "<bsdf type=\"principled\">" +
                                                     "<float name=\"base_color\" value=\"0\"/>" + f("roughness", 0) +
                                                     f("eta", 1.5) + "</bsdf></bsdf>"));
  const SampledWavelengths w = SampledWavelengths::sample(0.45f);
  const SampledAlbedo a = albedo_of(*b, Vec3(0, 0, 1), w, 32);
  for (int k = 0; k < kNumWavelengths; ++k) {
    const double lambda = w.lambda_nm(k), r01 = (1 - n1) / (1 + n1), r12 = (n1 - 1.5) / (n1 + 1.5);
    const std::complex<double> phase = std::polar(1.0, 4 * kPiD * n1 * d / lambda);
    const double R = std::norm((r01 + r12 * phase) / (1.0 + r01 * r12 * phase));
    EXPECT_NEAR(a.reflected[k], R, 2e-4 + 2e-3 * R) << "λ " << lambda;
  }
}

// -------------------------------------------------------------------------------------- builder

void expect_error(const std::string& bsdf_xml, const std::vector<std::string>& needles) {
  const std::string e = test::build_error(test::sphere_scene_with(bsdf_xml));
  for (const std::string& n : needles) EXPECT_NE(e.find(n), std::string::npos) << "'" << n << "' in: " << e;
}

TEST(PrincipledBuilder, ErrorsNameFileLineAndParameter) {
  // The bsdf starts on line 4 of sphere_scene_with's text; its parameters follow on line 5.
  expect_error("<bsdf type=\"principled\">\n<float name=\"eta\" value=\"1.4\"/><float name=\"specular\" value=\"0.5\"/></bsdf>",
               {"bad.xml:5", "specular", "not both"});
  expect_error("<bsdf type=\"principled\">\n<float name=\"roughness\" value=\"1.5\"/></bsdf>", {"bad.xml:5", "roughness"});
  expect_error("<bsdf type=\"principled\">\n<float name=\"metallic\" value=\"-0.1\"/></bsdf>", {"bad.xml:5", "metallic"});
  expect_error("<bsdf type=\"principled\">\n<float name=\"eta\" value=\"0\"/></bsdf>", {"bad.xml:5", "eta", "(0, 10]"});
  expect_error("<bsdf type=\"principled\">\n<float name=\"specular\" value=\"13\"/></bsdf>", {"bad.xml:5", "specular", "12.5"});
  expect_error("<bsdf type=\"principled\">\n<rgb name=\"base_color\" value=\"1.2, 0.5, 0.5\"/></bsdf>", {"bad.xml:5", "base_color"});
  expect_error("<bsdf type=\"principled\">\n<float name=\"clearcoat_sampling_rate\" value=\"-1\"/></bsdf>",
               {"bad.xml:5", "clearcoat_sampling_rate"});
  expect_error("<bsdf type=\"principled\">\n<texture name=\"clearcoat\" type=\"checkerboard\"><float name=\"color0\" value=\"2\"/></texture></bsdf>",
               {"bad.xml:5", "clearcoat"});
  expect_error("<bsdf type=\"principled\">\n<float name=\"diff_trans\" value=\"0.5\"/></bsdf>",
               {"bad.xml:5", "unused parameter 'diff_trans'"});
  expect_error("<bsdf type=\"principledthin\">\n<float name=\"diff_trans\" value=\"2.5\"/></bsdf>", {"bad.xml:5", "diff_trans"});
  expect_error("<bsdf type=\"principledthin\">\n<float name=\"metallic\" value=\"0.5\"/></bsdf>",
               {"bad.xml:5", "unused parameter 'metallic'"});
  // Controls: Mitsuba's documentation snippets build, and textured weights as Mitsuba allows.
  EXPECT_EQ(test::build_error(test::sphere_scene_with(R"(<bsdf type="principled">
      <rgb name="base_color" value="1.0,1.0,1.0"/><float name="metallic" value="0.7"/><float name="specular" value="0.6"/>
      <float name="roughness" value="0.2"/><float name="spec_tint" value="0.4"/><float name="anisotropic" value="0.5"/>
      <float name="sheen" value="0.3"/><float name="sheen_tint" value="0.2"/><float name="clearcoat" value="0.6"/>
      <float name="clearcoat_gloss" value="0.3"/><float name="spec_trans" value="0.4"/></bsdf>)")),
            "(no error)");
  EXPECT_EQ(test::build_error(test::sphere_scene_with(R"(<bsdf type="principled">
      <texture name="metallic" type="checkerboard"><float name="color0" value="0.7"/><float name="color1" value="0.1"/></texture>
      <texture name="roughness" type="checkerboard"/><texture name="base_color" type="checkerboard"/></bsdf>)")),
            "(no error)");
  EXPECT_EQ(test::build_error(test::sphere_scene_with(R"(<bsdf type="principledthin">
      <rgb name="base_color" value="0.7,0.1,0.1 "/><float name="roughness" value="0.15" /><float name="spec_tint" value="0.1" />
      <float name="anisotropic" value="0.5" /><float name="spec_trans" value="0.8" /><float name="diff_trans" value="0.3" />
      <float name="eta" value="1.33" /></bsdf>)")),
            "(no error)");
  EXPECT_EQ(test::build_error(test::sphere_scene_with(R"(<bsdf type="thinfilm"><float name="thickness" value="300"/>
      <bsdf type="principled"><float name="metallic" value="0.5"/></bsdf></bsdf>)")),
            "(no error)");
}

TEST(PrincipledBuilder, SpecularSetsEtaAsMitsuba) {
  // η = 2 / (1 − √(0.08 specular)) − 1: specular 0.5 → 1.5 (Mitsuba's default), so eta = 1.5 and
  // the default give the same surface.
  const auto by_default = principled(""), by_eta = principled(f("eta", 1.5));
  SampledWavelengths w = SampledWavelengths::sample(0.5f);
  for (double theta : {10.0, 50.0, 80.0}) {
    const Vec3 wi = direction_at(theta), wo = direction_at(40, 200);
    EXPECT_NEAR(by_default->eval(kSi, wi, wo, w)[0], by_eta->eval(kSi, wi, wo, w)[0], 1e-5);
  }
  // The mirror (roughness 0) of a black base reflects the exact F(θ, η) of the η that
  // specular = 0.8 gives.
  const auto mirror = principled("<float name=\"base_color\" value=\"0\"/>" + f("roughness", 0) + f("specular", 0.8));
  const double eta = 2 / (1 - std::sqrt(0.08 * 0.8)) - 1;
  const SampledAlbedo a = albedo_of(*mirror, direction_at(30), w, 32);
  EXPECT_NEAR(a.reflected[0], fresnel_reference(1.0, eta, std::cos(30 * kPiD / 180)), 2e-3);
}

}  // namespace
}  // namespace spectra
