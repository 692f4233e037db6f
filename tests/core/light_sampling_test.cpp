// Chi-square tests of sampling shapes by solid angle from a reference point (what next-event
// estimation does), against the density each shape reports for the direction. The density is
// looked up through a real ray cast, so sampling, pdf and intersection must all agree.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chi2.h"
#include "render_helpers.h"
#include "spectra/render/render_scene.h"
#include "spectra/shapes/primitives.h"

namespace spectra {
namespace {

constexpr int kSamples = 400000;
constexpr int kTests = 9;

// A shape's density jumps to zero at its silhouette, where adaptive quadrature would recurse to
// its limit in every direction it crosses; a shallower recursion bounds the ray casts while the
// per-bin error (~1e-5) stays far below a bin's expected count's noise.
test::Chi2Options options() {
  test::Chi2Options o;
  o.test_count = kTests;
  o.integration_eps = 1e-6;
  o.integration_max_depth = 6;
  o.integral_tolerance = 3e-3;
  return o;
}

test::ChiSquareResult chi2_for(std::shared_ptr<Shape> shape, Vec3 ref) {
  auto scene = std::make_shared<RenderScene>();
  const Shape* raw = shape.get();
  scene->add_shape(shape);
  scene->commit();
  return test::chi2_test(
      [&](Vec2 u, float) -> std::optional<Vec3> {
        auto s = raw->sample_direction(ref, u);
        if (!s || !(s->pdf > 0)) return std::nullopt;
        return normalize(s->p - ref);
      },
      [&](Vec3 w) -> double {
        Ray r;
        r.o = ref;
        r.d = w;
        const auto hit = scene->intersect(r);
        return hit ? raw->pdf_direction(ref, *hit) : 0.0;
      },
      kSamples, options());
}

void expect_pass(const char* what, const test::ChiSquareResult& r) {
  std::printf("%-40s p = %.4f, pdf integral %.5f\n", what, r.p_value, r.pdf_integral);
  EXPECT_TRUE(r.passed) << what << "\n" << r.report;
}

Transform cbox_light() {
  return Transform::translate(Vec3(0, 0.99f, 0)) * Transform::rotate(Vec3(1, 0, 0), 90) *
         Transform::scale(Vec3(0.235f, 0.19f, 1));
}

TEST(LightSampling, RectangleBySolidAngleFromTheFloor) {
  expect_pass("rectangle, below the centre",
              chi2_for(make_rectangle_shape(cbox_light(), false, "light"), Vec3(0.1f, 0.2f, 0.05f)));
}

TEST(LightSampling, RectangleBySolidAngleCloseAndOblique) {
  expect_pass("rectangle, close to its plane",
              chi2_for(make_rectangle_shape(cbox_light(), false, "light"), Vec3(0.6f, 0.9f, -0.3f)));
  const Transform big = Transform::rotate(Vec3(0.3f, 1, 0.2f), 35) * Transform::scale(Vec3(2, 0.5f, 1));
  expect_pass("rectangle, large and rotated", chi2_for(make_rectangle_shape(big, false, "r"), Vec3(0.4f, -0.2f, 0.3f)));
}

TEST(LightSampling, RectangleSolidAngleMatchesClosedForm) {
  // A square of half-side a seen from height h on its axis subtends Ω = 4·asin(a² / (a² + h²)).
  auto shape = make_rectangle_shape(Transform(), false, "unit");
  // (Heights where the light's solid angle is large enough for the spherical parameterisation.)
  for (float h : {0.1f, 0.5f, 1.0f}) {
    auto s = shape->sample_direction(Vec3(0, 0, h), Vec2(0.3f, 0.7f));
    ASSERT_TRUE(s);
    const double omega = 4.0 * std::asin(1.0 / (1.0 + double(h) * h));
    EXPECT_NEAR(1.0 / s->pdf, omega, 1e-5 * omega) << "h = " << h;
  }
}

TEST(LightSampling, SphereConeFromOutside) {
  expect_pass("sphere, from outside", chi2_for(make_sphere_shape(Vec3(0.2f, 0.1f, 1.5f), 0.7f, false), Vec3(0, 0, 0)));
}

// The exact solid angle (sr) of a sphere of radius r seen from distance d to its centre,
// 2π(1 − cos θmax), in double with 1 − cos θmax written as sin²θmax / (1 + cos θmax).
double sphere_solid_angle(double r, double d) {
  const double s2 = (r / d) * (r / d);
  return 2 * M_PI * s2 / (1 + std::sqrt(1 - s2));
}

TEST(LightSampling, DistantSmallSphereIsSampledByItsCone) {
  // 1 mm at 1 km, where cos θmax is 1 in float: the density is still 1/Ω, finite, and every
  // point drawn is on the side of the sphere that faces the reference.
  for (const float dist : {25.0f, 1000.0f}) {
    const float radius = dist == 25.0f ? 0.05f : 0.001f;
    auto sphere = make_sphere_shape(Vec3(0, 0, dist), radius, false);
    const double omega = sphere_solid_angle(radius, dist);
    for (float u : {0.0f, 0.1f, 0.5f, 0.9f, 0.99999994f}) {
      const auto s = sphere->sample_direction(Vec3(0, 0, 0), Vec2(u, 0.6f));
      ASSERT_TRUE(s);
      EXPECT_TRUE(std::isfinite(s->pdf)) << s->pdf;
      EXPECT_NEAR(s->pdf * omega, 1.0, 1e-4) << "r " << radius << " at " << dist;
      EXPECT_LT(dot(s->n, s->p), 0.0f) << "a point on the far side, u " << u;
    }
  }
}

TEST(LightSampling, SmallDistantSphereLightHasNoVarianceFromSampling) {
  // Veach's MIS scene: a light of radius 0.05 some 25 units away (r/d = 0.002). Next-event
  // estimation of its solid angle, 1/pdf for each visible point drawn and 0 for a point on its
  // back, is exact for every sample under cone sampling; area sampling, which draws half its
  // points on the back, has a relative deviation of at least 1.
  auto sphere = make_sphere_shape(Vec3(3, -4, 24.5f), 0.05f, false);
  const Vec3 ref(0.1f, 0.2f, 0.0f);
  const double omega = sphere_solid_angle(0.05, norm(Vec3(3, -4, 24.5f) - ref));
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto s = sphere->sample_direction(ref, Vec2(uniform(rng), uniform(rng)));
    const bool visible = s && s->pdf > 0 && dot(s->n, s->p - ref) < 0;
    const double estimate = visible ? 1.0 / s->pdf : 0.0;
    sum += estimate;
    sum2 += estimate * estimate;
  }
  const double mean = sum / n, deviation = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  std::printf("small distant sphere: mean %.6e sr (exact %.6e), relative deviation %.3g\n", mean, omega,
              deviation / mean);
  EXPECT_NEAR(mean / omega, 1.0, 1e-3);
  EXPECT_LT(deviation / mean, 1e-3);
}

TEST(LightSampling, SphereFromInside) {
  expect_pass("sphere, from inside", chi2_for(make_sphere_shape(Vec3(0.2f, 0.1f, 0.3f), 1.0f, false), Vec3(0, 0, 0)));
}

TEST(LightSampling, DiskByArea) {
  const Transform t = Transform::translate(Vec3(0, 0, 1)) * Transform::rotate(Vec3(1, 0, 0), 30) *
                      Transform::scale(Vec3(1.5f, 0.8f, 1));
  expect_pass("disk, elliptic", chi2_for(make_disk_shape(t, false), Vec3(0.1f, 0, 0)));
}

TEST(LightSampling, TriangleMeshByArea) {
  const Transform t = Transform::translate(Vec3(0, 0.3f, 1.2f)) * Transform::rotate(Vec3(1, 1, 0), 25) *
                      Transform::scale(Vec3(0.5f, 0.3f, 0.4f));
  // Area sampling also picks points on the far faces of the cube, so the density of a
  // direction is the sum over both faces the ray crosses.
  auto cube = make_mesh_shape(transform_mesh(make_cube_mesh(), t), false, false, "cube");
  const Shape* raw = cube.get();
  auto scene = std::make_shared<RenderScene>();
  scene->add_shape(std::move(cube));
  scene->commit();
  const Vec3 ref(0, 0, 0);
  const auto r = test::chi2_test(
      [&](Vec2 u, float) -> std::optional<Vec3> {
        auto s = raw->sample_direction(ref, u);
        if (!s) return std::nullopt;
        return normalize(s->p - ref);
      },
      [&](Vec3 w) -> double {
        double total = 0;
        Ray ray;
        ray.o = ref;
        ray.d = w;
        for (int i = 0; i < 2; ++i) {
          const auto hit = scene->intersect(ray);
          if (!hit) break;
          total += raw->pdf_direction(ref, *hit);
          ray.t_min = hit->t * 1.0001f;
        }
        return total;
      },
      kSamples, options());
  expect_pass("cube mesh, by area", r);
}


// A tilted light seen nearly edge-on: a disk light (radius 1, facing down and tilted 25° about z)
// 1 above a diffuse floor. A shadow ray aimed at a point on it from the floor point's offset
// origin must reach it; aimed from the floor point itself it passed the target by the offset and,
// at this grazing angle, crossed the disk 0.006 short of t_max (99.8% of them "occluded").
std::string tilted_disk_floor(int emitter_samples, int bsdf_samples, int spp) {
  return R"(<scene version="3.0.0"><integrator type="direct"><integer name="emitter_samples" value=")" +
         std::to_string(emitter_samples) + R"("/><integer name="bsdf_samples" value=")" + std::to_string(bsdf_samples) +
         R"("/></integrator>
      <sensor type="perspective"><float name="fov" value="60"/>
        <transform name="to_world"><lookat origin="0, 4, 0.01" target="0, 0, 0" up="0, 0, 1"/></transform>
        <sampler type="independent"><integer name="sample_count" value=")" + std::to_string(spp) + R"("/></sampler>
        <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/>
          <rfilter type="box"/></film></sensor>
      <shape type="disk"><transform name="to_world"><rotate x="1" angle="90"/><rotate z="1" angle="25"/>
          <translate y="1"/></transform>
        <emitter type="area"><spectrum name="radiance" value="0.5"/></emitter></shape>
      <shape type="rectangle"><transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="0.8"/></bsdf></shape></scene>)";
}

TEST(LightSampling, ShadowRaysReachALightSeenNearlyEdgeOn) {
  auto scene = build_scene(parse_scene_description(tilted_disk_floor(1, 0, 1), "inline.xml"));
  SurfaceInteraction floor;
  floor.p = Vec3(-2.0f, 0.0f, 0.5f);  // sees the disk's front 1.5° from its plane
  floor.n_geo = Vec3(0, 1, 0);
  floor.shading = Frame(floor.n_geo);
  const SampledWavelengths w = SampledWavelengths::sample(0.3f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  int drawn = 0, occluded = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto s = scene->emitters()[0]->sample(floor.p, Vec2(u01(rng), u01(rng)), w);
    if (!s) continue;
    ++drawn;
    if (scene->occluded(floor.spawn_to(s->p))) ++occluded;
  }
  EXPECT_GT(drawn, 1900);
  EXPECT_EQ(occluded, 0);
}

TEST(LightSampling, LightSamplesAgreeWithBsdfSamplesUnderATiltedLight) {
  // The far half of the floor sees the light at grazing angles; there light samples alone gave
  // 3.5% less than BSDF samples alone (and the particle tracer) before the shadow-ray fix.
  // Light samples are noisy there too (pdf ∝ 1/cos at the light): 8192 of each give about 1%.
  const RgbImage nee = test::render_xml(tilted_disk_floor(1, 0, 8192)).image;
  const RgbImage bsdf = test::render_xml(tilted_disk_floor(0, 1, 8192)).image;
  for (int qx = 0; qx < 2; ++qx) {
    double a = 0, b = 0;
    for (int y = 0; y < 16; ++y)
      for (int x = 8 * qx; x < 8 * qx + 8; ++x) {
        a += test::luminance_of(nee.at(x, y));
        b += test::luminance_of(bsdf.at(x, y));
      }
    EXPECT_NEAR(a / b, 1.0, 0.02) << "half " << qx;
  }
}

}  // namespace
}  // namespace spectra
