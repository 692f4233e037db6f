// The `morpho` BSDF: chi-square of its sampling (with a control that must fail), reciprocity,
// energy (the albedo integrated numerically over the hemisphere), the structural-colour physics
// (the normal-incidence peak in the blue, moving to shorter wavelengths with the angle, and the
// lossless stack's peaks against the Bragg condition, a closed form), the anisotropy along the
// uv tangent of a mesh, and the scene errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "bsdf_test_helpers.h"
#include "chi2.h"
#include "render_helpers.h"
#include "spectra/bsdfs/morpho.h"
#include "spectra/optics/transfer_matrix_stack.h"
#include "spectra/shapes/shape.h"

namespace spectra {
namespace {

using test::direction_at;

constexpr double kPiD = 3.14159265358979323846;
const SurfaceInteraction kSi{};

// Hero wavelengths starting at lambda_nm (uniform sampling puts the others 117.5 nm apart).
SampledWavelengths wavelengths_from(double lambda_nm) {
  return SampledWavelengths::sample(float((lambda_nm - kLambdaMinNm) / (kLambdaMaxNm - kLambdaMinNm)),
                                    WavelengthSampling::Uniform);
}

std::unique_ptr<Bsdf> morpho(MorphoParameters p = {}) { return make_morpho_bsdf(p); }

// ------------------------------------------------------------------------------------ sampling

test::ChiSquareResult chi2_of(const Bsdf& sampler, const Bsdf& density, Vec3 wi, int test_count) {
  test::Chi2Options o;
  o.cos_theta_bins = 40;  // the lobe along the ridges is a few degrees wide
  o.phi_bins = 80;
  o.test_count = test_count;
  SampledWavelengths w = wavelengths_from(450);
  return test::chi2_test(
      [&](Vec2 u, float u1) -> std::optional<Vec3> {
        const auto s = sampler.sample(kSi, wi, u1, u, w);
        if (!s) return std::nullopt;
        return s->wo;
      },
      [&](Vec3 wo) { return double(density.pdf(kSi, wi, wo, w)); }, 200000, o);
}

TEST(MorphoSampling, ChiSquareAgainstPdf) {
  MorphoParameters wide;
  wide.alpha_along = 0.2f;
  wide.alpha_across = 0.6f;
  wide.pigment_reflectance = make_uniform_spectrum(0.3f);
  const auto defaults = morpho(), wider = morpho(wide);
  const std::vector<std::pair<double, double>> angles = {{0, 0}, {30, 20}, {60, 100}, {80, 250}};
  const int tests = int(2 * angles.size());
  for (const Bsdf* b : {defaults.get(), wider.get()}) {
    for (const auto& [theta, phi] : angles) {
      const auto r = chi2_of(*b, *b, direction_at(theta, phi), tests);
      std::printf("morpho chi2 %s theta_i=%g: X^2=%.1f dof=%d p=%.3g pdf integral=%.5f valid=%.5f\n",
                  b == defaults.get() ? "defaults" : "wide", theta, r.statistic, r.dof, r.p_value,
                  r.pdf_integral, r.valid_fraction);
      EXPECT_TRUE(r.passed) << "theta_i " << theta << "\n" << r.report;
    }
  }
}

// The control: samples of the default lobe tested against the pdf of a lobe 15% narrower across
// the ridges must fail, or the test above could not catch a wrong sampler.
TEST(MorphoSampling, ChiSquareRejectsAWrongPdf) {
  MorphoParameters narrower;
  narrower.alpha_across = 0.40f;
  const auto sampler = morpho(), wrong = morpho(narrower);
  const auto r = chi2_of(*sampler, *wrong, direction_at(30, 20), 1);
  std::printf("morpho chi2 control: X^2=%.1f dof=%d p=%.3g (%s)\n", r.statistic, r.dof, r.p_value,
              r.passed ? "passed" : "rejected");
  EXPECT_FALSE(r.passed);
}

// Every sample's weight is f·cosθo / pdf of its direction.
TEST(MorphoSampling, WeightIsEvalOverPdf) {
  const auto b = morpho();
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 wi = direction_at(85.0 * U(rng), 360.0 * U(rng));
    SampledWavelengths w = wavelengths_from(360 + 470 * U(rng));
    const auto s = b->sample(kSi, wi, U(rng), Vec2(U(rng), U(rng)), w);
    if (!s) continue;
    const SampledSpectrum f = b->eval(kSi, wi, s->wo, w);
    EXPECT_NEAR(s->pdf, b->pdf(kSi, wi, s->wo, w), 1e-4f * s->pdf);
    for (int c = 0; c < kNumWavelengths; ++c) {
      ASSERT_TRUE(std::isfinite(s->weight[c]));
      EXPECT_NEAR(s->weight[c], f[c] / s->pdf, 1e-4f * (f[c] / s->pdf) + 1e-7f);
    }
    ++checked;
  }
  EXPECT_GT(checked, 1500);
}

// ------------------------------------------------------------------------------- reciprocity

TEST(MorphoEval, Reciprocity) {
  const auto b = morpho();
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  int nonzero = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec3 a = direction_at(89.0 * U(rng), 360.0 * U(rng));
    // Half of the pairs near the mirror direction, where the lamellae lobe is large.
    const Vec3 c = i % 2 ? direction_at(89.0 * U(rng), 360.0 * U(rng))
                         : normalize(Vec3(-a.x + 0.1f * (U(rng) - 0.5f),
                                          -a.y + 0.3f * (U(rng) - 0.5f), a.z));
    if (!(c.z > 0)) continue;
    SampledWavelengths w = wavelengths_from(360 + 470 * U(rng));
    const SampledSpectrum f_ac = b->eval(kSi, a, c, w), f_ca = b->eval(kSi, c, a, w);
    for (int k = 0; k < kNumWavelengths; ++k) {
      // eval carries cosθo: f(a, c) = eval(a, c)/cos c must equal f(c, a) = eval(c, a)/cos a.
      const double x = f_ac[k] / c.z, y = f_ca[k] / a.z;
      EXPECT_NEAR(x, y, 2e-4 * std::max(x, y) + 1e-9) << "pair " << i;
      nonzero += x > 0;
    }
  }
  EXPECT_GT(nonzero, 10000);
}

TEST(MorphoEval, OneSided) {
  const auto b = morpho();
  SampledWavelengths w = wavelengths_from(470);
  const Vec3 up = direction_at(30, 0), down(-up.x, -up.y, -up.z);
  EXPECT_TRUE(b->eval(kSi, down, direction_at(30, 180), w).is_black());
  EXPECT_TRUE(b->eval(kSi, up, Vec3(up.x, up.y, -up.z), w).is_black());
  EXPECT_EQ(b->pdf(kSi, down, direction_at(30, 180), w), 0.0f);
  EXPECT_FALSE(b->sample(kSi, down, 0.5f, Vec2(0.3f, 0.3f), w));
}

// ------------------------------------------------------------------------------------ energy

// ∫ f cosθo dωo over the hemisphere by nested adaptive Simpson in (cosθo, φo): a quadrature
// independent of the BSDF's sampling routine. The narrow lobe is resolved by the adaptivity
// and by starting from many panels.
SampledSpectrum albedo(const Bsdf& b, Vec3 wi, double lambda_nm) {
  SampledSpectrum total;
  for (int k = 0; k < kNumWavelengths; ++k) {
    auto f = [&](double mu, double phi) {
      SampledWavelengths w = wavelengths_from(lambda_nm);
      const double s = std::sqrt(std::max(0.0, 1 - mu * mu));
      const Vec3 wo(float(s * std::cos(phi)), float(s * std::sin(phi)), float(mu));
      return double(b.eval(kSi, wi, wo, w)[k]);
    };
    auto over_phi = [&](double mu) {
      return test::adaptive_simpson([&](double phi) { return f(mu, phi); }, 0.0, 2 * kPiD, 2e-5,
                                    12, 64);
    };
    total[k] = float(test::adaptive_simpson(over_phi, 0.0, 1.0, 1e-4, 12, 64));
  }
  return total;
}

TEST(MorphoEnergy, AlbedoAtMostOne) {
  MorphoParameters lossless_white;  // the hardest case: nothing absorbed, a white pigment
  lossless_white.cuticle_k = 0.0f;
  lossless_white.pigment_reflectance = make_uniform_spectrum(1.0f);
  MorphoParameters wide = lossless_white;
  wide.alpha_along = 0.5f;
  wide.alpha_across = 1.0f;
  const auto defaults = morpho(), lossless = morpho(lossless_white), rough = morpho(wide);
  for (const Bsdf* b : {defaults.get(), lossless.get(), rough.get()}) {
    const char* name = b == defaults.get()   ? "defaults"
                       : b == lossless.get() ? "k=0,white"
                                             : "k=0,white,wide";
    for (double theta : {0.0, 30.0, 60.0, 80.0}) {
      for (double lambda : {380.0, 430.0, 470.0}) {  // with its rotations: 12 wavelengths
        const Vec3 wi = direction_at(theta, 37);
        const SampledSpectrum a = albedo(*b, wi, lambda);
        SampledWavelengths w = wavelengths_from(lambda);
        // The mean sample weight estimates the same integral: agreement shows that the
        // quadrature resolved the narrow lobe (and that the weights are right).
        SampledSpectrum mc;
        std::mt19937 rng(int(theta * 7 + lambda));
        std::uniform_real_distribution<float> U(0.0f, 1.0f);
        const int n = 20000;
        for (int i = 0; i < n; ++i)
          if (const auto s = b->sample(kSi, wi, U(rng), Vec2(U(rng), U(rng)), w))
            mc += s->weight * (1.0f / n);
        std::printf("morpho albedo %-15s theta_i=%2.0f:", name, theta);
        for (int k = 0; k < kNumWavelengths; ++k) {
          std::printf(" %.0fnm %.4f (MC %.4f)", w.lambda_nm(k), a[k], mc[k]);
          EXPECT_LE(a[k], 1.0f + 2e-3f) << name << " theta " << theta << " lambda " << w.lambda_nm(k);
          EXPECT_NEAR(a[k], mc[k], 0.02f) << name << " theta " << theta << " lambda " << w.lambda_nm(k);
          EXPECT_GE(a[k], 0.0f);
        }
        std::printf("\n");
      }
    }
  }
}

// ----------------------------------------------------------------------------------- physics

// The wavelength (1 nm steps) where the BSDF is largest in the mirror configuration at incidence
// theta: there h = n and the spread, masking and cosine factors do not depend on λ.
double specular_peak_nm(const Bsdf& b, double theta, double phi = 0) {
  const Vec3 wi = direction_at(theta, phi), wo = direction_at(theta, phi + 180);
  double best = 0, best_lambda = 0;
  for (int l = 360; l < 830; ++l) {  // 830 would wrap to 360
    SampledWavelengths w = wavelengths_from(l);
    EXPECT_NEAR(w.lambda_nm(0), l, 1e-3);
    const double v = b.eval(kSi, wi, wo, w)[0];
    if (v > best) best = v, best_lambda = l;
  }
  return best_lambda;
}

TEST(MorphoPhysics, BluePeakShiftsToShorterWavelengthsWithAngle) {
  const auto b = morpho();
  double previous = 1e9;
  for (double theta : {0.0, 15.0, 30.0, 45.0}) {
    const double peak = specular_peak_nm(*b, theta);
    std::printf("morpho specular peak at theta=%2.0f deg: %.0f nm\n", theta, peak);
    if (theta == 0) {
      EXPECT_GE(peak, 430);
      EXPECT_LE(peak, 500);
    } else {
      EXPECT_LT(peak, previous) << "theta " << theta;
    }
    previous = peak;
  }
  // The ridge direction does not change the spectrum at the mirror configuration.
  EXPECT_EQ(specular_peak_nm(*b, 30, 0), specular_peak_nm(*b, 30, 90));
}

// In the mirror configuration h = n, so eq. (1) of the header is R_ml(λ, cosθ) · D(n) · G₂ / (4 cosθ)
// with D(n) = 1/(π α_along α_across) and G₂ = 1/(1 + 2Λ), Λ(a) = (erf a − 1)/2 + e^{−a²}/(2a√π),
// a = cotθ / α(φ) (Walter et al. 2007). The test takes R_ml from a direct double-precision
// transfer-matrix call: this bounds the error of the BSDF's tabulated stack.
TEST(MorphoPhysics, MirrorValueIsTransferMatrixTimesSpread) {
  MorphoParameters p;
  p.pigment_reflectance = make_uniform_spectrum(0.0f);
  const auto b = morpho(p);
  std::vector<OpticalLayer<double>> layers;
  for (int i = 0; i < p.lamellae; ++i) {
    if (i > 0) layers.push_back({{1.0, 0.0}, 120.0});
    layers.push_back({{1.56, 0.06}, 80.0});
  }
  double worst = 0;
  for (double theta : {0.0, 10.0, 33.0, 50.0, 71.0, 85.0}) {
    for (double phi : {0.0, 40.0, 90.0}) {
      const Vec3 wi = direction_at(theta, phi), wo = direction_at(theta, phi + 180);
      const double t = theta * kPiD / 180, f = phi * kPiD / 180;
      const double alpha = std::sqrt(std::pow(std::cos(f) * p.alpha_along, 2) +
                                     std::pow(std::sin(f) * p.alpha_across, 2));
      double lambda_smith = 0;
      if (theta > 0) {
        const double a = 1 / (std::tan(t) * alpha);
        lambda_smith = (std::erf(a) - 1) / 2 + std::exp(-a * a) / (2 * a * std::sqrt(kPiD));
      }
      const double spread = 1 / (kPiD * p.alpha_along * p.alpha_across) / (1 + 2 * lambda_smith) /
                            (4 * std::cos(t));
      for (double l0 = 361.3; l0 < 478; l0 += 9.7) {
        SampledWavelengths w = wavelengths_from(l0);
        const SampledSpectrum e = b->eval(kSi, wi, wo, w);
        for (int k = 0; k < kNumWavelengths; ++k) {
          const double R = multilayer(std::cos(t), 1.0, layers.data(), layers.size(), {1.0, 0.0},
                                      double(w.lambda_nm(k))).R();
          worst = std::max(worst, std::fabs(e[k] / spread - R));
          ASSERT_NEAR(e[k] / spread, R, 3e-3) << "theta " << theta << " phi " << phi << " lambda "
                                              << w.lambda_nm(k);
        }
      }
    }
  }
  std::printf("morpho mirror value vs direct transfer matrix x spread: max |dR| = %.2e\n", worst);
}

// For a lossless stack the first-order peak is the Bragg condition of one period,
// λ = 2 (d_c √(n_c² − sin²θ) + d_a cosθ) (Born & Wolf §1.6.5, the periodic stratified medium):
// a closed form independent of the transfer-matrix code.
TEST(MorphoPhysics, LosslessPeakFollowsBraggCondition) {
  MorphoParameters p;
  p.cuticle_k = 0.0f;
  p.lamellae = 10;  // a longer stack sharpens the band around the Bragg wavelength
  const auto b = morpho(p);
  for (double theta : {0.0, 20.0, 40.0}) {
    const double s = std::sin(theta * kPiD / 180), c = std::cos(theta * kPiD / 180);
    const double bragg = 2 * (80 * std::sqrt(1.56 * 1.56 - s * s) + 120 * c);
    const double peak = specular_peak_nm(*b, theta);
    std::printf("morpho lossless peak theta=%2.0f: TMM %.0f nm, Bragg %.1f nm\n", theta, peak, bragg);
    EXPECT_NEAR(peak, bragg, 10.0) << "theta " << theta;
  }
}

// The lamellae lobe is wide across the ridges (y) and narrow along them (x), as measured for
// Morpho scales (Vukusic et al. 1999): 20° off the mirror direction across the ridges the BSDF
// keeps a good fraction of its peak, along them almost nothing.
TEST(MorphoPhysics, SpreadIsWideAcrossAndNarrowAlongTheRidges) {
  const auto b = morpho();
  SampledWavelengths w = wavelengths_from(460);
  const Vec3 wi(0, 0, 1);
  const float peak = b->eval(kSi, wi, wi, w)[0];
  const float along = b->eval(kSi, wi, direction_at(20, 0), w)[0] / direction_at(20, 0).z;
  const float across = b->eval(kSi, wi, direction_at(20, 90), w)[0] / direction_at(20, 90).z;
  std::printf("morpho f at 20 deg off mirror / peak: along %.3g, across %.3g\n", along / peak,
              across / peak);
  EXPECT_GT(across / peak, 0.3f);
  EXPECT_LT(along / peak, 0.02f);
}

// ---------------------------------------------------------------------- mesh tangent frame

// The shading frame of a mesh with uvs follows ∂p/∂u, which the test derives by hand for a
// triangle whose uvs run along a rotated axis.
TEST(MeshTangentFrame, FollowsDpDu) {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  // u increases along (1, 1)/√2 in the plane: u = (x + y)/√2·k, v = (y − x).
  const auto uv = [](Vec3 p) { return Vec2(0.7f * (p.x + p.y), p.y - p.x); };
  for (const Vec3& p : m.positions) m.uvs.push_back(uv(p));
  m.indices = {0, 1, 2};
  // ∂p/∂u at constant v is along (1, 1, 0).
  const auto shape = make_mesh_shape(m, false, false, "test");
  SurfaceInteraction si;
  shape->complete_hit(Ray{}, 1.0f, 0, Vec2(0.2f, 0.3f), si);
  const float r = 1 / std::sqrt(2.0f);
  EXPECT_NEAR(si.shading.s.x, r, 1e-5);
  EXPECT_NEAR(si.shading.s.y, r, 1e-5);
  EXPECT_NEAR(si.shading.s.z, 0, 1e-6);
  EXPECT_NEAR(si.shading.n.z, 1, 1e-6);
  const Vec3 t = si.shading.t;
  EXPECT_NEAR(t.x, -r, 1e-5);  // n × s
  EXPECT_NEAR(t.y, r, 1e-5);
  // Degenerate uvs (all equal) fall back to a frame around the normal.
  TriangleMesh flat = m;
  flat.uvs.assign(3, Vec2(0.5f, 0.5f));
  const auto shape2 = make_mesh_shape(flat, false, false, "flat");
  SurfaceInteraction si2;
  shape2->complete_hit(Ray{}, 1.0f, 0, Vec2(0.2f, 0.3f), si2);
  EXPECT_NEAR(dot(si2.shading.s, si2.shading.n), 0, 1e-6);
  EXPECT_NEAR(norm(si2.shading.s), 1, 1e-6);
}

// A rendered rectangle whose uv axis is turned by 90° (to_world rotation about its normal) must
// look different under a grazing light from one side: the anisotropic lobe turns with it.
TEST(MeshTangentFrame, MorphoLobeTurnsWithTheUvAxis) {
  const auto render = [](const std::string& angle) {
    const std::string xml = R"(<scene version="3.0.0">
      <integrator type="path"><integer name="max_depth" value="2"/></integrator>
      )" + test::sensor_16px("20", "0, 0, 5", "0, 0, 0") + R"(
      <emitter type="point"><point name="position" value="0, 4.2, 5"/>
        <spectrum name="intensity" value="40"/></emitter>
      <shape type="rectangle"><transform name="to_world"><rotate z="1" angle=")" + angle + R"("/></transform>
        <bsdf type="morpho"/></shape>
    </scene>)";
    const RenderResult r = test::render_xml(xml);
    EXPECT_EQ(r.stats.invalid_samples, 0);
    return test::mean_channel(r.image, 2);
  };
  // Light 40° off the camera in y, so that no point in view is in the mirror configuration: the
  // lamellae must tilt by ~20° in y to send it to the camera. With the ridges along x (0°) the
  // lobe is wide in y and they do; turned by 90° the ridges run along y, the lobe is narrow
  // there, and only the dark pigment is left.
  const double ridges_x = render("0"), ridges_y = render("90");
  std::printf("morpho rectangle blue: ridges along x %.4g, along y %.4g\n", ridges_x, ridges_y);
  EXPECT_GT(ridges_x, 5 * ridges_y);
}

// ------------------------------------------------------------------------------------ errors

std::string bsdf_error(const std::string& inner) {
  return test::build_error(R"(<scene version="3.0.0">
  <shape type="sphere">
    <bsdf type="morpho">
      )" + inner + R"(
    </bsdf>
  </shape>
  )" + test::sensor_16px("20", "0, 0, 5", "0, 0, 0") + R"(
</scene>)");
}

TEST(MorphoScene, BadInputsNameFileLineAndParameter) {
  struct Case {
    const char* xml;
    const char* parameter;
  };
  for (const Case& c : {Case{R"(<integer name="lamellae" value="0"/>)", "lamellae"},
                        Case{R"(<integer name="lamellae" value="100000"/>)", "lamellae"},
                        Case{R"(<float name="alpha_along" value="-0.1"/>)", "alpha_along"},
                        Case{R"(<float name="alpha_across" value="nan"/>)", "alpha_across"},
                        Case{R"(<float name="cuticle_k" value="-0.01"/>)", "cuticle_k"},
                        Case{R"(<float name="cuticle_ior" value="0"/>)", "cuticle_ior"},
                        Case{R"(<float name="cuticle_thickness_nm" value="-5"/>)", "cuticle_thickness_nm"},
                        Case{R"(<float name="air_thickness_nm" value="1e9"/>)", "air_thickness_nm"},
                        Case{R"(<float name="pigment_reflectance" value="1.5"/>)", "pigment_reflectance"},
                        Case{R"(<string name="cuticle_ior" value="chitin"/>)", "cuticle_ior"},
                        Case{R"(<float name="thickness_nm" value="80"/>)", "thickness_nm"}}) {
    const std::string e = bsdf_error(c.xml);
    EXPECT_NE(e.find("bad.xml:4"), std::string::npos) << c.xml << " -> " << e;
    EXPECT_NE(e.find(c.parameter), std::string::npos) << c.xml << " -> " << e;
  }
}

TEST(MorphoScene, BuildsFromXmlWithEveryParameter) {
  const std::string e = bsdf_error(R"(<float name="cuticle_ior" value="1.55"/>
      <float name="cuticle_k" value="0.05"/><float name="cuticle_thickness_nm" value="70"/>
      <float name="air_thickness_nm" value="130"/><integer name="lamellae" value="8"/>
      <float name="alpha_along" value="0.1"/><float name="alpha_across" value="0.6"/>
      <rgb name="pigment_reflectance" value="0.05, 0.035, 0.02"/>)");
  EXPECT_EQ(e, "(no error)");
}

// scenes/morpho.xml at a thumbnail size: finite everywhere, and blue; with wider air gaps the
// Bragg peak moves to longer wavelengths (eq. 3 of the header: 2·(1.56·80 + 150) = 550 nm at
// normal incidence, without absorption, instead of 490 nm) and green gains on blue.
TEST(MorphoScene, ShowcaseSceneIsBlueAndGreenerWithWiderGaps) {
  const auto render_scene = [](const std::string& air_nm) {
    const SceneDescription d = load_scene_description(
        std::string(SPECTRA_SCENES_DIR) + "/morpho.xml",
        {{"spp", "8"}, {"resolution_x", "48"}, {"resolution_y", "32"}, {"air_thickness_nm", air_nm}});
    const RenderResult r = render(*build_scene(d), RenderSettings{});
    EXPECT_EQ(r.stats.invalid_samples, 0);
    return Vec3(float(test::mean_channel(r.image, 0)), float(test::mean_channel(r.image, 1)),
                float(test::mean_channel(r.image, 2)));
  };
  const Vec3 blue = render_scene("120"), green = render_scene("150");
  std::printf("morpho.xml mean rgb: air 120 nm (%.4f, %.4f, %.4f), air 150 nm (%.4f, %.4f, %.4f)\n",
              blue.x, blue.y, blue.z, green.x, green.y, green.z);
  EXPECT_GT(blue.z, 1.5f * blue.y);
  EXPECT_GT(blue.z, 3.0f * blue.x);
  EXPECT_GT(green.y / green.z, 1.5f * (blue.y / blue.z));
}

TEST(MorphoFactory, BadParametersThrowInvalidArgument) {
  MorphoParameters p;
  p.lamellae = 0;
  EXPECT_THROW(make_morpho_bsdf(p), std::invalid_argument);
  p = {};
  p.alpha_across = 0;
  EXPECT_THROW(make_morpho_bsdf(p), std::invalid_argument);
  p = {};
  p.pigment_reflectance = make_uniform_spectrum(2.0f);
  EXPECT_THROW(make_morpho_bsdf(p), std::invalid_argument);
}

}  // namespace
}  // namespace spectra
