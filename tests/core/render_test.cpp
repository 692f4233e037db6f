// Whole-renderer tests against closed forms: furnaces whose radiance is known exactly, and the
// bit-identity of images across thread counts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "render_helpers.h"

namespace spectra {
namespace {

// A camera inside a closed sphere whose inner wall both emits L_e (D65, unit luminance) and
// reflects diffusely with albedo ρ. Every path sees the same wall, so after k bounces the
// radiance is exactly L_e·Σ_{j<k} ρ^j, and L_e/(1−ρ) without a depth limit. This exercises
// emitter hits, next-event estimation, their MIS weights and Russian roulette together.
std::string emitting_sphere_room(double albedo, int max_depth, const std::string& integrator = "path") {
  return R"(<scene version="3.0.0">
    <integrator type=")" + integrator + R"(">)" +
         (integrator == "path" ? "<integer name=\"max_depth\" value=\"" + std::to_string(max_depth) + "\"/>" : "") +
         R"(</integrator>
    )" + test::sensor_16px("60", "0.2, 0.1, 0.3", "1, 0.5, 0") + R"(
    <shape type="sphere">
      <float name="radius" value="2"/>
      <boolean name="flip_normals" value="true"/>
      <bsdf type="diffuse"><float name="reflectance" value=")" + std::to_string(albedo) + R"("/></bsdf>
      <emitter type="area"><spectrum name="radiance" type="d65"/></emitter>
    </shape>
  </scene>)";
}

// What a camera sees of a constant emitter, as linear sRGB channel means.
Vec3 sky_seen(const std::string& emitter) {
  const RenderResult r = test::render_xml(R"(<scene version="3.0.0"><integrator type="path"/>)" +
                                          test::sensor_16px("60", "0, 0, 0", "0, 0, 1") + emitter + "</scene>");
  return {float(test::mean_channel(r.image, 0)), float(test::mean_channel(r.image, 1)), float(test::mean_channel(r.image, 2))};
}

TEST(EmitterSpectrum, FloatOrDefaultRadianceIsD65AsMitsuba) {
  // Mitsuba 3 reads an emitter's float (and its default) as D65 of that luminance, white in
  // sRGB, and a `spectrum` value as equal energy, pinkish in sRGB: Mitsuba 3.9.1
  // (llvm_ad_spectral, 256 spp) shows a constant sky of float 1 as (1.0001, 0.9997, 1.0027) and of
  // <spectrum value="1"/> as (1.2060, 0.9491, 0.9125).
  const Vec3 by_float = sky_seen(R"(<emitter type="constant"><float name="radiance" value="2"/></emitter>)");
  const Vec3 by_default = sky_seen(R"(<emitter type="constant"/>)");
  const Vec3 equal_energy = sky_seen(R"(<emitter type="constant"><spectrum name="radiance" value="1"/></emitter>)");
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(by_float[c], 2.0, 0.02) << c;
    EXPECT_NEAR(by_default[c], 1.0, 0.01) << c;
  }
  EXPECT_NEAR(equal_energy.x, 1.2060, 0.012);
  EXPECT_NEAR(equal_energy.y, 0.9491, 0.01);
  EXPECT_NEAR(equal_energy.z, 0.9125, 0.01);
}

TEST(Furnace, EmittingSphereRoomMatchesGeometricSeries) {
  const double rho = 0.5;
  for (int max_depth : {1, 2, 3, 5, 8}) {
    const RenderResult r = test::render_xml(emitting_sphere_room(rho, max_depth));
    double expected = 0;
    for (int j = 0; j < max_depth; ++j) expected += std::pow(rho, j);
    for (int c = 0; c < 3; ++c) {
      const double mean = test::mean_channel(r.image, c);
      // 16·16·64 samples with 4 wavelengths each; relative noise measured at ~3e-3.
      EXPECT_NEAR(mean, expected, 0.015 * expected) << "max_depth " << max_depth << " channel " << c;
    }
    EXPECT_EQ(r.stats.invalid_samples, 0);
  }
}

TEST(Furnace, UnlimitedDepthConvergesToClosedForm) {
  const double rho = 0.8;
  const RenderResult r = test::render_xml(emitting_sphere_room(rho, -1));
  const double expected = 1.0 / (1.0 - rho);  // 5
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(test::mean_channel(r.image, c), expected, 0.03 * expected);
}

TEST(Furnace, DirectIntegratorGivesEmissionPlusOneBounce) {
  const double rho = 0.5;
  const RenderResult r = test::render_xml(emitting_sphere_room(rho, 0, "direct"));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(test::mean_channel(r.image, c), 1.0 + rho, 0.015 * 1.5);
}

const char* kDiffuse = R"(<bsdf type="diffuse"><float name="reflectance" value="0.75"/></bsdf>)";

TEST(Furnace, ConvexDiffuseSphereUnderConstantSky) {
  const auto [centre, corners, invalid] = test::sphere_under_sky(kDiffuse, false);
  EXPECT_EQ(invalid, 0);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(centre[c], 0.75, 0.02) << "channel " << c;
    EXPECT_NEAR(corners[c], 1.0, 0.025) << "channel " << c;
  }
}

// Seen from its back, a one-sided diffuse surface is black, and `twosided` makes it the front.
TEST(Furnace, TwosidedMirrorsTheBackSide) {
  EXPECT_LT(test::sphere_under_sky(kDiffuse, true).centre.y, 1e-6f);
  const auto twosided = std::string("<bsdf type=\"twosided\">") + kDiffuse + "</bsdf>";
  const Vec3 centre = test::sphere_under_sky(twosided, true).centre;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], 0.75, 0.02) << "channel " << c;
}

// A point light of intensity I at height h over a diffuse plane of albedo ρ: the radiance of the
// plane right below it is ρ/π · I/h² (inverse-square law, Lambert), for both integrators.
TEST(PointLight, InverseSquareOverDiffusePlane) {
  for (const std::string integrator : {"direct", "path"}) {
    const std::string xml = R"(<scene version="3.0.0">
      <integrator type=")" + integrator + R"("/>
      )" + test::sensor_16px("1", "0, 0, 3", "0, 0, 0") + R"(
      <emitter type="point"><point name="position" x="0" y="0" z="2"/>
        <spectrum name="intensity" type="d65"><float name="scale" value="3"/></spectrum></emitter>
      <shape type="rectangle"><transform name="to_world"><scale value="10"/></transform>
        <bsdf type="diffuse"><float name="reflectance" value="0.5"/></bsdf></shape>
    </scene>)";
    const RenderResult r = test::render_xml(xml);
    const double expected = 0.5 / M_PI * 3.0 / (2.0 * 2.0);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(test::mean_channel(r.image, c), expected, 0.02 * expected) << integrator << " channel " << c;
    EXPECT_EQ(r.stats.invalid_samples, 0);
  }
}

TEST(Determinism, BitIdenticalForOneAndTwoThreads) {
  const std::string path = std::string(SPECTRA_SCENES_DIR) + "/cbox.xml";
  const SceneDescription desc = load_scene_description(path, {{"spp", "8"}});
  const auto scene = build_scene(desc);
  scene->film.width = 64;
  scene->film.height = 48;
  RenderSettings one, two;
  one.threads = 1;
  two.threads = 2;
  one.tile_size = two.tile_size = 16;
  const RenderResult a = render(*scene, one), b = render(*scene, two);
  ASSERT_EQ(a.image.pixels.size(), b.image.pixels.size());
  size_t differing = 0;
  for (size_t i = 0; i < a.image.pixels.size(); ++i)
    differing += std::memcmp(&a.image.pixels[i], &b.image.pixels[i], sizeof(float)) != 0;
  EXPECT_EQ(differing, 0u);
  // A different seed must change the image (the test above could not fail otherwise).
  RenderSettings seeded = two;
  seeded.seed = 1234;
  const RenderResult c = render(*scene, seeded);
  differing = 0;
  for (size_t i = 0; i < a.image.pixels.size(); ++i) differing += a.image.pixels[i] != c.image.pixels[i];
  EXPECT_GT(differing, a.image.pixels.size() / 2);
}

TEST(Cancellation, StopsBeforeAllTilesAndKeepsFinishedOnes) {
  const std::string path = std::string(SPECTRA_SCENES_DIR) + "/cbox.xml";
  const auto scene = build_scene(load_scene_description(path, {{"spp", "4"}}));
  CancelToken cancel;
  RenderSettings s;
  s.threads = 1;
  s.tile_size = 16;
  const RenderResult r = render(*scene, s, [&](int done, int) { if (done == 3) cancel.cancel(); }, &cancel);
  EXPECT_TRUE(r.stats.cancelled);
  EXPECT_EQ(r.stats.tiles_done, 3);
  EXPECT_LT(r.stats.tiles_done, r.stats.tiles_total);
}

}  // namespace
}  // namespace spectra
