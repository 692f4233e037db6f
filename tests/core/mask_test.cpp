// `mask` (Mitsuba 3's opacity mask) in closed form: over a diffuse reflector of albedo ρ with
// opacity a, eval is a·ρ·cos/π, a fraction 1 − a of the samples pass straight through with
// weight 1 and the rest reflect with weight ρ and pdf a·cos/π, so the reflected energy is a·ρ and
// the transmitted 1 − a. peer_image_test compares a masked plane with Mitsuba's image.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "bsdf_test_helpers.h"
#include "error_of.h"

namespace spectra {
namespace {

TEST(Mask, OpacitySplitsThePathsInClosedForm) {
  const float a = 0.3f, rho = 0.5f;
  const auto mask = test::build_bsdf(R"(<bsdf type="mask"><float name="opacity" value="0.3"/>
      <bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf></bsdf>)");
  const SurfaceInteraction si{};
  const Vec3 wi = test::direction_at(35.0), wo = test::direction_at(50.0, 120.0);
  SampledWavelengths w = SampledWavelengths::sample(0.45f);
  EXPECT_NEAR(mask->eval(si, wi, wo, w)[0], a * rho * std::cos(50 * M_PI / 180) / M_PI, 1e-6);
  EXPECT_NEAR(mask->pdf(si, wi, wo, w), a * std::cos(50 * M_PI / 180) / M_PI, 1e-6);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  const int n = 20000;
  int passed = 0;
  double reflected = 0;
  for (int i = 0; i < n; ++i) {
    const auto s = mask->sample(si, wi, u01(rng), Vec2(u01(rng), u01(rng)), w);
    ASSERT_TRUE(s);
    if (s->lobe == kBsdfDeltaTransmission) {
      ++passed;
      EXPECT_EQ(s->wo.x, -wi.x);
      EXPECT_EQ(s->wo.z, -wi.z);
      EXPECT_EQ(s->weight[0], 1.0f);
      EXPECT_NEAR(s->pdf, 1 - a, 1e-6);
    } else {
      EXPECT_NEAR(s->weight[0], rho, 1e-5);
      EXPECT_NEAR(s->pdf, mask->pdf(si, wi, s->wo, w), 1e-5);
      reflected += s->weight[0];
    }
  }
  EXPECT_NEAR(double(passed) / n, 1 - a, 4 * std::sqrt(a * (1 - a) / n));
  EXPECT_NEAR(reflected / n, a * rho, 4 * rho * std::sqrt(a * (1 - a) / n));
}

TEST(Mask, BadInputIsRefusedByName) {
  EXPECT_NE(test::error_of([] { test::build_bsdf(R"(<bsdf type="mask"><float name="opacity" value="1.2"/>
      <bsdf type="diffuse"/></bsdf>)"); }).find("parameter 'opacity'"),
            std::string::npos);
  EXPECT_NE(test::error_of([] { test::build_bsdf(R"(<bsdf type="mask"/>)"); }).find("needs exactly one nested bsdf"),
            std::string::npos);
}

}  // namespace
}  // namespace spectra
