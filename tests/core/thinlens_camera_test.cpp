// The thin-lens camera (thinlens_camera.h) against closed forms and against the pinhole
// (perspective_camera.h, separate code): the focal plane is sharp (every lens point's ray of a
// film position meets the pinhole's ray there), rays leave the lens disk, a point off the focal
// plane spreads over the film by the thin lens's circle of confusion, the lens centre is the
// pinhole, and connect() (the particle tracer's importance) has the density of generate_ray's
// directions from its lens point (chi-square) and lands where they come from. Then the image:
// the particle tracer through the lens agrees with the path integrator through it, and the
// errors name file, line and parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "chi2.h"
#include "render_helpers.h"
#include "spectra/color/cie.h"
#include "spectra/render/perspective_camera.h"
#include "spectra/render/render_scene.h"
#include "spectra/render/thinlens_camera.h"

namespace spectra {
namespace {

const Vec3 kOrigin(1, 2, 3), kTarget(0, 0.5f, -1);
const Transform kLook = Transform::look_at(kOrigin, kTarget, Vec3(0, 1, 0));
constexpr float kFov = 50, kRadius = 0.3f, kFocus = 4.0f;
constexpr int kWidth = 40, kHeight = 30;

ThinLensCamera lens_camera(float radius = kRadius) {
  return ThinLensCamera(kLook, kFov, FovAxis::X, kWidth, kHeight, 0.01f, 1000.0f, radius, kFocus);
}

TEST(ThinLens, EveryLensPointsRayMeetsThePinholeRayOnTheFocalPlane) {
  const ThinLensCamera camera = lens_camera();
  const PerspectiveCamera pinhole(kLook, kFov, FovAxis::X, kWidth, kHeight, 0.01f, 1000.0f);
  const Vec3 forward = normalize(kTarget - kOrigin);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int i = 0; i < 200; ++i) {
    const Vec2 film(u(rng) * kWidth, u(rng) * kHeight);
    const Ray p = pinhole.generate_ray(film);
    const Vec3 sharp = p.o + p.d * (kFocus / dot(p.d, forward));  // on the plane at kFocus along the axis
    for (int k = 0; k < 4; ++k) {
      const Ray r = camera.generate_ray(film, Vec2(u(rng), u(rng)));
      EXPECT_NEAR(norm(r.d), 1.0f, 1e-5f);
      // The ray starts on the lens: within the radius of the centre, in the plane across the axis.
      EXPECT_LE(norm(r.o - kOrigin), kRadius * 1.0001f);
      EXPECT_NEAR(dot(r.o - kOrigin, forward), 0.0f, 1e-5f);
      const Vec3 met = r.o + r.d * (dot(sharp - r.o, forward) / dot(r.d, forward));
      EXPECT_LT(norm(met - sharp), 2e-5f * kFocus) << "film (" << film.x << ", " << film.y << ")";
    }
    // The lens centre is the pinhole.
    const Ray c = camera.generate_ray(film, Vec2(0.5f, 0.5f));
    EXPECT_LT(norm(c.d - p.d), 1e-5f);
  }
}

// A point on the axis at distance z images, through the lens point a, at a·(1/fd − 1/z) on the
// image plane z = 1 (similar triangles through the focal plane): the circle of confusion of
// radius r |1/fd − 1/z| there, converted to pixels by width / (2 tan(fov/2)).
TEST(ThinLens, APointOffTheFocalPlaneSpreadsByTheCircleOfConfusion) {
  const ThinLensCamera camera = lens_camera();
  const Vec3 forward = normalize(kTarget - kOrigin);
  const float pixels_per_unit = kWidth / (2 * std::tan(kFov * 3.14159265f / 360));
  for (const float z : {2.0f, 4.0f, 9.0f}) {
    const Vec3 p = kOrigin + forward * z;
    // u_lens (1, 0.5) is the lens's rim on camera +x (the concentric map's (1, 0)); camera +x is
    // the image's left, so beyond the focal plane (z > fd) the point's image moves left.
    const auto rim = camera.connect(p, Vec2(1.0f, 0.5f)), centre = camera.connect(p, Vec2(0.5f, 0.5f));
    ASSERT_TRUE(rim && centre);
    const float expected = kRadius * (1 / kFocus - 1 / z) * pixels_per_unit;
    EXPECT_NEAR(rim->film_pos.x - centre->film_pos.x, -expected, 1e-3f) << "z " << z;
    EXPECT_NEAR(rim->film_pos.y, centre->film_pos.y, 1e-3f);
    EXPECT_NEAR(norm(rim->p_camera - kOrigin), kRadius, 1e-5f);
  }
}

TEST(ThinLensConnect, LandsWhereGenerateRayComesFrom) {
  const ThinLensCamera camera = lens_camera();
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int i = 0; i < 300; ++i) {
    const Vec2 film(u(rng) * kWidth, u(rng) * kHeight), lens(u(rng), u(rng));
    const Ray ray = camera.generate_ray(film, lens);
    const float t = 0.5f + 20.0f * u(rng);
    const auto k = camera.connect(ray.o + ray.d * t, lens);
    ASSERT_TRUE(k);
    EXPECT_NEAR(k->film_pos.x, film.x, 2e-3f * kWidth);
    EXPECT_NEAR(k->film_pos.y, film.y, 2e-3f * kHeight);
    EXPECT_NEAR(k->dist, t, 1e-4f * t);
    EXPECT_NEAR(dot(k->wi, -ray.d), 1.0f, 1e-5f);
  }
}

// Given the lens point, connect()'s importance times dist² is the density over directions of the
// rays from uniform film positions through that point: a chi-square test of generate_ray's
// directions against it checks its shape, normalisation and support.
TEST(ThinLensConnect, ImportanceIsTheDensityOfTheRaysFromItsLensPoint) {
  const ThinLensCamera camera = lens_camera();
  for (const Vec2 lens : {Vec2(0.5f, 0.5f), Vec2(0.9f, 0.2f), Vec2(0.05f, 0.7f)}) {
    const Vec3 from = camera.generate_ray(Vec2(0, 0), lens).o;
    test::Chi2Options options;
    options.cos_theta_bins = 80;
    options.phi_bins = 40;
    options.test_count = 3;
    options.expected_integral = 1.0;
    options.integral_tolerance = 2e-3;
    const test::ChiSquareResult r = test::chi2_test(
        [&](Vec2 u, float) -> std::optional<Vec3> {
          return camera.generate_ray(Vec2(u.x * kWidth, u.y * kHeight), lens).d;
        },
        [&](Vec3 d) {
          const auto k = camera.connect(from + d, lens);
          return k ? double(k->importance) * k->dist * k->dist : 0.0;
        },
        400000, options);
    EXPECT_TRUE(r.passed) << r.failure << "\n" << r.report;
  }
}

// Control: the importance the pinhole at the lens centre gives the same directions (what a lens
// camera that ignored its lens point would use) fails for a lens point off the centre.
TEST(ThinLensConnect, ControlTheCentresImportanceFailsOffTheCentre) {
  const ThinLensCamera camera = lens_camera(1.5f);
  const Vec2 lens(0.95f, 0.5f);
  const Vec3 from = camera.generate_ray(Vec2(0, 0), lens).o;
  test::Chi2Options options;
  options.cos_theta_bins = 80;
  options.phi_bins = 40;
  const test::ChiSquareResult r = test::chi2_test(
      [&](Vec2 u, float) -> std::optional<Vec3> {
        return camera.generate_ray(Vec2(u.x * kWidth, u.y * kHeight), lens).d;
      },
      [&](Vec3 d) {
        const auto k = camera.connect(from + d, Vec2(0.5f, 0.5f));
        return k ? double(k->importance) * k->dist * k->dist : 0.0;
      },
      400000, options);
  EXPECT_FALSE(r.passed);
}

// A diffuse checkerboard floor and a sphere under a sky, out of focus: the particle tracer joins
// each vertex to a point of the lens, the path integrator traces from it; their images agree.
std::string defocused(const std::string& integrator, int spp) {
  return R"(<scene version="3.0.0"><integrator type=")" + integrator + R"("/>
    <sensor type="thinlens"><float name="fov" value="40"/>
      <float name="aperture_radius" value="0.4"/><float name="focus_distance" value="1.5"/>
      <transform name="to_world"><lookat origin="0, 1.5, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
      <sampler type="independent"><integer name="sample_count" value=")" + std::to_string(spp) + R"("/></sampler>
      <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/>
        <rfilter type="box"/></film></sensor>
    <emitter type="point"><point name="position" x="1" y="3" z="1"/><spectrum name="intensity" value="40"/></emitter>
    <shape type="rectangle"><transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
      <bsdf type="diffuse"><texture type="checkerboard" name="reflectance">
        <transform name="to_uv"><scale x="4" y="4"/></transform></texture></bsdf></shape>
    <shape type="sphere"><point name="center" x="0" y="0.5" z="0"/><float name="radius" value="0.5"/>
      <bsdf type="diffuse"><spectrum name="reflectance" value="0.6"/></bsdf></shape></scene>)";
}

using test::rel_mse;

// Two renders with seeds 1 and 2; relMSE(r1, r2) ≈ 2σ² is their noise.
struct TwoRenders {
  RgbImage first, second;
};
TwoRenders two_renders(const std::string& xml) {
  RenderSettings settings;
  settings.seed = 1;
  TwoRenders r{test::render_xml(xml, settings).image, {}};
  settings.seed = 2;
  r.second = test::render_xml(xml, settings).image;
  return r;
}

TEST(ThinLensImage, ParticleTracerAgreesWithPathThroughTheLens) {
  const TwoRenders path = two_renders(defocused("path", 1024)), particles = two_renders(defocused("ptracer", 2048));
  const double mean_path = cie::linear_srgb_to_xyz(path.first.mean()).y;
  const double mean_ptracer = cie::linear_srgb_to_xyz(particles.first.mean()).y;
  // relMSE(ptracer, path) of independent unbiased renders is σ²_ptracer + σ²_path, each σ² half
  // of its seed-to-seed relMSE.
  const double floor = 0.5 * (rel_mse(path.first, path.second) + rel_mse(particles.first, particles.second));
  const double error = rel_mse(particles.first, path.first);
  std::printf("defocused floor: mean Y path %.4f ptracer %.4f, relMSE %.2e, noise floor %.2e\n", mean_path,
              mean_ptracer, error, floor);
  EXPECT_NEAR(mean_ptracer / mean_path, 1.0, 0.02);
  EXPECT_LT(error, 1.5 * floor);
  // Control: the same particles seen through a pinhole (a sharp image) differ from path's
  // defocused one by far more than the noise.
  std::string sharp = defocused("ptracer", 2048);
  sharp.replace(sharp.find("value=\"0.4\""), 11, "value=\"0\"");
  const double sharp_error = rel_mse(test::render_xml(sharp).image, path.first);
  std::printf("  the same through a pinhole: relMSE %.2e\n", sharp_error);
  EXPECT_GT(sharp_error, 3 * floor);
}

TEST(ThinLensScene, BadParametersNameFileLineAndParameter) {
  const auto scene_with = [](const std::string& params) {
    return "<scene version=\"3.0.0\">\n<sensor type=\"thinlens\">" + params +
           "<film type=\"hdrfilm\"><integer name=\"width\" value=\"4\"/><integer name=\"height\" value=\"4\"/></film>"
           "</sensor></scene>";
  };
  std::string e = test::build_error(scene_with(R"(<float name="aperture_radius" value="-0.1"/>)"));
  EXPECT_NE(e.find("bad.xml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("aperture_radius"), std::string::npos) << e;
  EXPECT_NE(e.find(">= 0"), std::string::npos) << e;
  e = test::build_error(scene_with(""));  // required, as in Mitsuba
  EXPECT_NE(e.find("aperture_radius"), std::string::npos) << e;
  e = test::build_error(scene_with(R"(<float name="aperture_radius" value="0.1"/><float name="focus_distance" value="0"/>)"));
  EXPECT_NE(e.find("focus_distance"), std::string::npos) << e;
  e = test::build_error(scene_with(
      R"(<float name="aperture_radius" value="0.1"/><transform name="to_world"><scale value="2"/></transform>)"));
  EXPECT_NE(e.find("to_world"), std::string::npos) << e;
  EXPECT_NE(e.find("scale"), std::string::npos) << e;
  // Mitsuba's thinlens has no principal point offset: an unused parameter is an error.
  e = test::build_error(scene_with(R"(<float name="aperture_radius" value="0.1"/><float name="principal_point_offset_x" value="0.1"/>)"));
  EXPECT_NE(e.find("principal_point_offset_x"), std::string::npos) << e;
}

}  // namespace
}  // namespace spectra
