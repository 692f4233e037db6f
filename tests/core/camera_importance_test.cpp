// The pinhole camera's importance We and its connection from a point (camera.h), against the
// camera's own ray generation, which is independent code: generate_ray from uniform film
// positions draws directions with density We (Veach 1997 §10.2; pbrt-v4 PerspectiveCamera::We),
// so a chi-square test of those rays against We checks the density's shape, its normalisation
// (∫ We dω = 1) and its support; connect() must land where generate_ray comes from and clip where
// generate_ray's rays are clipped. Cameras with a mirror (Mitsuba's scale x = −1) and a stretch in
// to_world change the directions' solid angle and are tested too, and so does a principal point
// offset, which moves the image off the axis (and We with it).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chi2.h"
#include "spectra/render/perspective_camera.h"

namespace spectra {
namespace {

struct CameraCase {
  const char* name;
  Transform to_world;
  float fov_degrees;
  int width, height;
  Vec2 principal_point_offset{0, 0};
};

std::vector<CameraCase> cases() {
  const Transform look = Transform::look_at(Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 0));
  return {{"square 90°", look, 90, 32, 32},
          {"wide 4:3 120°", look, 120, 64, 48},
          {"mirrored", look * Transform::scale(Vec3(-1, 1, 1)), 100, 40, 30},
          {"stretched", look * Transform::scale(Vec3(1, 2, 1)), 90, 32, 32},
          {"principal point offset", look, 70, 40, 30, Vec2(0.2f, -0.1f)}};
}

TEST(CameraImportance, RaysFromUniformFilmPositionsHaveDensityWe) {
  const std::vector<CameraCase> all = cases();
  for (const CameraCase& c : all) {
    const PerspectiveCamera camera(c.to_world, c.fov_degrees, FovAxis::X, c.width, c.height, 0.01f, 100.0f,
                                   c.principal_point_offset);
    test::Chi2Options options;
    // The camera looks down +z: fine bins in cos θ resolve the view's cone.
    options.cos_theta_bins = 80;
    options.phi_bins = 40;
    options.test_count = int(all.size());
    options.expected_integral = 1.0;
    options.integral_tolerance = 2e-3;
    const test::ChiSquareResult r = test::chi2_test(
        [&](Vec2 u, float) -> std::optional<Vec3> {
          return camera.generate_ray(Vec2(u.x * float(c.width), u.y * float(c.height))).d;
        },
        [&](Vec3 d) { return double(camera.importance(d)); }, 400000, options);
    EXPECT_TRUE(r.passed) << c.name << ": " << r.failure << "\n" << r.report;
  }
}

TEST(CameraImportance, ControlAWrongPowerOfCosineFailsTheTest) {
  // 1/(A cos⁴θ), pbrt's We per unit lens area taken for a density over directions, is not it.
  const CameraCase c = cases()[1];
  const PerspectiveCamera camera(c.to_world, c.fov_degrees, FovAxis::X, c.width, c.height, 0.01f, 100.0f,
                                   c.principal_point_offset);
  test::Chi2Options options;
  options.cos_theta_bins = 80;
  const test::ChiSquareResult r = test::chi2_test(
      [&](Vec2 u, float) -> std::optional<Vec3> {
        return camera.generate_ray(Vec2(u.x * float(c.width), u.y * float(c.height))).d;
      },
      [&](Vec3 d) { return double(camera.importance(d)) / std::fabs(d.z); }, 400000, options);
  EXPECT_FALSE(r.passed);
}

TEST(CameraConnect, LandsWhereGenerateRayComesFromAndCarriesWeOverDistanceSquared) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (const CameraCase& c : cases()) {
    const PerspectiveCamera camera(c.to_world, c.fov_degrees, FovAxis::X, c.width, c.height, 0.01f, 100.0f,
                                   c.principal_point_offset);
    for (int i = 0; i < 200; ++i) {
      const Vec2 film(u(rng) * float(c.width), u(rng) * float(c.height));
      const Ray ray = camera.generate_ray(film);
      const float t = 0.5f + 20.0f * u(rng);
      const Vec3 p = ray.o + ray.d * t;
      const std::optional<CameraConnection> k = camera.connect(p);
      ASSERT_TRUE(k) << c.name;
      EXPECT_NEAR(k->film_pos.x, film.x, 2e-3f * float(c.width)) << c.name;
      EXPECT_NEAR(k->film_pos.y, film.y, 2e-3f * float(c.height)) << c.name;
      EXPECT_NEAR(k->dist, t, 1e-4f * t) << c.name;
      EXPECT_NEAR(dot(k->wi, -ray.d), 1.0f, 1e-5f) << c.name;
      const float we = camera.importance(ray.d);
      EXPECT_NEAR(k->importance, we / (t * t), 1e-3f * we / (t * t)) << c.name;
    }
  }
}

TEST(CameraConnect, NothingBehindOutsideTheViewOrBeyondTheClipDistances) {
  const PerspectiveCamera camera(Transform::look_at(Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 1, 0)), 60, FovAxis::X, 16,
                                 16, 0.5f, 10.0f);
  EXPECT_FALSE(camera.connect(Vec3(0, 0, -1)));   // behind
  EXPECT_FALSE(camera.connect(Vec3(5, 0, 1)));    // outside the 60° view
  EXPECT_FALSE(camera.connect(Vec3(0, 0, 0.4f)));  // nearer than near_clip
  EXPECT_FALSE(camera.connect(Vec3(0, 0, 10.5f)));  // farther than far_clip
  EXPECT_TRUE(camera.connect(Vec3(0, 0, 5)));
  EXPECT_EQ(camera.importance(Vec3(0, 0, -1)), 0.0f);
  // On the axis of a square view of 60°, We = 1/A with A = 4 tan²30° = 4/3.
  EXPECT_NEAR(camera.importance(Vec3(0, 0, 1)), 0.75f, 1e-5f);
}

// Mitsuba 3's principal_point_offset_x/y in fractions of the film: film position x with offset o
// sees what x + o·width sees without it (perspective.cpp adds the offset to the sample position).
TEST(CameraPrincipalPoint, ShiftsTheFilmOverTheImagePlaneByFractionsOfItsSize) {
  const Transform look = Transform::look_at(Vec3(1, 2, 3), Vec3(0, 0, 0), Vec3(0, 1, 0));
  const PerspectiveCamera plain(look, 50, FovAxis::X, 40, 20, 0.01f, 100.0f);
  const PerspectiveCamera shifted(look, 50, FovAxis::X, 40, 20, 0.01f, 100.0f, Vec2(0.25f, -0.25f));
  for (const Vec2 film : {Vec2(0, 0), Vec2(10, 15), Vec2(13.5f, 19.0f)}) {
    const Ray a = shifted.generate_ray(film), b = plain.generate_ray(Vec2(film.x + 0.25f * 40, film.y - 0.25f * 20));
    EXPECT_NEAR(norm(a.d - b.d), 0.0f, 1e-6f);
    EXPECT_NEAR(norm(a.o - b.o), 0.0f, 1e-6f);
  }
  // The axis's direction now lands a quarter of the film's width left of the centre and a quarter
  // of its height below it.
  const Vec3 axis = normalize(Vec3(0, 0, 0) - Vec3(1, 2, 3));
  Vec2 at;
  ASSERT_GT(shifted.importance(axis, &at), 0.0f);
  EXPECT_NEAR(at.x, 20.0f - 10.0f, 1e-3f);
  EXPECT_NEAR(at.y, 10.0f + 5.0f, 1e-3f);
}

}  // namespace
}  // namespace spectra
