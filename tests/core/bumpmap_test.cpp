// `bumpmap` against the closed form of a height ramp: on the rectangle [-1, 1]² (∂p/∂u = (2, 0,
// 0), ∂p/∂v = (0, 2, 0)), a height rising by 1 over half of u (a 2 × 1 raw bitmap of 0 and 1,
// bilinear, so ∂h/∂u = 2 between the texel centres) times `scale` s tilts the normal to
// (−s, 0, 1)/√(1 + s²). A diffuse BSDF under it then gives ρ/π · max(0, n'·ωo), and nothing for a
// direction below the true surface. Sampling and evaluation agree (weight = eval / pdf), and a
// shape without uv derivatives is refused. peer_image_test compares a bumped scene with Mitsuba.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "error_of.h"
#include "png_bytes.h"
#include "render_helpers.h"
#include "temp_folder.h"

namespace spectra {
namespace {

const std::string& folder() { return test::binary_temp_folder("spectra_bumpmap_test"); }

std::string ramp_scene(float scale, const std::string& shape = "rectangle") {
  test::write_bytes(folder() + "/ramp.png", test::encode_png(2, 1, 1, 8, {0, 255}));
  return R"(<scene version="3.0.0"><sensor type="perspective"/><shape type=")" + shape + R"(">
      <bsdf type="bumpmap"><float name="scale" value=")" + std::to_string(scale) + R"("/>
      <texture name="height" type="bitmap"><string name="filename" value="ramp.png"/><boolean name="raw" value="true"/>
        <string name="wrap_mode" value="clamp"/></texture>
      <bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf></bsdf></shape></scene>)";
}

TEST(BumpMap, ARampTiltsTheNormalByItsSlope) {
  const float s = 0.5f;
  const auto scene = build_scene(parse_scene_description(ramp_scene(s), folder() + "/scene.xml"));
  // u = 0.5 at x = 0: between the texel centres (u = 0.25 and 0.75).
  const auto hit = scene->intersect(Ray{Vec3(0.1f, 0.3f, 2), Vec3(0, 0, -1)});
  ASSERT_TRUE(hit);
  const Vec3 tilted = normalize(Vec3(-s, 0, 1));
  const Bsdf& bsdf = *hit->shape->bsdf;
  const Vec3 wi = hit->shading.to_local(Vec3(0, 0, 1));
  for (const Vec3 world : {normalize(Vec3(-0.6f, 0, 0.8f)), normalize(Vec3(0.6f, 0, 0.8f)), normalize(Vec3(0.3f, 0.5f, 0.4f))}) {
    SampledWavelengths w = SampledWavelengths::sample(0.5f);
    const float f = bsdf.eval(*hit, wi, hit->shading.to_local(world), w)[0];
    EXPECT_NEAR(f, 0.5 / M_PI * std::max(0.0f, dot(tilted, world)), 1e-5) << world.x << ", " << world.z;
  }
  // Just above the true surface but behind the tilted one: nothing.
  SampledWavelengths w = SampledWavelengths::sample(0.5f);
  const Vec3 grazing = normalize(Vec3(1, 0, 0.2f));  // n'·ω < 0 < n·ω
  EXPECT_EQ(bsdf.eval(*hit, wi, hit->shading.to_local(grazing), w)[0], 0.0f);
  // Without a scale the surface is flat.
  const auto flat = build_scene(parse_scene_description(ramp_scene(0), folder() + "/scene.xml"));
  const auto flat_hit = flat->intersect(Ray{Vec3(0.1f, 0.3f, 2), Vec3(0, 0, -1)});
  ASSERT_TRUE(flat_hit);
  const Vec3 world = normalize(Vec3(-0.6f, 0, 0.8f));
  EXPECT_NEAR(flat_hit->shape->bsdf->eval(*flat_hit, wi, flat_hit->shading.to_local(world), w)[0], 0.5 / M_PI * 0.8,
              1e-5);
}

TEST(BumpMap, SamplesWeighWhatEvalAndPdfSay) {
  const auto scene = build_scene(parse_scene_description(ramp_scene(0.8f), folder() + "/scene.xml"));
  const auto hit = scene->intersect(Ray{Vec3(-0.2f, 0.1f, 2), Vec3(0, 0, -1)});
  ASSERT_TRUE(hit);
  const Bsdf& bsdf = *hit->shape->bsdf;
  const Vec3 wi = hit->shading.to_local(normalize(Vec3(0.2f, 0.1f, 1)));
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  int kept = 0;
  for (int i = 0; i < 2000; ++i) {
    SampledWavelengths w = SampledWavelengths::sample(0.4f);
    const auto s = bsdf.sample(*hit, wi, u01(rng), Vec2(u01(rng), u01(rng)), w);
    if (!s) continue;
    ++kept;
    EXPECT_GT(cos_theta(s->wo), 0.0f);
    const float pdf = bsdf.pdf(*hit, wi, s->wo, w);
    EXPECT_NEAR(s->pdf, pdf, 1e-4f * pdf);
    EXPECT_NEAR(s->weight[0], bsdf.eval(*hit, wi, s->wo, w)[0] / pdf, 1e-4);
  }
  // The cosine lobe about n', tilted by α = atan(0.8) from n, lies below the true surface over
  // the part of its projected disk beyond the chord at cos α: a fraction (1 − cos α)/2, which
  // the sampler drops.
  const double dropped = (1 - std::cos(std::atan(0.8))) / 2;
  EXPECT_NEAR(kept / 2000.0, 1 - dropped, 4 * std::sqrt(dropped * (1 - dropped) / 2000));
}

TEST(BumpMap, AShapeWithoutUvDerivativesIsRefused) {
  const std::string m = test::error_of([] { build_scene(parse_scene_description(ramp_scene(0.5f, "disk"), folder() + "/scene.xml")); });
  EXPECT_NE(m.find("bumpmap' needs the surface's uv derivatives"), std::string::npos) << m;
}

}  // namespace
}  // namespace spectra
