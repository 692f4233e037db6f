// Smooth `conductor` and `dielectric` BSDFs against closed forms: normal-incidence reflectance of
// a metal from its tabulated n, k; the dielectric Fresnel equations (Born & Wolf §1.5.2) for the
// lobe probability; Snell's law; R + T = 1; dispersion handling; a glass sphere in a white
// furnace; and the scene builder's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "bsdf_test_helpers.h"
#include "render_helpers.h"
#include "spectra/bsdfs/conductor.h"
#include "spectra/bsdfs/dielectric.h"
#include "spectra/color/embedded_data.h"
#include "spectra/optics/ior.h"

namespace spectra {
namespace {

using test::bsdf_node;
using test::direction_at;
using test::fresnel_reference;

constexpr double kPi = 3.14159265358979323846;

const SurfaceInteraction kSi{};

// Linear interpolation in a CSV table of core/data, done here in double, independently of the
// plugin's table spectrum.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  for (size_t i = 1; i < x.size(); ++i)
    if (at <= x[i]) return y[i - 1] + (at - x[i - 1]) / (x[i] - x[i - 1]) * (y[i] - y[i - 1]);
  return y.back();
}

// ------------------------------------------------------------------------------------ conductor

TEST(Conductor, GoldAtNormalIncidenceMatchesClosedForm) {
  const CsvTable t = embedded_table("conductors/Au.csv");
  const auto l = t.column("lambda_nm"), n = t.column("n"), k = t.column("k");
  const auto bsdf = build_conductor_bsdf(bsdf_node(R"(<bsdf type="conductor"><string name="material" value="Au"/></bsdf>)"));
  int checked = 0;
  for (float u : {0.0f, 0.13f, 0.37f, 0.61f, 0.89f, 0.999f}) {
    SampledWavelengths w = SampledWavelengths::sample(u);
    const auto s = bsdf->sample(kSi, Vec3(0, 0, 1), 0.5f, Vec2(0.5f, 0.5f), w);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->pdf, 1.0f);
    EXPECT_EQ(s->lobe, unsigned(kBsdfDeltaReflection));
    for (int i = 0; i < kNumWavelengths; ++i) {
      const double nn = interpolate(l, n, w.lambda_nm(i)), kk = interpolate(l, k, w.lambda_nm(i));
      const double R = ((nn - 1) * (nn - 1) + kk * kk) / ((nn + 1) * (nn + 1) + kk * kk);
      EXPECT_NEAR(s->weight[i], R, 2e-4 * R) << "lambda " << w.lambda_nm(i) << " nm";
      ++checked;
    }
  }
  EXPECT_EQ(checked, 24);
}

TEST(Conductor, NoneIsAPerfectMirror) {
  const auto bsdf = build_conductor_bsdf(bsdf_node(R"(<bsdf type="conductor"/>)"));
  for (double theta : {0.0, 30.0, 75.0, 89.5}) {
    SampledWavelengths w = SampledWavelengths::sample(0.42f);
    const Vec3 wi = direction_at(theta);
    const auto s = bsdf->sample(kSi, wi, 0.3f, Vec2(0.1f, 0.9f), w);
    ASSERT_TRUE(s);
    for (int i = 0; i < kNumWavelengths; ++i) EXPECT_FLOAT_EQ(s->weight[i], 1.0f);
    // Mirror: same polar angle, opposite azimuth (wo = 2(wi·n)n − wi).
    EXPECT_FLOAT_EQ(s->wo.x, -wi.x);
    EXPECT_FLOAT_EQ(s->wo.y, -wi.y);
    EXPECT_FLOAT_EQ(s->wo.z, wi.z);
    EXPECT_EQ(bsdf->pdf(kSi, wi, s->wo, w), 0.0f);
    EXPECT_TRUE(bsdf->eval(kSi, wi, s->wo, w).is_black());
  }
  SampledWavelengths w = SampledWavelengths::sample(0.42f);
  EXPECT_FALSE(bsdf->sample(kSi, direction_at(30, 0, true), 0.3f, Vec2(0.1f, 0.9f), w)) << "one-sided";
}

TEST(Conductor, SpecularReflectanceScalesTheResult) {
  const auto bsdf = build_conductor_bsdf(bsdf_node(
      R"(<bsdf type="conductor"><float name="specular_reflectance" value="0.25"/></bsdf>)"));
  SampledWavelengths w = SampledWavelengths::sample(0.7f);
  const auto s = bsdf->sample(kSi, direction_at(40), 0.3f, Vec2(0.1f, 0.9f), w);
  ASSERT_TRUE(s);
  for (int i = 0; i < kNumWavelengths; ++i) EXPECT_FLOAT_EQ(s->weight[i], 0.25f);
}

TEST(Conductor, ExplicitEtaKMatchClosedForm) {
  const auto bsdf = build_conductor_bsdf(bsdf_node(
      R"(<bsdf type="conductor"><float name="eta" value="0.2"/><float name="k" value="3.0"/></bsdf>)"));
  SampledWavelengths w = SampledWavelengths::sample(0.2f);
  const auto s = bsdf->sample(kSi, Vec3(0, 0, 1), 0.3f, Vec2(0.1f, 0.9f), w);
  ASSERT_TRUE(s);
  const double R = (0.8 * 0.8 + 9.0) / (1.2 * 1.2 + 9.0);
  for (int i = 0; i < kNumWavelengths; ++i) EXPECT_NEAR(s->weight[i], R, 1e-5);
}

// ----------------------------------------------------------------------------------- dielectric

std::unique_ptr<Bsdf> glass(double n_int, double n_ext = 1.0) {
  return make_dielectric_bsdf(make_constant(n_int), make_constant(n_ext), nullptr, nullptr);
}

struct LobeStats {
  double reflected_fraction = 0, energy = 0;
  int reflected = 0, invalid = 0;
};

// Stratified u1 over [0, 1): the fraction of reflections is the probability of the lobe choice
// to within 1/N.
LobeStats run_lobes(const Bsdf& bsdf, Vec3 wi, int n = 20000) {
  LobeStats st;
  for (int j = 0; j < n; ++j) {
    SampledWavelengths w = SampledWavelengths::sample(0.5f);
    const auto s = bsdf.sample(kSi, wi, (j + 0.5f) / n, Vec2(0.5f, 0.5f), w);
    if (!s || !s->weight.is_finite() || !is_finite(s->wo)) {
      ++st.invalid;
      continue;
    }
    const bool refl = s->lobe == kBsdfDeltaReflection;
    st.reflected += refl;
    st.energy += s->weight.average() * (refl ? 1.0 : double(s->eta) * s->eta) / n;
  }
  st.reflected_fraction = double(st.reflected) / n;
  return st;
}

TEST(Dielectric, ReflectionProbabilityIsFresnel) {
  const auto bsdf = glass(1.5);
  struct Case { double theta; bool below; double n1, n2; };
  for (const Case c : {Case{0, false, 1, 1.5}, Case{60, false, 1, 1.5}, Case{30, true, 1.5, 1}, Case{85, false, 1, 1.5}}) {
    const double expected = fresnel_reference(c.n1, c.n2, std::cos(c.theta * kPi / 180));
    const LobeStats st = run_lobes(*bsdf, direction_at(c.theta, 30, c.below));
    EXPECT_EQ(st.invalid, 0);
    EXPECT_NEAR(st.reflected_fraction, expected, 1e-4) << "theta " << c.theta << (c.below ? " inside" : "");
  }
  // Normal incidence, closed form ((n − 1)/(n + 1))² = 0.04.
  EXPECT_NEAR(run_lobes(*bsdf, Vec3(0, 0, 1)).reflected_fraction, 0.04, 1e-4);
}

TEST(Dielectric, RefractionObeysSnell) {
  const double n = 1.5;
  const auto bsdf = glass(n);
  for (bool below : {false, true}) {
    for (double theta : {0.0, 10.0, 30.0, 40.0, 60.0, 89.0}) {
      const Vec3 wi = direction_at(theta, 30, below);
      SampledWavelengths w = SampledWavelengths::sample(0.3f);
      const auto s = bsdf->sample(kSi, wi, 0.9999f, Vec2(0.5f, 0.5f), w);
      const double n1 = below ? n : 1.0, n2 = below ? 1.0 : n;
      const double sin_i = std::sin(theta * kPi / 180);
      if (n1 * sin_i > n2) {  // beyond the critical angle: handled by the TIR test
        continue;
      }
      ASSERT_TRUE(s);
      ASSERT_EQ(s->lobe, unsigned(kBsdfDeltaTransmission)) << theta;
      EXPECT_NEAR(norm(s->wo), 1.0, 1e-6);
      EXPECT_LT(s->wo.z * wi.z, 0.0f) << "transmitted to the far side";
      const double sin_t = std::sqrt(double(s->wo.x) * s->wo.x + double(s->wo.y) * s->wo.y);
      EXPECT_NEAR(sin_t * n2, sin_i * n1, 1e-5) << "theta " << theta << (below ? " inside" : "");
      // In the plane of incidence, on the other side of the normal.
      EXPECT_LE(s->wo.x * wi.x + s->wo.y * wi.y, 1e-7f);
      EXPECT_NEAR(s->eta, n2 / n1, 1e-6);
      EXPECT_NEAR(s->weight[0], (n1 / n2) * (n1 / n2), 1e-6) << "radiance scaling";
    }
  }
}

TEST(Dielectric, TotalInternalReflectionOnlyReflects) {
  const auto bsdf = glass(1.5);
  // Critical angle asin(1/1.5) = 41.8°.
  for (double theta : {42.0, 60.0, 89.9, 90.0}) {
    const LobeStats st = run_lobes(*bsdf, direction_at(theta, 30, true), 2000);
    EXPECT_EQ(st.invalid, 0);
    EXPECT_EQ(st.reflected, 2000) << theta;
    EXPECT_NEAR(st.energy, 1.0, 1e-5);
  }
}

TEST(Dielectric, ReflectancePlusTransmittanceIsOne) {
  for (double n : {1.000277 / 1.5046, 1.33, 1.5046, 2.419}) {
    const auto bsdf = glass(n);
    for (bool below : {false, true})
      for (double theta : {0.0, 20.0, 45.0, 70.0, 88.0, 90.0}) {
        const LobeStats st = run_lobes(*bsdf, direction_at(theta, 70, below), 4000);
        EXPECT_EQ(st.invalid, 0);
        EXPECT_NEAR(st.energy, 1.0, 1e-5) << "n " << n << " theta " << theta << (below ? " inside" : "");
      }
  }
}

TEST(Dielectric, ExteriorIndexDividesInterior) {
  // Water (1.33) against a 1.2 medium: the relative index 1.33/1.2 sets the probability.
  const auto bsdf = glass(1.33, 1.2);
  const double expected = fresnel_reference(1.2, 1.33, std::cos(60 * kPi / 180));
  EXPECT_NEAR(run_lobes(*bsdf, direction_at(60)).reflected_fraction, expected, 1e-4);
}

TEST(Dielectric, DispersiveGlassTerminatesSecondaryWavelengths) {
  const auto bsdf = make_dielectric_bsdf(make_named_glass("sf11"), make_constant(1.0), nullptr, nullptr);
  const auto constant = glass(1.5);
  for (float u1 : {0.0f, 0.9999f}) {  // reflection, refraction
    SampledWavelengths w = SampledWavelengths::sample(0.3f);
    const float hero = w.lambda_nm(0);
    const auto s = bsdf->sample(kSi, direction_at(45), u1, Vec2(0.5f, 0.5f), w);
    ASSERT_TRUE(s);
    EXPECT_TRUE(w.secondary_terminated()) << "u1 " << u1;
    EXPECT_EQ(w.lambda_nm(0), hero);
    for (int i = 1; i < kNumWavelengths; ++i) EXPECT_EQ(s->weight[i], 0.0f);
    if (s->lobe == kBsdfDeltaTransmission) {
      // Snell with the hero wavelength's index.
      const double n = make_named_glass("sf11")->eta(hero);
      const double sin_t = std::hypot(double(s->wo.x), double(s->wo.y));
      EXPECT_NEAR(sin_t * n, std::sin(45 * kPi / 180), 1e-5);
    }
    SampledWavelengths w2 = SampledWavelengths::sample(0.3f);
    ASSERT_TRUE(constant->sample(kSi, direction_at(45), u1, Vec2(0.5f, 0.5f), w2));
    EXPECT_FALSE(w2.secondary_terminated()) << "u1 " << u1;
  }
  // The same through the scene description's "glass:" prefix.
  const auto from_xml = build_dielectric_bsdf(bsdf_node(
      R"(<bsdf type="dielectric"><string name="int_ior" value="glass:bk7"/></bsdf>)"));
  SampledWavelengths w = SampledWavelengths::sample(0.6f);
  ASSERT_TRUE(from_xml->sample(kSi, direction_at(20), 0.5f, Vec2(0.5f, 0.5f), w));
  EXPECT_TRUE(w.secondary_terminated());
}

TEST(Dielectric, MitsubaDefaultsAndNames) {
  // Default: bk7 (1.5046) inside air (1.000277), Mitsuba 3's table.
  const auto def = build_dielectric_bsdf(bsdf_node(R"(<bsdf type="dielectric"/>)"));
  EXPECT_NEAR(run_lobes(*def, Vec3(0, 0, 1)).reflected_fraction, fresnel_reference(1.000277, 1.5046, 1.0), 1e-4);
  const auto water = build_dielectric_bsdf(bsdf_node(
      R"(<bsdf type="dielectric"><string name="int_ior" value="water"/><string name="ext_ior" value="vacuum"/></bsdf>)"));
  EXPECT_NEAR(run_lobes(*water, direction_at(50)).reflected_fraction,
              fresnel_reference(1.0, 1.3330, std::cos(50 * kPi / 180)), 1e-4);
}

// --------------------------------------------------------------------------------- whole render

// A lossless glass sphere under a uniform sky (white furnace): every path that enters leaves
// again, with R + T = 1 at each interface and the 1/η² of entering undone on leaving, so the
// sphere must vanish into the sky.
TEST(Furnace, GlassSphereVanishesUnderConstantSky) {
  const auto [centre, corners, invalid] =
      test::sphere_under_sky(R"(<bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>)", false, 100);
  std::printf("glass furnace: centre (%.4f, %.4f, %.4f), corners (%.4f, %.4f, %.4f)\n", centre.x, centre.y,
              centre.z, corners.x, corners.y, corners.z);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(centre[c], corners[c], 0.02 * corners[c]) << "channel " << c;
    EXPECT_NEAR(corners[c], 1.0, 0.025) << "channel " << c;
  }
  EXPECT_EQ(invalid, 0);
}

// ------------------------------------------------------------------------------- builder errors

std::string scene_with(const std::string& bsdf_xml) {
  return R"(<scene version="3.0.0">
    <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
    <shape type="sphere">)" + bsdf_xml + R"(</shape></scene>)";
}

TEST(SpecularBuilder, ErrorsNameTheParameter) {
  const std::string unknown = test::build_error(scene_with(R"(<bsdf type="conductor"><string name="material" value="Unobtainium"/></bsdf>)"));
  EXPECT_NE(unknown.find("material"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("Unobtainium"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("Au"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("bad.xml"), std::string::npos) << unknown;

  const std::string both = test::build_error(scene_with(
      R"(<bsdf type="conductor"><string name="material" value="Au"/><float name="eta" value="1"/></bsdf>)"));
  EXPECT_NE(both.find("material"), std::string::npos) << both;

  const std::string neg_k = test::build_error(scene_with(R"(<bsdf type="conductor"><float name="eta" value="1"/><float name="k" value="-2"/></bsdf>)"));
  EXPECT_NE(neg_k.find("'k'"), std::string::npos) << neg_k;

  for (const char* v : {"-1.5", "0", "nan", "inf"}) {
    const std::string e = test::build_error(scene_with(std::string(R"(<bsdf type="dielectric"><float name="int_ior" value=")") + v + R"("/></bsdf>)"));
    EXPECT_NE(e.find("int_ior"), std::string::npos) << v << ": " << e;
  }
  const std::string bad_ext = test::build_error(scene_with(R"(<bsdf type="dielectric"><float name="ext_ior" value="-1"/></bsdf>)"));
  EXPECT_NE(bad_ext.find("ext_ior"), std::string::npos) << bad_ext;

  const std::string bad_name = test::build_error(scene_with(R"(<bsdf type="dielectric"><string name="int_ior" value="kryptonite"/></bsdf>)"));
  EXPECT_NE(bad_name.find("int_ior"), std::string::npos) << bad_name;
  EXPECT_NE(bad_name.find("bk7"), std::string::npos) << bad_name;
  const std::string bad_glass = test::build_error(scene_with(R"(<bsdf type="dielectric"><string name="int_ior" value="glass:kryptonite"/></bsdf>)"));
  EXPECT_NE(bad_glass.find("int_ior"), std::string::npos) << bad_glass;
  EXPECT_NE(bad_glass.find("sf11"), std::string::npos) << bad_glass;

  EXPECT_EQ(test::build_error(scene_with(R"(<bsdf type="dielectric"><string name="int_ior" value="glass:bk7"/></bsdf>)")), "(no error)");
  EXPECT_EQ(test::build_error(scene_with(R"(<bsdf type="conductor"><string name="material" value="Cu"/></bsdf>)")), "(no error)");
  EXPECT_NE(supported_plugins("bsdf").find("dielectric"), std::string::npos);
  EXPECT_NE(supported_plugins("bsdf").find("conductor"), std::string::npos);
}

}  // namespace
}  // namespace spectra
