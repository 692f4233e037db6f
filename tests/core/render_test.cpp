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

// A directional light of irradiance E arriving at angle θ from a diffuse plane's normal: the
// plane's radiance is ρ/π · E cos θ everywhere (Lambert), for both integrators; from below the
// one-sided plane it is black.
TEST(DirectionalLight, LambertOverDiffusePlane) {
  const auto plane_under = [](const std::string& integrator, const std::string& direction) {
    return test::render_xml(R"(<scene version="3.0.0">
      <integrator type=")" + integrator + R"("/>
      )" + test::sensor_16px("1", "0, 0, 3", "0, 0, 0") + R"(
      <emitter type="directional"><vector name="direction" value=")" + direction + R"("/>
        <spectrum name="irradiance" type="d65"><float name="scale" value="3"/></spectrum></emitter>
      <shape type="rectangle"><transform name="to_world"><scale value="10"/></transform>
        <bsdf type="diffuse"><float name="reflectance" value="0.5"/></bsdf></shape>
    </scene>)");
  };
  for (const std::string integrator : {"direct", "path"}) {
    // Straight down, then 60° from the normal (the direction's length does not matter).
    for (const auto& [direction, cos_theta] : {std::pair<std::string, double>{"0, 0, -1", 1.0},
                                               std::pair<std::string, double>{"1.7320508, 0, -1", 0.5}}) {
      const RenderResult r = plane_under(integrator, direction);
      const double expected = 0.5 / M_PI * 3.0 * cos_theta;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(test::mean_channel(r.image, c), expected, 0.02 * expected)
            << integrator << " direction " << direction << " channel " << c;
      EXPECT_EQ(r.stats.invalid_samples, 0);
    }
    const RenderResult below = plane_under(integrator, "0, 0, 1");
    for (int c = 0; c < 3; ++c) EXPECT_EQ(test::mean_channel(below.image, c), 0.0) << integrator;
  }
  const std::string sensor = test::sensor_16px("1", "0, 0, 3", "0, 0, 0");
  const std::string both = test::build_error(R"(<scene version="3.0.0">)" + sensor + R"(
      <emitter type="directional"><vector name="direction" value="0,0,-1"/>
        <transform name="to_world"><rotate x="1" angle="30"/></transform></emitter></scene>)");
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
  const std::string zero = test::build_error(R"(<scene version="3.0.0">)" + sensor + R"(
      <emitter type="directional"><vector name="direction" value="0,0,0"/></emitter></scene>)");
  EXPECT_NE(zero.find("'direction'"), std::string::npos) << zero;
  EXPECT_NE(zero.find("nonzero"), std::string::npos) << zero;
}

// A spot light of intensity I at height h, shining down on a diffuse plane of albedo ρ, cutoff
// 20° and beam width 10°: at angle θ from the axis the plane's radiance is
// ρ/π · I · falloff(θ) · cos³θ / h² (inverse square at distance h/cos θ, Lambert's cos θ), with
// Mitsuba 3's falloff: 1 within the beam, (20° − θ)/(20° − 10°) between, 0 beyond the cutoff.
TEST(SpotLight, FalloffOverDiffusePlane) {
  const double h = 2.0;
  for (const auto& [theta_deg, falloff] : {std::pair<double, double>{0, 1.0}, {15, 0.5}, {25, 0.0}}) {
    const double theta = theta_deg * M_PI / 180.0, x = h * std::tan(theta);
    const std::string at = std::to_string(x) + ", 0, ";
    const RenderResult r = test::render_xml(R"(<scene version="3.0.0">
      )" + test::sensor_16px("1", at + "3", at + "0") + R"(
      <emitter type="spot"><float name="cutoff_angle" value="20"/><float name="beam_width" value="10"/>
        <transform name="to_world"><lookat origin="0, 0, 2" target="0, 0, 0" up="0, 1, 0"/></transform>
        <spectrum name="intensity" type="d65"><float name="scale" value="3"/></spectrum></emitter>
      <shape type="rectangle"><transform name="to_world"><scale value="10"/></transform>
        <bsdf type="diffuse"><float name="reflectance" value="0.5"/></bsdf></shape>
    </scene>)");
    const double expected = 0.5 / M_PI * 3.0 * falloff * std::pow(std::cos(theta), 3) / (h * h);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(test::mean_channel(r.image, c), expected, 0.02 * expected + 1e-9) << theta_deg << "° channel " << c;
  }
  const std::string e = test::build_error(R"(<scene version="3.0.0">)" + test::sensor_16px("1", "0,0,3", "0,0,0") +
                                          R"(<emitter type="spot"><float name="cutoff_angle" value="10"/>
      <float name="beam_width" value="15"/></emitter></scene>)");
  EXPECT_NE(e.find("'beam_width'"), std::string::npos) << e;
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
