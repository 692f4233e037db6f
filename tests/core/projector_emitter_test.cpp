// The `projector` emitter against the closed forms of Mitsuba 3's definition
// (src/emitters/projector.cpp, read as 3.9.1 evaluates it: no D65 factor, see projector.cpp):
// what reaches a point at local (x, y, z) is π · scale · t(uv) / (z² cos θ),
// uv = ((1 − x/(z·tan½fov_x))/2, (1 − y/(z·tan½fov_y))/2), so a plane facing it at z = 1 receives
// irradiance π · scale · t(uv) inside the image and none outside; its particles carry the power
// π · scale · A · ∫t du dv, A = 4 tan½fov_x tan½fov_y. Light samples (`path`) and light paths
// (`ptracer`) must both give a floor's image. peer_image_test compares it with Mitsuba's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "png_bytes.h"
#include "render_helpers.h"
#include "spectra/render/image.h"
#include "spectra/textures/bitmap_file.h"
#include "temp_folder.h"

namespace spectra {
namespace {

const std::string& folder() { return test::binary_temp_folder("spectra_projector_test"); }

// A grey PNG of w × h codes, top row first.
std::string grey_png(const std::string& name, int w, int h, const std::vector<uint32_t>& codes) {
  test::write_bytes(folder() + "/" + name, test::encode_png(w, h, 1, 8, codes));
  return name;
}
const std::vector<uint32_t> kQuadrants = {40, 200, 120, 255};
double linear_code(uint32_t code) { return srgb_to_linear(float(code) / 255.0f); }

std::shared_ptr<const RenderScene> build(const std::string& xml) {
  return build_scene(parse_scene_description(xml, folder() + "/scene.xml"));
}

// A projector 1 above the origin looking down -y, its image's up along world +z; its local x is
// world x, local y world z and local z world −y (Mitsuba's lookat).
std::string projector_xml(const std::string& texture, const std::string& extra) {
  return R"(<emitter type="projector">)" + extra + R"(<texture name="irradiance" type="bitmap">
      <string name="filename" value=")" + texture + R"("/><string name="filter_type" value="nearest"/></texture>
      <transform name="to_world"><lookat origin="0, 1, 0" target="0, 0, 0" up="0, 0, 1"/></transform></emitter>)";
}

TEST(Projector, LightSamplesGiveTheClosedFormIrradiance) {
  // A 4 × 2 white image and no fov: 50 mm on the 36 × 24 mm frame spread over the image's
  // aspect 2, tan½fov_x = (√(36² + 24²)/100) · 2/√5 and tan½fov_y = tan½fov_x / 2.
  const auto scene = build(R"(<scene version="3.0.0"><sensor type="perspective"/>)" +
                           projector_xml(grey_png("white.png", 4, 2, std::vector<uint32_t>(8, 255)),
                                         R"(<float name="scale" value="2"/>)") +
                           "</scene>");
  const auto& light = *scene->emitters().at(0);
  const double tx = std::hypot(36.0, 24.0) / 100.0 * 2.0 / std::sqrt(5.0), ty = tx / 2;
  const SampledWavelengths w = SampledWavelengths::sample(0.37f);
  // Points of the plane one below the projector (world y = 0), local (x, y) = world (x, z).
  const auto irradiance = [&](double x, double y) -> double {
    const auto s = light.sample(Vec3(float(x), 0.0f, float(y)), Vec2(0.5f, 0.5f), w);
    if (!s) return 0;
    EXPECT_TRUE(s->is_delta);
    return s->radiance[0] * s->wi.y;  // the plane's normal is +y
  };
  const double expected = M_PI * 2.0;  // a white texel: the same at every wavelength
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {0, 0}, {0.99 * tx, 0}, {-0.99 * tx, 0.99 * ty}, {0.5 * tx, -0.7 * ty}})
    EXPECT_NEAR(irradiance(x, y), expected, 1e-4 * expected) << x << ", " << y;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{1.01 * tx, 0}, {0, 1.01 * ty}, {-1.01 * tx, 0}})
    EXPECT_EQ(irradiance(x, y), 0.0) << x << ", " << y;
  // Behind the projector nothing arrives.
  EXPECT_FALSE(light.sample(Vec3(0, 2, 0), Vec2(0.5f, 0.5f), w));
}

TEST(Projector, ParticlesCarryEachTexelsShareOfThePower) {
  const auto scene = build(R"(<scene version="3.0.0"><sensor type="perspective"/>)" +
                           projector_xml(grey_png("quadrants.png", 2, 2, kQuadrants),
                                         R"(<float name="fov" value="60"/>)") +
                           "</scene>");
  const auto& light = *scene->emitters().at(0);
  ASSERT_TRUE(light.emits_particles());
  const SampledWavelengths w = SampledWavelengths::sample(0.61f);
  const double t = std::tan(M_PI / 6), area = 4 * t * t;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  const int n = 200000;
  double sum[4] = {}, sum2[4] = {};
  for (int i = 0; i < n; ++i) {
    const auto e = light.sample_emission(Vec2(u01(rng), u01(rng)), Vec2(u01(rng), u01(rng)), w, {});
    ASSERT_TRUE(e);
    EXPECT_TRUE(e->delta_position);
    // Where the direction crosses the image, by the closed-form uv: local (x, y, z) = (dx, dz, −dy).
    const Vec3 d = e->ray.d;
    const double u = 0.5 * (1 - d.x / (-d.y * t)), v = 0.5 * (1 - d.z / (-d.y * t));
    ASSERT_TRUE(u >= 0 && u <= 1 && v >= 0 && v <= 1) << u << ", " << v;
    const int q = std::min(1, int(v * 2)) * 2 + std::min(1, int(u * 2));
    for (int k = 0; k < 4; ++k) {
      const double x = k == q ? e->weight[0] : 0.0;
      sum[k] += x, sum2[k] += x * x;
    }
  }
  for (int q = 0; q < 4; ++q) {
    const double mean = sum[q] / n, sigma = std::sqrt((sum2[q] / n - mean * mean) / n);
    const double expected = M_PI * area * linear_code(kQuadrants[q]) / 4;
    EXPECT_NEAR(mean, expected, 4 * sigma + 1e-6 * expected) << "texel " << q;
  }
}

// The floor y = 0 (reflectance ρ = 0.5) under the projector, seen from straight above (the
// image fills most of the view, so that few pixels are cut by its edges). Its
// irradiance is π · t(uv) (scale 1; a grey texel's flat spectrum has luminance t), so its luminance
// is ρ · t(uv) where the image falls and 0 elsewhere.
TEST(Projector, BothIntegratorsShowTheProjectedImage) {
  const auto xml = [&](const std::string& integrator, int spp) {
    return R"(<scene version="3.0.0"><integrator type=")" + integrator + R"("/>
      <sensor type="perspective"><float name="fov" value="60"/>
        <transform name="to_world"><lookat origin="0, 1.2, 0" target="0, 0, 0" up="0, 0, 1"/></transform>
        <sampler type="independent"><integer name="sample_count" value=")" + std::to_string(spp) + R"("/></sampler>
        <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/>
          <rfilter type="box"/></film></sensor>)" +
           projector_xml(grey_png("quadrants.png", 2, 2, kQuadrants), R"(<float name="fov" value="60"/>)") +
           R"(<shape type="rectangle"><transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/></transform>
          <bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf></shape></scene>)";
  };
  const auto scene = build(xml("ptracer", 1024));
  const double t = std::tan(M_PI / 6);
  // Each camera quadrant's mean luminance, by the closed form at 64² positions per pixel.
  double expected[4] = {};
  const int n = 64;
  for (int j = 0; j < 16 * n; ++j)
    for (int i = 0; i < 16 * n; ++i) {
      const Ray ray = scene->camera->generate_ray(Vec2((i + 0.5f) / n, (j + 0.5f) / n));
      const Vec3 p = ray.o + ray.d * (-ray.o.y / ray.d.y);
      const double u = 0.5 * (1 - p.x / t), v = 0.5 * (1 - p.z / t);
      if (!(u >= 0 && u < 1 && v >= 0 && v < 1)) continue;
      const double texel = linear_code(kQuadrants[int(v * 2) * 2 + int(u * 2)]);
      expected[(j / (8 * n)) * 2 + (i / (8 * n))] += 0.5 * texel / (64.0 * n * n);
    }
  const RgbImage light_paths = render(*scene, {}).image;
  const RgbImage light_samples = render(*build(xml("path", 256)), {}).image;
  for (int q = 0; q < 4; ++q) {
    const int x0 = 8 * (q % 2), y0 = 8 * (q / 2);
    EXPECT_NEAR(test::mean_luminance(light_paths, x0, y0, x0 + 8, y0 + 8), expected[q], 0.03 * expected[q])
        << "ptracer " << q;
    EXPECT_NEAR(test::mean_luminance(light_samples, x0, y0, x0 + 8, y0 + 8), expected[q], 0.03 * expected[q])
        << "path " << q;
  }
}

TEST(Projector, BadParametersAreRefusedByName) {
  const std::string png = grey_png("quadrants.png", 2, 2, kQuadrants);
  EXPECT_NE(test::build_error(R"(<scene version="3.0.0"><sensor type="perspective"/><emitter type="projector"/></scene>)").find(
                "bad.xml:1: emitter 'projector': parameter 'irradiance'"),
            std::string::npos);
  const std::string negative = test::build_error(
      R"(<scene version="3.0.0"><sensor type="perspective"/><emitter type="projector"><float name="scale" value="-1"/>
         <rgb name="irradiance" value="0.5"/></emitter></scene>)");
  EXPECT_NE(negative.find("parameter 'scale'"), std::string::npos) << negative;
  const std::string on_shape = test::build_error(
      R"(<scene version="3.0.0"><sensor type="perspective"/><shape type="sphere"><emitter type="projector"><rgb name="irradiance" value="1"/>
         </emitter></shape></scene>)");
  EXPECT_NE(on_shape.find("cannot be attached to a shape"), std::string::npos) << on_shape;
}

}  // namespace
}  // namespace spectra
