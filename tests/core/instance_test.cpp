// `shapegroup` and `instance` (Mitsuba 3's instancing on Embree instances): hits inside an
// instance land where the transformed shape lies, with the normal of the transformed surface
// (closed forms for a sphere scaled uniformly and into an ellipsoid); a scene of instances
// renders as the same shapes written out with the instances' transforms; bad groups are refused
// by name; a sweep over a scene with a group renders point by point.
#include <gtest/gtest.h>

#include <cmath>

#include "error_of.h"
#include "render_helpers.h"
#include "shared_data.h"
#include "spectra/render/one_pass_sweep.h"
#include "spectra/shapes/instance.h"

namespace spectra {
namespace {

std::string scene(const std::string& body) {
  return R"(<scene version="3.0.0"><sensor type="perspective"><film type="hdrfilm"><integer name="width" value="8"/>
      <integer name="height" value="8"/></film></sensor>)" + body + "</scene>";
}

const std::string kSphereGroup = R"(<shape type="shapegroup" id="g"><shape type="sphere">
      <bsdf type="diffuse"><spectrum name="reflectance" value="0.3"/></bsdf></shape></shape>)";

TEST(Instance, HitsLieOnTheTransformedShape) {
  const auto s = build_scene(parse_scene_description(
      scene(kSphereGroup + R"(<shape type="instance"><ref id="g"/>
        <transform name="to_world"><scale value="2"/><translate x="3"/></transform></shape>
        <shape type="instance"><ref id="g"/>
        <transform name="to_world"><scale x="2"/><translate y="-10"/></transform></shape>)"),
      "inline.xml"));
  // The sphere of radius 2 about (3, 0, 0), from above.
  auto hit = s->intersect(Ray{Vec3(3, 0, 10), Vec3(0, 0, -1)});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 8.0f, 1e-4f);
  EXPECT_NEAR(hit->p.z, 2.0f, 1e-4f);
  EXPECT_NEAR(hit->n_geo.z, 1.0f, 1e-5f);
  EXPECT_NEAR(hit->shading.n.z, 1.0f, 1e-5f);
  ASSERT_TRUE(hit->shape && hit->shape->bsdf);
  EXPECT_NE(hit->shape->bsdf->to_string().find("diffuse"), std::string::npos);
  // The ellipsoid x²/4 + (y + 10)² + z² = 1, from +x at height 0.5 above its centre: the hit is
  // at x = 2·√(1 − 0.25), with normal ∝ (x/4, 0.5, 0).
  hit = s->intersect(Ray{Vec3(10, -9.5f, 0), Vec3(-1, 0, 0)});
  ASSERT_TRUE(hit);
  const double x = 2 * std::sqrt(0.75);
  EXPECT_NEAR(hit->p.x, x, 1e-4);
  const double nx = x / 4, ny = 0.5, len = std::hypot(nx, ny);
  EXPECT_NEAR(hit->n_geo.x, nx / len, 1e-4);
  EXPECT_NEAR(hit->n_geo.y, ny / len, 1e-4);
  EXPECT_NEAR(hit->shading.n.x, nx / len, 1e-4);
  EXPECT_NEAR(dot(hit->shading.s, hit->shading.n), 0.0f, 1e-5f);
  // Shadow rays see instances too.
  EXPECT_TRUE(s->occluded(Ray{Vec3(3, 0, 10), Vec3(0, 0, -1), 0.0f, 20.0f}));
  EXPECT_FALSE(s->occluded(Ray{Vec3(3, 5, 10), Vec3(0, 0, -1), 0.0f, 20.0f}));
  // The group itself is not in the view.
  EXPECT_FALSE(s->intersect(Ray{Vec3(0, 0, 10), Vec3(0, 0, -1)}));
}

// The same mesh, sphere and rectangle, once as three instances of a group and once written out
// with the instances' transforms applied to each shape: one image, up to float rounding.
TEST(Instance, InstancesRenderAsTheShapesWrittenOut) {
  const std::string camera = R"(<sensor type="perspective"><float name="fov" value="50"/>
      <transform name="to_world"><lookat origin="0, 2, 9" target="0, 0, 0" up="0, 1, 0"/></transform>
      <sampler type="independent"><integer name="sample_count" value="64"/></sampler>
      <film type="hdrfilm"><integer name="width" value="48"/><integer name="height" value="32"/>
      <rfilter type="box"/></film></sensor>
      <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
      <emitter type="point"><point name="position" x="2" y="5" z="4"/><rgb name="intensity" value="30"/></emitter>)";
  const auto shapes = [](const std::string& placement) {
    return R"(<shape type="cube">)" + placement + R"(<bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.3, 0.2"/></bsdf></shape>
        <shape type="sphere"><point name="center" x="1.5" y="0" z="0"/><float name="radius" value="0.6"/>)" + placement +
           R"(<bsdf type="roughconductor"><string name="material" value="Au"/><float name="alpha" value="0.2"/></bsdf></shape>)";
  };
  const std::string transforms[3] = {R"(<translate x="-2.5"/>)", R"(<rotate y="1" angle="40"/><translate z="-1"/>)",
                                     R"(<scale value="0.7"/><rotate x="1" angle="-25"/><translate x="2.5" y="0.5"/>)"};
  std::string instanced = R"(<shape type="shapegroup" id="g">)" + shapes("") + "</shape>";
  std::string written = "";
  for (const std::string& t : transforms) {
    instanced += R"(<shape type="instance"><ref id="g"/><transform name="to_world">)" + t + "</transform></shape>";
    // A sphere's center is inside its to_world: the written-out form puts the group's sphere
    // (center (1.5, 0, 0)) through the same transform.
    written += shapes(R"(<transform name="to_world">)" + t + "</transform>");
  }
  const auto floor = std::string(R"(<shape type="rectangle"><transform name="to_world"><scale value="6"/>
      <rotate x="1" angle="-90"/><translate y="-1"/></transform><bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>)");
  const RenderResult a = test::render_xml(R"(<scene version="3.0.0">)" + camera + instanced + floor + "</scene>");
  const RenderResult b = test::render_xml(R"(<scene version="3.0.0">)" + camera + written + floor + "</scene>");
  const Vec3 ma = a.image.mean(), mb = b.image.mean();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(ma[c], mb[c], 1e-3 * mb[c]) << c;
  EXPECT_LT(test::rel_mse(a.image, b.image), 1e-4);
  EXPECT_EQ(a.stats.invalid_samples, 0);
}

TEST(Instance, BadGroupsAreRefusedByName) {
  const std::string with_light = test::build_error(scene(R"(<shape type="shapegroup" id="g"><shape type="sphere">
      <emitter type="area"/></shape></shape><shape type="instance"><ref id="g"/></shape>)"));
  EXPECT_NE(with_light.find("an emitter inside a shapegroup is not supported"), std::string::npos) << with_light;
  const std::string nested = test::build_error(scene(R"(<shape type="shapegroup" id="h"><shape type="sphere"/></shape>
      <shape type="shapegroup" id="g"><shape type="instance"><ref id="h"/></shape></shape>)"));
  EXPECT_NE(nested.find("cannot hold a shapegroup or an instance"), std::string::npos) << nested;
  const std::string no_group = test::build_error(scene(R"(<shape type="instance"/>)"));
  EXPECT_NE(no_group.find("needs exactly one referenced shapegroup"), std::string::npos) << no_group;
  const std::string not_a_group =
      test::build_error(scene(R"(<shape type="sphere" id="s"/><shape type="instance"><ref id="s"/></shape>)"));
  EXPECT_NE(not_a_group.find("needs exactly one referenced shapegroup"), std::string::npos) << not_a_group;
}

TEST(Instance, ASweepOverAGroupedSceneRendersPointByPoint) {
  const std::string xml = scene(R"(<default name="r" value="0.3"/>
      <shape type="shapegroup" id="g"><shape type="sphere"><bsdf type="diffuse"><float name="reflectance" value="$r"/></bsdf>
      </shape></shape><shape type="instance"><ref id="g"/></shape>)");
  std::vector<SceneDescription> points;
  for (const char* r : {"0.2", "0.6"}) points.push_back(parse_scene_description(xml, "inline.xml", {{"r", r}}));
  const OnePassDecision d = decide_one_pass(points);
  EXPECT_FALSE(d.one_pass);
  EXPECT_NE(d.reason.find("shapegroup"), std::string::npos) << d.reason;
}

TEST(Instance, MitsubasInstancingSceneBuilds) {
  const std::string root = SPECTRA_SHARED_DIR "/thirdparty-scenes-2/md_instancing";
  if (test::shared_data_missing(root)) GTEST_SKIP() << "no " << root << " (the project's ../shared)";
  const auto s = build_scene(load_scene_description(root + "/tests/scenes/instancing/test_instancing_path.xml", {}, root));
  int instances = 0;
  for (const auto& shape : s->shapes()) instances += dynamic_cast<const InstanceShape*>(shape.get()) != nullptr;
  EXPECT_EQ(instances, 3);
}

}  // namespace
}  // namespace spectra
