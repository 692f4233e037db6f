// The `cylinder` shape (core/src/shapes/cylinder.cpp) against closed forms: hits against an
// independent solve in world space (the distance to the axis from a cross product, in long
// double), the hit's position, normal and Mitsuba's uv = (φ/2π, z/length), the area 2π r L under
// scales, a chi-square test of its area sampling (uniform over (φ, z), with a control
// that must fail), Mitsuba's own values for a tilted one, and its errors, which name file, line
// and parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "chi2.h"
#include "render_helpers.h"
#include "spectra/render/render_scene.h"
#include "spectra/shapes/primitives.h"

namespace spectra {
namespace {

struct CylinderCase {
  const char* name;
  Vec3 p0, p1;
  float radius;
  Transform to_world;
  // The world-space cylinder the case makes: start, unit axis, radius and length.
  Vec3 base, axis;
  float world_radius, length;
};

std::vector<CylinderCase> cases() {
  const Transform moved = Transform::translate(Vec3(0.5f, -1, 2)) * Transform::rotate(Vec3(1, 1, 0), 35) *
                          Transform::scale(Vec3(1.5f, 1.5f, 1.5f));
  const Vec3 p0(0.2f, 0.1f, -0.3f), p1(-0.4f, 0.8f, 1.1f);
  const Vec3 base = moved.apply_point(p0), top = moved.apply_point(p1);
  const Transform stretched = Transform::rotate(Vec3(0.3f, 1, 0.2f), 70) * Transform::scale(Vec3(1.2f, 1.2f, 2.5f));
  return {{"unit", Vec3(0, 0, 0), Vec3(0, 0, 1), 1, Transform(), Vec3(0, 0, 0), Vec3(0, 0, 1), 1, 1},
          {"tilted and scaled", p0, p1, 0.35f, moved, base, normalize(top - base), 0.35f * 1.5f, norm(top - base)},
          {"stretched along its axis", Vec3(0, 0, 0), Vec3(0, 0, 1), 0.4f, stretched, Vec3(0, 0, 0),
           normalize(stretched.apply_vector(Vec3(0, 0, 1))), 0.4f * 1.2f, 2.5f}};
}

// The nearest hit in (t_min, t_max) on the tube between the end planes, solved from
// |(o + t d − base) × axis|² = r² in long double.
std::optional<double> reference_hit(const CylinderCase& c, const Ray& ray) {
  using LD = long double;
  const auto cross_ld = [](LD ax, LD ay, LD az, Vec3 b, LD out[3]) {
    out[0] = ay * b.z - az * b.y, out[1] = az * b.x - ax * b.z, out[2] = ax * b.y - ay * b.x;
  };
  LD w[3], v[3];
  cross_ld(LD(ray.o.x) - c.base.x, LD(ray.o.y) - c.base.y, LD(ray.o.z) - c.base.z, c.axis, w);
  cross_ld(ray.d.x, ray.d.y, ray.d.z, c.axis, v);
  const LD A = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const LD B = 2 * (w[0] * v[0] + w[1] * v[1] + w[2] * v[2]);
  const LD C = w[0] * w[0] + w[1] * w[1] + w[2] * w[2] - LD(c.world_radius) * c.world_radius;
  const LD disc = B * B - 4 * A * C;
  if (A == 0 || disc < 0) return std::nullopt;
  for (const LD t : {(-B - std::sqrt(disc)) / (2 * A), (-B + std::sqrt(disc)) / (2 * A)}) {
    if (!(t > ray.t_min && t < ray.t_max)) continue;
    const LD along = (ray.o.x + t * ray.d.x - c.base.x) * c.axis.x + (ray.o.y + t * ray.d.y - c.base.y) * c.axis.y +
                     (ray.o.z + t * ray.d.z - c.base.z) * c.axis.z;
    if (along >= 0 && along <= c.length) return double(t);
  }
  return std::nullopt;
}

TEST(Cylinder, HitsMatchAnIndependentSolveWithPositionNormalAndUv) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (const CylinderCase& c : cases()) {
    for (const bool flip : {false, true}) {
      const auto shape = make_cylinder_shape(c.p0, c.p1, c.radius, flip, c.to_world);
      EXPECT_NEAR(shape->surface_area(), 2 * 3.14159265 * c.world_radius * c.length, 1e-4 * shape->surface_area());
      int hits = 0, inside = 0, disagreements = 0;
      for (int i = 0; i < 4000; ++i) {
        Ray ray;
        const Vec3 centre = c.base + c.axis * (0.5f * c.length);
        ray.o = centre + Vec3(u(rng), u(rng), u(rng)) * (i % 4 == 0 ? 0.5f * c.world_radius : 3.0f * c.length);
        ray.d = normalize(centre + Vec3(u(rng), u(rng), u(rng)) * c.length - ray.o);
        const std::optional<double> expected = reference_hit(c, ray);
        const std::optional<float> t = shape->intersect(ray);
        // Float against long double may disagree on a ray that grazes the tube or an end.
        if (bool(t) != bool(expected)) ++disagreements;
        if (!t || !expected) continue;
        ++hits;
        inside += i % 4 == 0;
        EXPECT_NEAR(*t, *expected, 1e-4 * (1 + *expected)) << c.name;
        SurfaceInteraction si;
        shape->complete_hit(ray, *t, 0, Vec2(), si);
        const Vec3 rel = si.p - c.base;
        const float along = dot(rel, c.axis);
        const Vec3 radial = rel - c.axis * along;
        EXPECT_NEAR(norm(radial), c.world_radius, 1e-5f * (1 + c.world_radius));
        EXPECT_NEAR(norm(si.n_geo - normalize(radial) * (flip ? -1.0f : 1.0f)), 0.0f, 1e-4f);
        EXPECT_NEAR(si.uv.y, along / c.length, 1e-5f);
        EXPECT_NEAR(dot(si.shading.n, si.n_geo), 1.0f, 1e-5f);
        EXPECT_NEAR(dot(si.shading.s, c.axis), 0.0f, 1e-5f);  // the tangent ∂p/∂u runs around the axis
      }
      EXPECT_LE(disagreements, 2) << c.name;
      EXPECT_GT(hits, 500) << c.name;
      EXPECT_GT(inside, 200) << c.name;  // rays from inside the tube hit its far wall
    }
  }
}

TEST(Cylinder, UvIsMitsubasAngleFromXTowardsYAndHeight) {
  // The default cylinder's frame is Mitsuba's Frame((0, 0, 1)): s = +x, t = +y.
  const auto shape = make_cylinder_shape(Vec3(0, 0, 0), Vec3(0, 0, 2), 0.5f, false, Transform());
  struct Case {
    Vec3 from, to;
    Vec2 uv;
  };
  for (const Case& c : {Case{Vec3(3, 0, 0.5f), Vec3(0, 0, 0.5f), Vec2(0, 0.25f)},
                        Case{Vec3(0, 3, 1), Vec3(0, 0, 1), Vec2(0.25f, 0.5f)},
                        Case{Vec3(-3, 0, 1.5f), Vec3(0, 0, 1.5f), Vec2(0.5f, 0.75f)},
                        Case{Vec3(0, -3, 2), Vec3(0, 0, 2), Vec2(0.75f, 1.0f)}}) {
    Ray ray;
    ray.o = c.from;
    ray.d = normalize(c.to - c.from);
    const std::optional<float> t = shape->intersect(ray);
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, 2.5f, 1e-5f);
    SurfaceInteraction si;
    shape->complete_hit(ray, *t, 0, Vec2(), si);
    EXPECT_NEAR(si.uv.x, c.uv.x, 1e-5f);
    EXPECT_NEAR(si.uv.y, c.uv.y, 1e-5f);
  }
  // Open: a ray down the axis passes through without a hit.
  Ray down;
  down.o = Vec3(0, 0, 5);
  down.d = Vec3(0, 0, -1);
  EXPECT_FALSE(shape->intersect(down));
}

// Area sampling is uniform: the sampled points' (φ, z), measured in the test's own frame, fill a
// 24 × 12 grid evenly (Pearson's chi-square), lie on the surface with their normal outward, and
// carry pdf 1/area.
double area_sampling_p_value(const CylinderCase& c, bool distort) {
  const auto shape = make_cylinder_shape(c.p0, c.p1, c.radius, false, c.to_world);
  const Frame frame(c.axis);  // any reference direction across the axis serves for φ
  constexpr int kPhi = 24, kZ = 12, kSamples = 200000;
  std::vector<double> observed(kPhi * kZ, 0.0), expected(kPhi * kZ, double(kSamples) / (kPhi * kZ));
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int i = 0; i < kSamples; ++i) {
    Vec2 uv(u(rng), u(rng));
    if (distort) uv.x = uv.x * (0.9f + 0.1f * uv.x);  // a sampler 10% denser at one end
    const ShapeSample s = shape->sample_position(uv);
    const Vec3 rel = s.p - c.base;
    const float along = dot(rel, c.axis);
    const Vec3 radial = rel - c.axis * along;
    EXPECT_NEAR(norm(radial), c.world_radius, 1e-4f);
    EXPECT_NEAR(norm(s.n - normalize(radial)), 0.0f, 1e-4f);
    EXPECT_NEAR(s.pdf * shape->surface_area(), 1.0f, 1e-5f);
    float phi = std::atan2(dot(radial, frame.t), dot(radial, frame.s));
    if (phi < 0) phi += 2 * 3.14159265f;
    const int bx = std::min(kPhi - 1, int(phi / (2 * 3.14159265f) * kPhi));
    const int bz = std::min(kZ - 1, std::max(0, int(along / c.length * kZ)));
    observed[size_t(bz) * kPhi + bx] += 1;
  }
  const test::PearsonResult r = test::pearson_chi2(observed, expected);
  EXPECT_TRUE(r.ok()) << r.error;
  return r.p_value;
}

TEST(Cylinder, AreaSamplingIsUniformOverTheSurface) {
  for (const CylinderCase& c : cases()) EXPECT_GT(area_sampling_p_value(c, false), test::sidak_significance(0.01, 3)) << c.name;
}

TEST(Cylinder, ControlANonUniformSamplerFailsTheTest) {
  EXPECT_LT(area_sampling_p_value(cases()[1], true), 0.01);
}

// Mitsuba 3.9.1's hit record and area sample of a cylinder from (0, 0, 0) to (1, 0, 0), radius
// 0.5, rotated 30° about +y (printed by bench/cylinder_peer_values.py): the frame about an axis
// that is not +z fixes where u starts and which way it runs, and the tangent.
TEST(CylinderMitsuba, HitAndSampleMatchMitsubasValues) {
  const auto shape = make_cylinder_shape(Vec3(0, 0, 0), Vec3(1, 0, 0), 0.5f, false, Transform::rotate(Vec3(0, 1, 0), 30));
  Ray ray;
  ray.o = Vec3(0.4f, 3, 0.1f);
  ray.d = Vec3(0, -1, 0);
  const std::optional<float> t = shape->intersect(ray);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 2.590294f, 1e-5f);
  SurfaceInteraction si;
  shape->complete_hit(ray, *t, 0, Vec2(), si);
  EXPECT_LT(norm(si.p - Vec3(0.4f, 0.409706f, 0.1f)), 1e-5f);
  EXPECT_LT(norm(si.n_geo - Vec3(0.286602f, 0.819412f, 0.49641f)), 1e-5f);
  EXPECT_NEAR(si.uv.x, 0.34715f, 1e-5f);
  EXPECT_NEAR(si.uv.y, 0.29641f, 1e-5f);
  EXPECT_LT(norm(si.shading.s - Vec3(0.409706f, -0.573205f, 0.709632f)), 1e-5f);
  const ShapeSample s = shape->sample_position(Vec2(0.3f, 0.1f));
  EXPECT_LT(norm(s.p - Vec3(0.0575534f, 0.293893f, -0.500315f)), 1e-5f);
  EXPECT_LT(norm(s.n - Vec3(-0.404509f, 0.587785f, -0.700629f)), 1e-5f);
  EXPECT_NEAR(s.pdf, 0.318310f, 1e-6f);
}

TEST(CylinderScene, PluginReadsMitsubasParametersAndRefusesBadOnes) {
  const auto with = [](const std::string& params) {
    return "<scene version=\"3.0.0\">\n<sensor type=\"perspective\"><film type=\"hdrfilm\"><integer name=\"width\" "
           "value=\"4\"/><integer name=\"height\" value=\"4\"/></film></sensor>\n<shape type=\"cylinder\">" +
           params + "</shape></scene>";
  };
  const auto scene = build_scene(parse_scene_description(
      with(R"(<point name="p0" x="0" y="0" z="0"/><point name="p1" x="0" y="0" z="3"/><float name="radius" value="0.5"/>
        <boolean name="flip_normals" value="true"/><transform name="to_world"><scale value="2"/></transform>)"),
      "inline.xml"));
  ASSERT_EQ(scene->shapes().size(), 1u);
  EXPECT_NEAR(scene->shapes()[0]->surface_area(), 2 * 3.14159265 * 1.0 * 6.0, 1e-4);
  std::string e = test::build_error(with(R"(<float name="radius" value="-1"/>)"));
  EXPECT_NE(e.find("bad.xml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("radius"), std::string::npos) << e;
  e = test::build_error(with(R"(<point name="p0" x="1" y="1" z="1"/><point name="p1" x="1" y="1" z="1"/>)"));
  EXPECT_NE(e.find("bad.xml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("p1"), std::string::npos) << e;
  e = test::build_error(with(R"(<transform name="to_world"><scale x="1" y="2" z="1"/></transform>)"));
  EXPECT_NE(e.find("to_world"), std::string::npos) << e;
  // A scale along the axis only lengthens it, as in Mitsuba (its various_shapes test scene).
  const auto longer = build_scene(parse_scene_description(
      with(R"(<float name="radius" value="0.5"/><transform name="to_world"><scale x="1.5" y="1.5" z="2"/>
        <rotate x="1" angle="-35"/></transform>)"),
      "inline.xml"));
  EXPECT_NEAR(longer->shapes()[0]->surface_area(), 2 * 3.14159265 * 0.75 * 2.0, 1e-4);
  e = test::build_error(with(R"(<float name="center" value="1"/>)"));  // a sphere's parameter
  EXPECT_NE(e.find("center"), std::string::npos) << e;
}

}  // namespace
}  // namespace spectra
