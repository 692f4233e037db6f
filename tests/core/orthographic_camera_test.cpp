// The orthographic camera (orthographic_camera.h) against closed forms from Mitsuba 3's
// definition: the film covers [−1, 1] × [−1/a, 1/a] of the plane z = near_clip (mirrored as the
// perspective image: film x grows towards camera −x), every ray leaves along to_world's +z and
// is clipped at far_clip − near_clip, and to_world's scale sizes the view. The particle tracer
// refuses it naming the sensor and itself; bad clip distances name their parameter.
#include <gtest/gtest.h>

#include <string>

#include "render_helpers.h"
#include "spectra/render/orthographic_camera.h"
#include "spectra/render/render_scene.h"

namespace spectra {
namespace {

std::string scene_with(const std::string& sensor_body, const std::string& integrator = "path", int width = 8,
                       int height = 4) {
  return "<scene version=\"3.0.0\"><integrator type=\"" + integrator + "\"/>\n<sensor type=\"orthographic\">" +
         sensor_body + "<film type=\"hdrfilm\"><integer name=\"width\" value=\"" + std::to_string(width) +
         "\"/><integer name=\"height\" value=\"" + std::to_string(height) +
         "\"/></film></sensor>\n<emitter type=\"constant\"/></scene>";
}

TEST(Orthographic, RaysAreParallelAndStartOnTheScaledNearPlane) {
  // 8 × 4 film (a = 2): the view is x ∈ [−3, 3], y ∈ [−1.5, 1.5] after the scale by 3, looking
  // from (0, 0, 5) down −z with +y up, so camera +x is world −x.
  const auto scene = build_scene(parse_scene_description(
      scene_with(R"(<float name="near_clip" value="0.5"/><float name="far_clip" value="20"/>
        <transform name="to_world"><scale x="3" y="3"/><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>)"),
      "inline.xml"));
  const Camera& camera = *scene->camera;
  EXPECT_EQ(camera.plugin_name(), "orthographic");
  struct Case {
    Vec2 film;
    Vec3 origin;
  };
  // Film (0, 0) is the image's top left: camera (+1, +1/a), world (−3, +1.5); the near plane is
  // 0.5 in front of the origin.
  for (const Case& c : {Case{Vec2(0, 0), Vec3(-3, 1.5f, 4.5f)}, Case{Vec2(4, 2), Vec3(0, 0, 4.5f)},
                        Case{Vec2(8, 4), Vec3(3, -1.5f, 4.5f)}, Case{Vec2(2, 3), Vec3(-1.5f, -0.75f, 4.5f)}}) {
    const Ray r = camera.generate_ray(c.film);
    EXPECT_NEAR(norm(r.o - c.origin), 0.0f, 1e-5f) << c.film.x << ", " << c.film.y;
    EXPECT_NEAR(norm(r.d - Vec3(0, 0, -1)), 0.0f, 1e-6f);
    EXPECT_FLOAT_EQ(r.t_max, 19.5f);
  }
}

TEST(Orthographic, ARenderSeesTheSameSphereWidthAtAnyDistance) {
  // A unit sphere under a white sky seen from 3 and from 30 units: an orthographic view of half
  // width 2 covers it with the same share of pixels (π/16 of the square view) at both.
  // Each pixel's share of sky hidden, against the same render without the sphere (whose
  // per-pixel spectral noise is the same, sample for sample).
  const auto covered = [](const std::string& z) {
    const auto image = [&](const std::string& sphere) {
      const std::string xml = R"(<scene version="3.0.0"><integrator type="path"><integer name="max_depth" value="1"/></integrator>
        <sensor type="orthographic"><transform name="to_world"><scale x="2" y="2"/>
          <lookat origin="0, 0, )" + z + R"(" target="0, 0, 0" up="0, 1, 0"/></transform>
          <sampler type="independent"><integer name="sample_count" value="16"/></sampler>
          <film type="hdrfilm"><integer name="width" value="64"/><integer name="height" value="64"/>
            <rfilter type="box"/></film></sensor>
        <emitter type="constant"/>)" + sphere + "</scene>";
      return test::render_xml(xml).image;
    };
    const RgbImage with = image(R"(<shape type="sphere"><bsdf type="diffuse"><spectrum name="reflectance" value="0"/></bsdf></shape>)");
    const RgbImage sky = image("");
    double dark = 0;
    for (int i = 0; i < with.width * with.height; ++i) dark += 1.0 - with.pixels[3 * i + 1] / sky.pixels[3 * i + 1];
    return dark / (with.width * with.height);
  };
  const double near = covered("3"), far = covered("30");
  EXPECT_NEAR(near, 3.14159265 / 16, 0.01);
  EXPECT_NEAR(far, near, 1e-3);
}

TEST(Orthographic, TheParticleTracerRefusesItNamingBoth) {
  const auto scene = build_scene(parse_scene_description(scene_with("", "ptracer"), "inline.xml"));
  try {
    render(*scene, RenderSettings{});
    ADD_FAILURE() << "ptracer rendered through an orthographic sensor";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("ptracer"), std::string::npos) << m;
    EXPECT_NE(m.find("orthographic"), std::string::npos) << m;
  }
}

TEST(Orthographic, BadClipDistancesNameTheirParameter) {
  std::string e = test::build_error(scene_with(R"(<float name="near_clip" value="-1"/>)"));
  EXPECT_NE(e.find("bad.xml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("near_clip"), std::string::npos) << e;
  e = test::build_error(scene_with(R"(<float name="near_clip" value="2"/><float name="far_clip" value="1"/>)"));
  EXPECT_NE(e.find("far_clip"), std::string::npos) << e;
  // Mitsuba's orthographic sensor has no field of view.
  e = test::build_error(scene_with(R"(<float name="fov" value="30"/>)"));
  EXPECT_NE(e.find("fov"), std::string::npos) << e;
}

}  // namespace
}  // namespace spectra
