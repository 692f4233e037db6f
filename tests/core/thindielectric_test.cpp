// `thindielectric` against closed forms: the incoherent slab series R' = R + T²R/(1 − R²) =
// 2R/(1 + R) (summed here term by term, with R from the Fresnel equations written out below), the
// lobe energies R' + T' = 1 per wavelength also with a dispersive index (which must not terminate
// the secondary wavelengths), renders of a pane and of a thick `dielectric` slab in front of a
// light at normal incidence (both transmit (1 − R)/(1 + R)), furnaces, a band-pass pane whose
// colour is integrated from the CIE tables, and the scene builder's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "bsdf_test_helpers.h"
#include "render_helpers.h"
#include "spectra/bsdfs/thindielectric.h"
#include "spectra/color/embedded_data.h"
#include "spectra/optics/ior.h"

namespace spectra {
namespace {

using test::direction_at;
using test::fresnel_reference;

constexpr double kPi = 3.14159265358979323846;
const SurfaceInteraction kSi{};

// The slab's reflectance as the explicit sum over internal bounces: R, then T·R^(2k+1)·T for the
// light that bounces 2k+1 times inside before leaving on the entry side.
double slab_series(double R) {
  double sum = R, term = (1 - R) * (1 - R) * R;
  for (int k = 0; k < 10000 && term > 1e-17; ++k, term *= R * R) sum += term;
  return sum;
}

std::unique_ptr<Bsdf> pane(std::shared_ptr<const IorSpectrum> n, std::shared_ptr<Spectrum> r = nullptr,
                           std::shared_ptr<Spectrum> t = nullptr) {
  return make_thindielectric_bsdf(std::move(n), make_constant(1.0), std::move(r), std::move(t));
}

// The two lobes of one sample: u1 = 0 always reflects, u1 → 1 always transmits (when possible).
struct Lobes {
  std::optional<BsdfSample> r, t;
};
Lobes both_lobes(const Bsdf& bsdf, Vec3 wi, SampledWavelengths w) {
  SampledWavelengths w2 = w;
  return {bsdf.sample(kSi, wi, 0.0f, Vec2(0.5f, 0.5f), w), bsdf.sample(kSi, wi, 0.99999994f, Vec2(0.5f, 0.5f), w2)};
}

TEST(ThinDielectric, ClosedFormEqualsTheBounceSeries) {
  for (double n : {1.0001, 1.33, 1.5, 2.4, 4.0})
    for (double theta : {0.0, 30.0, 60.0, 80.0, 89.0}) {
      // The reference from the float-rounded inputs the plugin sees (n = 1.0001 at 89° is
      // otherwise dominated by the rounding of n).
      const float cos_f = float(std::cos(theta * kPi / 180)), n_f = float(n);
      const double R = fresnel_reference(1.0, n_f, cos_f);
      EXPECT_NEAR(slab_series(R), 2 * R / (1 + R), 1e-12);
      EXPECT_NEAR(thin_slab_reflectance(cos_f, n_f), 2 * R / (1 + R), 2e-6) << "n " << n << " theta " << theta;
    }
  EXPECT_FLOAT_EQ(thin_slab_reflectance(0.0f, 1.5f), 1.0f) << "grazing";
  EXPECT_FLOAT_EQ(thin_slab_reflectance(1.0f, 1.0f), 0.0f) << "index matched";
}

TEST(ThinDielectric, LobeProbabilityIsTheSlabReflectanceOnBothSides) {
  for (double n : {1.33, 1.5, 2.4})
    for (bool below : {false, true})
      for (double theta : {0.0, 25.0, 50.0, 75.0, 88.0}) {
        const auto bsdf = pane(make_constant(n));
        const Vec3 wi = direction_at(theta, 40, below);
        // Stratified u1: the fraction of reflections is the lobe probability to within 1/N.
        const int N = 20000;
        int reflected = 0;
        for (int j = 0; j < N; ++j) {
          SampledWavelengths w = SampledWavelengths::sample(0.5f);
          const auto s = bsdf->sample(kSi, wi, (j + 0.5f) / N, Vec2(0.5f, 0.5f), w);
          ASSERT_TRUE(s);
          ASSERT_TRUE(s->weight.is_finite());
          EXPECT_EQ(s->eta, 1.0f);
          if (s->lobe == kBsdfDeltaReflection) {
            ++reflected;
            EXPECT_FLOAT_EQ(s->wo.x, -wi.x);
            EXPECT_FLOAT_EQ(s->wo.y, -wi.y);
            EXPECT_FLOAT_EQ(s->wo.z, wi.z);
          } else {
            EXPECT_EQ(s->lobe, unsigned(kBsdfDeltaTransmission));
            // Straight through, no refraction.
            EXPECT_FLOAT_EQ(s->wo.x, -wi.x);
            EXPECT_FLOAT_EQ(s->wo.y, -wi.y);
            EXPECT_FLOAT_EQ(s->wo.z, -wi.z);
          }
          for (int i = 0; i < kNumWavelengths; ++i) EXPECT_FLOAT_EQ(s->weight[i], 1.0f);
        }
        const double R = fresnel_reference(1.0, n, std::cos(theta * kPi / 180));
        EXPECT_NEAR(double(reflected) / N, slab_series(R), 1.5 / N) << "n " << n << " theta " << theta;
      }
}

TEST(ThinDielectric, DispersiveLobesConserveEnergyPerWavelengthWithoutTermination) {
  const auto sf11 = make_named_glass("sf11");
  const auto bsdf = pane(sf11);
  int checked = 0;
  for (float u : {0.05f, 0.3f, 0.77f})
    for (double theta : {0.0, 45.0, 70.0, 85.0}) {
      const SampledWavelengths w = SampledWavelengths::sample(u);
      const Vec3 wi = direction_at(theta, 10, false);
      SampledWavelengths wr = w, wt = w;
      const auto r = bsdf->sample(kSi, wi, 0.0f, Vec2(0.5f, 0.5f), wr);
      const auto t = bsdf->sample(kSi, wi, 0.99999994f, Vec2(0.5f, 0.5f), wt);
      ASSERT_TRUE(r && t);
      EXPECT_FALSE(wr.secondary_terminated());
      EXPECT_FALSE(wt.secondary_terminated());
      EXPECT_EQ(r->lobe, unsigned(kBsdfDeltaReflection));
      EXPECT_EQ(t->lobe, unsigned(kBsdfDeltaTransmission));
      EXPECT_NEAR(r->pdf + t->pdf, 1.0, 1e-6);
      double spread = 0;
      for (int i = 0; i < kNumWavelengths; ++i) {
        const double Rp = slab_series(fresnel_reference(1.0, sf11->eta(w.lambda_nm(i)), std::cos(theta * kPi / 180)));
        // Expected energy of each lobe at this wavelength, and their sum 1.
        EXPECT_NEAR(r->pdf * r->weight[i], Rp, 2e-6) << "lambda " << w.lambda_nm(i);
        EXPECT_NEAR(t->pdf * t->weight[i], 1 - Rp, 2e-6) << "lambda " << w.lambda_nm(i);
        EXPECT_NEAR(r->pdf * r->weight[i] + t->pdf * t->weight[i], 1.0, 2e-6);
        EXPECT_LE(r->weight[i], float(kNumWavelengths));
        spread = std::max(spread, std::abs(r->weight[i] - 1.0));
        ++checked;
      }
      if (theta == 0.0) EXPECT_GT(spread, 0.01) << "SF11's R' should vary across 360-830 nm";
    }
  EXPECT_EQ(checked, 48);

  // After a dispersive `dielectric` terminated the secondaries, the hero alone sets the lobe
  // probability, so its weight is exactly the factor.
  SampledWavelengths w = SampledWavelengths::sample(0.4f);
  w.terminate_secondary();
  const auto s = bsdf->sample(kSi, direction_at(30, 0, false), 0.0f, Vec2(0.5f, 0.5f), w);
  ASSERT_TRUE(s);
  EXPECT_FLOAT_EQ(s->weight[0], 1.0f);
}

TEST(ThinDielectric, FactorsScaleTheirLobes) {
  const auto bsdf = pane(make_constant(1.5), make_uniform_spectrum(0.25f), make_tabulated_spectrum({570, 600}, {1, 1}));
  SampledWavelengths w = SampledWavelengths::sample(0.1f);
  const auto [r, t] = both_lobes(*bsdf, direction_at(20, 0, false), w);
  ASSERT_TRUE(r && t);
  for (int i = 0; i < kNumWavelengths; ++i) {
    EXPECT_FLOAT_EQ(r->weight[i], 0.25f);
    const float l = w.lambda_nm(i);
    EXPECT_FLOAT_EQ(t->weight[i], l >= 570 && l <= 600 ? 1.0f : 0.0f) << l;
  }
}

// ------------------------------------------------------------------------------------- renders

// A pane (or `slab_xml`) filling a 5° view at normal incidence, with a uniform area light of
// radiance 1 behind it and black everywhere else: the image is the slab's transmittance.
std::string pane_before_light(const std::string& slab_xml, int max_depth = 64) {
  return R"(<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value=")" + std::to_string(max_depth) + R"("/></integrator>
    )" + test::sensor_16px("5", "0, 0, 5", "0, 0, 0") + slab_xml + R"(
    <shape type="rectangle"><transform name="to_world"><scale value="3"/><translate z="-2"/></transform>
      <bsdf type="diffuse"><float name="reflectance" value="0"/></bsdf>
      <emitter type="area"><spectrum name="radiance" value="1"/></emitter></shape>
  </scene>)";
}

// Luminance of linear Rec. 709 (IEC 61966-2-1: the Y row of the RGB → XYZ matrix).
double luminance(Vec3 rgb) { return 0.2126 * rgb.x + 0.7152 * rgb.y + 0.0722 * rgb.z; }
Vec3 mean_rgb(const RgbImage& img) {
  return Vec3(float(test::mean_channel(img, 0)), float(test::mean_channel(img, 1)), float(test::mean_channel(img, 2)));
}

TEST(ThinDielectricRender, PaneAndThickSlabTransmitTheSlabSeries) {
  // n = 2.4 separates the slab series (1 − R)/(1 + R) = 0.7100 from a single pass (1 − R)² =
  // 0.6896 by 3%, well above the ~0.3% noise of 256 × 256 samples.
  const double n = 2.4, R = fresnel_reference(1.0, n, 1.0), expected = (1 - R) / (1 + R);
  RenderSettings settings;
  settings.spp = 256;
  const RenderResult thin = test::render_xml(pane_before_light(R"(<shape type="rectangle"><transform name="to_world"><scale value="2"/></transform>
      <bsdf type="thindielectric"><float name="int_ior" value="2.4"/><float name="ext_ior" value="1"/></bsdf></shape>)"), settings);
  const RenderResult thick = test::render_xml(pane_before_light(R"(<shape type="cube"><transform name="to_world"><scale x="2" y="2" z="0.2"/></transform>
      <bsdf type="dielectric"><float name="int_ior" value="2.4"/><float name="ext_ior" value="1"/></bsdf></shape>)"), settings);
  const RenderResult open = test::render_xml(pane_before_light(""), settings);
  const double Y_open = luminance(mean_rgb(open.image)), Y_thin = luminance(mean_rgb(thin.image)),
               Y_thick = luminance(mean_rgb(thick.image));
  std::printf("light Y %.4f; pane T %.4f, thick slab T %.4f, closed form (1-R)/(1+R) %.4f, single pass %.4f\n",
              Y_open, Y_thin / Y_open, Y_thick / Y_open, expected, (1 - R) * (1 - R));
  EXPECT_NEAR(Y_open, 1.0, 0.01);
  EXPECT_NEAR(Y_thin / Y_open, expected, 0.01 * expected);
  EXPECT_NEAR(Y_thick / Y_open, expected, 0.01 * expected);
  EXPECT_EQ(thin.stats.invalid_samples + thick.stats.invalid_samples, 0);
}

TEST(ThinDielectricRender, PaneAndShellVanishInAFurnace) {
  // A dispersive pane: its weights vary per wavelength around 1 and must average to 1.
  const std::string xml = R"(<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="16"/></integrator>
    )" + test::sensor_16px("5", "0, 0, 5", "0, 0, 0") + R"(
    <emitter type="constant"><spectrum name="radiance" type="d65"/></emitter>
    <shape type="rectangle"><transform name="to_world"><rotate y="1" angle="40"/></transform>
      <bsdf type="thindielectric"><string name="int_ior" value="glass:sf11"/></bsdf></shape>
  </scene>)";
  const RenderResult r = test::render_xml(xml);
  const RenderResult sky = test::render_xml(R"(<scene version="3.0.0">
    <integrator type="path"/>)" + test::sensor_16px("5", "0, 0, 5", "0, 0, 0") + R"(
    <emitter type="constant"><spectrum name="radiance" type="d65"/></emitter></scene>)");
  const Vec3 pane = mean_rgb(r.image), open = mean_rgb(sky.image);
  std::printf("dispersive pane furnace (%.4f, %.4f, %.4f), sky (%.4f, %.4f, %.4f), split paths %llu\n", pane.x,
              pane.y, pane.z, open.x, open.y, open.z, (unsigned long long)r.stats.secondary_terminated);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(pane[c], open[c], 0.01 * open[c]) << "channel " << c;
  EXPECT_EQ(r.stats.secondary_terminated, 0u) << "a thin pane needs no wavelength split";
  EXPECT_EQ(r.stats.invalid_samples, 0);

  const auto shell = test::sphere_under_sky(R"(<bsdf type="thindielectric"><float name="int_ior" value="1.7"/></bsdf>)", false, 32);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(shell.centre[c], shell.corners[c], 0.02 * shell.corners[c]) << c;
  EXPECT_EQ(shell.invalid_samples, 0);
}

TEST(ThinDielectricRender, BandPassPaneHasTheColourOfItsBand) {
  // specular_transmittance 1 on 570-600 nm, 0 elsewhere. Expected XYZ of the transmitted light:
  // ∫₅₇₀⁶⁰⁰ cmf(λ)·T'(λ) dλ / ∫ȳ dλ (trapezoids on the CIE 1 nm table), with T' the slab series.
  const CsvTable cmf = embedded_table("cie1931_2deg_xyz_1nm.csv");
  const auto lambda = cmf.column("lambda_nm"), xb = cmf.column("xbar"), yb = cmf.column("ybar"), zb = cmf.column("zbar");
  const double R = fresnel_reference(1.0, 1.5, 1.0), T = (1 - R) / (1 + R);
  double X = 0, Y = 0, Z = 0, y_integral = 0;
  for (size_t i = 1; i < lambda.size(); ++i) {
    const double dl = lambda[i] - lambda[i - 1];
    y_integral += 0.5 * (yb[i] + yb[i - 1]) * dl;
    if (lambda[i - 1] >= 570 && lambda[i] <= 600) {
      X += 0.5 * (xb[i] + xb[i - 1]) * dl * T;
      Y += 0.5 * (yb[i] + yb[i - 1]) * dl * T;
      Z += 0.5 * (zb[i] + zb[i - 1]) * dl * T;
    }
  }
  X /= y_integral, Y /= y_integral, Z /= y_integral;
  RenderSettings settings;
  settings.spp = 512;
  const RenderResult r = test::render_xml(pane_before_light(R"(<shape type="rectangle"><transform name="to_world"><scale value="2"/></transform>
      <bsdf type="thindielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/>
        <spectrum name="specular_transmittance" value="570:1, 600:1"/></bsdf></shape>)"), settings);
  const Vec3 rgb = mean_rgb(r.image);
  // Linear sRGB → XYZ (IEC 61966-2-1).
  const double Xi = 0.4124 * rgb.x + 0.3576 * rgb.y + 0.1805 * rgb.z, Yi = luminance(rgb),
               Zi = 0.0193 * rgb.x + 0.1192 * rgb.y + 0.9505 * rgb.z;
  const double x = X / (X + Y + Z), y = Y / (X + Y + Z), xi = Xi / (Xi + Yi + Zi), yi = Yi / (Xi + Yi + Zi);
  std::printf("570-600 nm pane: Y %.4f (expected %.4f), xy (%.4f, %.4f) (expected (%.4f, %.4f)), rgb (%.4f, %.4f, %.4f)\n",
              Yi, Y, xi, yi, x, y, rgb.x, rgb.y, rgb.z);
  EXPECT_NEAR(Yi, Y, 0.03 * Y);
  EXPECT_NEAR(xi, x, 0.005);
  EXPECT_NEAR(yi, y, 0.005);
  EXPECT_GT(rgb.x, rgb.y);
  EXPECT_EQ(r.stats.invalid_samples, 0);
}

// ------------------------------------------------------------------------------- builder errors

std::string scene_with(const std::string& bsdf_xml) {
  return R"(<scene version="3.0.0">
    <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
    <shape type="sphere">)" + bsdf_xml + R"(</shape></scene>)";
}

TEST(ThinDielectricBuilder, ErrorsNameFileLineAndParameter) {
  EXPECT_NE(supported_plugins("bsdf").find("thindielectric"), std::string::npos);
  EXPECT_EQ(test::build_error(scene_with(R"(<bsdf type="thindielectric"/>)")), "(no error)");
  EXPECT_EQ(test::build_error(scene_with(R"(<bsdf type="thindielectric"><string name="int_ior" value="glass:bk7"/>
      <spectrum name="specular_transmittance" value="450:1, 451:1"/></bsdf>)")), "(no error)");
  for (const char* v : {"-1.5", "0", "nan"}) {
    const std::string e = test::build_error(scene_with(std::string(R"(<bsdf type="thindielectric"><float name="int_ior" value=")") + v + R"("/></bsdf>)"));
    EXPECT_NE(e.find("bad.xml:3"), std::string::npos) << v << ": " << e;
    EXPECT_NE(e.find("int_ior"), std::string::npos) << v << ": " << e;
  }
  const std::string over = test::build_error(scene_with(R"(<bsdf type="thindielectric"><float name="specular_transmittance" value="1.5"/></bsdf>)"));
  EXPECT_NE(over.find("specular_transmittance"), std::string::npos) << over;
  const std::string unused = test::build_error(scene_with(R"(<bsdf type="thindielectric"><float name="sigma_a" value="1"/></bsdf>)"));
  EXPECT_NE(unused.find("sigma_a"), std::string::npos) << unused;
}

}  // namespace
}  // namespace spectra
