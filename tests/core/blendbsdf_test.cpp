// `blendbsdf` (Mitsuba 3's blend of two BSDFs): its value is (1 − w) f₀ + w f₁ in closed form for
// diffuse components, its sampler follows its pdf (chi-square, with a control blended at
// another weight that must fail), a mirror blended with a diffuse reflector keeps the energy of
// each, and a textured weight selects the components where it is 0 or 1.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bsdf_test_helpers.h"
#include "bsdf_chi2.h"
#include "error_of.h"
#include "render_helpers.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {
namespace {

using test::bsdf_node;
using test::direction_at;

std::shared_ptr<const Bsdf> build(const std::string& xml) { return test::build_bsdf(xml); }

std::string blend(float weight, const std::string& first, const std::string& second) {
  return R"(<bsdf type="blendbsdf"><float name="weight" value=")" + std::to_string(weight) + R"("/>)" + first + second +
         "</bsdf>";
}
std::string diffuse(float reflectance) {
  return R"(<bsdf type="diffuse"><spectrum name="reflectance" value=")" + std::to_string(reflectance) + R"("/></bsdf>)";
}
const std::string kRoughGold =
    R"(<bsdf type="roughconductor"><string name="material" value="Au"/><float name="alpha" value="0.2"/></bsdf>)";
const std::string kMirror = R"(<bsdf type="conductor"><string name="material" value="none"/></bsdf>)";

const SurfaceInteraction kSi{};

TEST(BlendBsdf, TwoDiffuseReflectorsBlendToTheirWeightedReflectance) {
  const auto b = build(blend(0.3f, diffuse(0.2f), diffuse(0.8f)));
  const double rho = 0.7 * 0.2 + 0.3 * 0.8;
  SampledWavelengths w = SampledWavelengths::sample(0.4f);
  const Vec3 wi = direction_at(30.0), wo = direction_at(60.0, 200.0);
  EXPECT_NEAR(b->eval(kSi, wi, wo, w)[0], rho * std::cos(M_PI / 3) / M_PI, 1e-6);
  EXPECT_NEAR(b->pdf(kSi, wi, wo, w), std::cos(M_PI / 3) / M_PI, 1e-6);
  // Both components sample the cosine lobe, so every sample weighs the blend's reflectance.
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  for (int i = 0; i < 1000; ++i) {
    const auto s = b->sample(kSi, wi, u01(rng), Vec2(u01(rng), u01(rng)), w);
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->weight[0], rho, 1e-5);
  }
}

TEST(BlendBsdf, SamplingFollowsThePdfAndAWrongBlendFails) {
  test::Chi2Options o;
  o.test_count = 4;
  o.cos_theta_bins = 100;
  o.phi_bins = 36;
  o.integration_eps = 1e-7;
  o.integration_max_depth = 10;
  const auto chi2 = [&](const Bsdf& sampler, const Bsdf& density, Vec3 wi) {
    return test::bsdf_chi2(sampler, density, wi, 300000, o);
  };
  const auto b = build(blend(0.4f, kRoughGold, diffuse(0.5f)));
  for (double theta : {10.0, 50.0, 80.0}) {
    const auto r = chi2(*b, *b, direction_at(theta));
    std::printf("blendbsdf theta_i %4.1f: p = %.3g, pdf integral %.4f\n", theta, r.p_value, r.pdf_integral);
    EXPECT_TRUE(r.passed) << "theta_i " << theta << "\n" << r.report;
  }
  // The control: the same components blended at 0.6 do not describe these samples.
  const auto other = build(blend(0.6f, kRoughGold, diffuse(0.5f)));
  EXPECT_FALSE(chi2(*b, *other, direction_at(50.0)).passed);
}

TEST(BlendBsdf, AMirrorAndADiffuseReflectorKeepTheirEnergy) {
  // Half a perfect mirror (delta, R = 1), half diffuse 0.6: albedo 0.5 + 0.3.
  const auto b = build(blend(0.5f, kMirror, diffuse(0.6f)));
  EXPECT_TRUE(b->flags() & kBsdfDeltaReflection);
  EXPECT_TRUE(b->flags() & kBsdfDiffuseReflection);
  const Vec3 wi = direction_at(40.0);
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  double sum = 0;
  int delta = 0;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    SampledWavelengths w = SampledWavelengths::sample(u01(rng));
    const auto s = b->sample(kSi, wi, u01(rng), Vec2(u01(rng), u01(rng)), w);
    ASSERT_TRUE(s);
    if (s->lobe & kBsdfDelta) {
      ++delta;
      EXPECT_FLOAT_EQ(s->pdf, 0.5f);
    }
    sum += s->weight[0];
  }
  EXPECT_NEAR(double(delta) / n, 0.5, 4 * std::sqrt(0.25 / n));
  // Weights are 1 (mirror) or exactly 0.6 (diffuse: the mirror adds nothing off its direction).
  EXPECT_NEAR(sum / n, 0.8, 4 * 0.2 / std::sqrt(double(n)));
}

// As a float, a checkerboard's color1 lies on the square at the uv origin (Mitsuba's eval_1,
// checkerboard.h).
TEST(BlendBsdf, ATexturedWeightPicksEachBsdfWhereItIsZeroOrOne) {
  const auto b = build(R"(<bsdf type="blendbsdf"><texture name="weight" type="checkerboard">
      <float name="color0" value="0"/><float name="color1" value="1"/></texture>)" +
                       diffuse(0.2f) + diffuse(0.9f) + "</bsdf>");
  SampledWavelengths w = SampledWavelengths::sample(0.5f);
  const Vec3 wi = direction_at(0.0), wo = direction_at(0.0);
  for (const auto& [uv, rho] : std::vector<std::pair<Vec2, double>>{
           {Vec2(0.25f, 0.25f), 0.9}, {Vec2(0.75f, 0.25f), 0.2}, {Vec2(0.25f, 0.75f), 0.2}, {Vec2(0.75f, 0.75f), 0.9}}) {
    SurfaceInteraction si;
    si.uv = uv;
    EXPECT_NEAR(b->eval(si, wi, wo, w)[0], rho / M_PI, 1e-6) << uv.x << ", " << uv.y;
  }
}

TEST(BlendBsdf, BadInputIsRefusedByName) {
  EXPECT_NE(test::error_of([] { build(R"(<bsdf type="blendbsdf"><float name="weight" value="0.5"/>)" + diffuse(0.5f) +
                                       "</bsdf>"); })
                .find("needs exactly two nested bsdfs, got 1"),
            std::string::npos);
  EXPECT_NE(test::error_of([] { build(blend(1.5f, diffuse(0.5f), diffuse(0.5f))); }).find("parameter 'weight'"),
            std::string::npos);
  EXPECT_NE(test::error_of([] { build(R"(<bsdf type="blendbsdf">)" + diffuse(0.5f) + diffuse(0.5f) + "</bsdf>"); })
                .find("parameter 'weight': is required"),
            std::string::npos);
}

}  // namespace
}  // namespace spectra
