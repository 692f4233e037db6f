// A spot light's `texture` is projected over its cone with Mitsuba's uv (closed form, both
// integrators).
//
// An area light whose radiance is a bitmap (`<texture name="radiance" type="bitmap">`, as
// Mitsuba's texture_d65): the camera sees each texel's radiance where its uv lies on the shape,
// for the path tracer (uv from the hit) and the particle tracer (uv from Shape::surface_at of
// the point it drew); and a floor lit only by light samples (uv from surface_at) receives what
// it receives from BSDF samples that hit the light (uv from the hit), quadrant by quadrant.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "png_bytes.h"
#include "render_helpers.h"
#include "spectra/render/image.h"
#include "spectra/scene/scene_error.h"
#include "spectra/textures/bitmap_file.h"
#include "temp_folder.h"

namespace spectra {
namespace {

const std::string& folder() { return test::binary_temp_folder("spectra_textured_emitter_test"); }

// A 2 × 2 grey PNG, codes top row first. As Mitsuba's bitmap reads it, v = 0 is the file's top
// row and u = 0 its left column.
const uint32_t kCodes[4] = {40, 200, 120, 255};
std::string quadrants_png() {
  test::write_bytes(folder() + "/quadrants.png", test::encode_png(2, 2, 1, 8, {kCodes[0], kCodes[1], kCodes[2], kCodes[3]}));
  return "quadrants.png";
}

// Scenes read their files from their own folder: the XML is placed beside the PNG.
RenderResult render_scene(const std::string& xml) {
  return render(*build_scene(parse_scene_description(xml, folder() + "/scene.xml")), {});
}

std::string light_xml(const std::string& to_world) {
  return R"(<shape type="rectangle"><transform name="to_world">)" + to_world + R"(</transform>
      <emitter type="area"><texture name="radiance" type="bitmap">
        <string name="filename" value=")" + quadrants_png() + R"("/>
        <string name="filter_type" value="nearest"/></texture></emitter></shape>)";
}

std::string camera(const std::string& origin, const std::string& target, const std::string& up, int px, int spp,
                   const std::string& fov = "30") {
  return R"(<sensor type="perspective"><float name="fov" value=")" + fov + R"("/>
      <transform name="to_world"><lookat origin=")" + origin + R"(" target=")" + target + R"(" up=")" + up +
         R"("/></transform>
      <sampler type="independent"><integer name="sample_count" value=")" + std::to_string(spp) + R"("/></sampler>
      <film type="hdrfilm"><integer name="width" value=")" + std::to_string(px) + R"("/><integer name="height" value=")" +
         std::to_string(px) + R"("/><rfilter type="box"/></film></sensor>)";
}

TEST(TexturedAreaEmitter, TheCameraSeesEachTexelWhereItsUvLies) {
  // The light (the rectangle [-1, 1]², normal +z, uv = ((x + 1)/2, (y + 1)/2)) seen face on from
  // +z, filling the middle of the view: u grows to the image's right and v upwards, so the
  // file's top row lies along the image's bottom.
  for (const char* integrator : {"path", "ptracer"}) {
    SCOPED_TRACE(integrator);
    const std::string xml = std::string(R"(<scene version="3.0.0"><integrator type=")") + integrator + R"("/>)" +
                            camera("0, 0, 4", "0, 0, 0", "0, 1, 0", 32, integrator == std::string("path") ? 4 : 256) +
                            light_xml("") + "</scene>";
    const RenderResult r = render_scene(xml);
    // Quadrant centres, well inside each texel (the rectangle spans about pixels 9..23);
    // texel (column, row) of the file, row 0 at the top.
    const auto texel = [&](int tx, int ty) { return double(srgb_to_linear(float(kCodes[ty * 2 + tx]) / 255.0f)); };
    EXPECT_NEAR(test::mean_luminance(r.image, 10, 18, 14, 22), texel(0, 0), 0.03 * texel(0, 0));  // u, v < 1/2
    EXPECT_NEAR(test::mean_luminance(r.image, 18, 18, 22, 22), texel(1, 0), 0.03 * texel(1, 0));  // u > 1/2
    EXPECT_NEAR(test::mean_luminance(r.image, 10, 10, 14, 14), texel(0, 1), 0.03 * texel(0, 1));  // v > 1/2
    EXPECT_NEAR(test::mean_luminance(r.image, 18, 10, 22, 14), texel(1, 1), 0.03 * texel(1, 1));
  }
}

TEST(TexturedAreaEmitter, LightSamplesSeeTheTexelsBsdfSamplesSee) {
  // A floor (y = 0) under the light (1 above it, facing down, off to one side, so that the
  // texels light the quadrants differently), seen from above. `direct` with light samples only
  // draws points on the light and asks surface_at for their uv; with BSDF samples only, the
  // light is found by hits. Both are unbiased: each quadrant of the floor's image must agree
  // within their noise.
  const auto render_with = [&](int emitter_samples, int bsdf_samples, int spp) {
    const std::string xml =
        R"(<scene version="3.0.0"><integrator type="direct"><integer name="emitter_samples" value=")" +
        std::to_string(emitter_samples) + R"("/><integer name="bsdf_samples" value=")" + std::to_string(bsdf_samples) +
        R"("/><boolean name="hide_emitters" value="true"/></integrator>)" +
        camera("0, 4, 0.01", "0, 0, 0", "0, 0, 1", 16, spp, "60") +
        light_xml(R"(<rotate x="1" angle="90"/><translate x="0.6" y="1"/>)") +
        R"(<shape type="rectangle"><transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
          <bsdf type="diffuse"><spectrum name="reflectance" value="0.8"/></bsdf></shape></scene>)";
    return render_scene(xml).image;
  };
  const RgbImage nee = render_with(1, 0, 64), bsdf = render_with(0, 1, 4096);
  for (int qy = 0; qy < 2; ++qy)
    for (int qx = 0; qx < 2; ++qx) {
      const double a = test::mean_luminance(nee, 8 * qx, 8 * qy, 8 * qx + 8, 8 * qy + 8);
      const double b = test::mean_luminance(bsdf, 8 * qx, 8 * qy, 8 * qx + 8, 8 * qy + 8);
      EXPECT_NEAR(a, b, 0.03 * b) << "quadrant " << qx << ", " << qy;
    }
  // The control: the quadrants differ, so a light whose texture were read at the wrong uv
  // (mirrored, or all at uv 0) would not agree.
  EXPECT_GT(std::fabs(test::mean_luminance(nee, 0, 0, 8, 16) - test::mean_luminance(nee, 8, 0, 16, 16)),
            0.1 * test::mean_luminance(nee, 0, 0, 16, 16));
}

// Mitsuba 3 reads a bitmap radiance as it reads a reflectance, without D65: a white texel emits
// the same at every wavelength, which sRGB shows as (1.20, 0.95, 0.91), where an `rgb` radiance
// of the same colour is times D65. Mitsuba 3.9.1 scalar_spectral, `direct`, 1024 spp, the
// rectangle seen face on from 3 units (fov 30, 16 × 16), mean of the central 4 × 4 pixels of a
// uniform 4 × 4 EXR texture (measured for this test, not in the repository):
TEST(TexturedAreaEmitter, BitmapRadianceIsReadAsMitsubaReadsIt) {
  struct Case {
    const char* name;
    Vec3 texel, mitsuba;
  } cases[] = {{"white", {1, 1, 1}, {1.2049221f, 0.9491857f, 0.91359764f}},
               {"orange", {0.8f, 0.3f, 0.1f}, {0.92403775f, 0.28599933f, 0.08607358f}}};
  const auto scene_with = [&](const std::string& radiance) {
    return R"(<scene version="3.0.0"><integrator type="direct"/>)" + camera("0, 0, 3", "0, 0, 0", "0, 1, 0", 16, 256) +
           R"(<shape type="rectangle"><emitter type="area">)" + radiance + "</emitter></shape></scene>";
  };
  const auto centre = [](const RgbImage& im) {
    Vec3 m(0, 0, 0);
    for (int y = 6; y < 10; ++y)
      for (int x = 6; x < 10; ++x) m = m + im.at(x, y) * (1.0f / 16);
    return m;
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    RgbImage texture;
    texture.width = texture.height = 4;
    for (int i = 0; i < 16; ++i) texture.pixels.insert(texture.pixels.end(), {c.texel.x, c.texel.y, c.texel.z});
    write_exr(folder() + "/" + c.name + ".exr", texture);
    const Vec3 ours = centre(render_scene(scene_with(R"(<texture name="radiance" type="bitmap"><string name="filename" value=")" +
                                                     std::string(c.name) + R"(.exr"/></texture>)"))
                                 .image);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(ours[k], c.mitsuba[k], 0.015 * c.mitsuba[k]) << "channel " << k;
  }
  // The control: an rgb radiance of the orange is times D65, 14% less red (Mitsuba: 0.7984).
  const Vec3 rgb = centre(render_scene(scene_with(R"(<rgb name="radiance" value="0.8, 0.3, 0.1"/>)")).image);
  EXPECT_NEAR(rgb.x, 0.7984, 0.015 * 0.7984);
  EXPECT_GT(cases[1].mitsuba.x - rgb.x, 0.1);
}

// A spot light 1 above a floor (reflectance 0.5), shining straight down with the quadrants PNG as
// its `texture` (nearest), cutoff and beam 40°, seen from above. Mitsuba's projection: with the
// lookat below, the light's x is world x and its y world z, so the floor point (x, 0, z) lies at
// uv = (1/2 + x / (2 tan 40°), 1/2 + z / (2 tan 40°)) and shows L = ρ I t(uv) cos θ / (π r²).
// Both light paths (ptracer) and light samples (path) must give each image quadrant's mean.
TEST(TexturedSpot, ProjectsItsTextureOverTheCone) {
  const auto xml = [&](const std::string& integrator, int spp) {
    return R"(<scene version="3.0.0"><integrator type=")" + integrator + R"("/>)" +
           camera("0, 3, 0", "0, 0, 0", "0, 0, 1", 16, spp, "60") +
           R"(<emitter type="spot"><spectrum name="intensity" value="1"/>
          <float name="cutoff_angle" value="40"/><float name="beam_width" value="40"/>
          <texture name="texture" type="bitmap"><string name="filename" value=")" + quadrants_png() +
           R"("/><string name="filter_type" value="nearest"/></texture>
          <transform name="to_world"><lookat origin="0, 1, 0" target="0, 0, 0" up="0, 0, 1"/></transform></emitter>
        <shape type="rectangle"><transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/></transform>
          <bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf></shape></scene>)";
  };
  const auto scene = build_scene(parse_scene_description(xml("ptracer", 1024), folder() + "/scene.xml"));
  const double tan_cutoff = std::tan(40.0 * M_PI / 180.0);
  double expected[4] = {};
  const int n = 64;  // sub-positions per pixel side
  for (int j = 0; j < 16 * n; ++j)
    for (int i = 0; i < 16 * n; ++i) {
      const Ray ray = scene->camera->generate_ray(Vec2((i + 0.5f) / n, (j + 0.5f) / n));
      const Vec3 p = ray.o + ray.d * (-ray.o.y / ray.d.y);
      const double r2 = double(p.x) * p.x + double(p.z) * p.z + 1.0;
      if (1.0 / std::sqrt(r2) <= std::cos(40.0 * M_PI / 180.0)) continue;  // outside the cone
      const double u = 0.5 + 0.5 * p.x / tan_cutoff, v = 0.5 + 0.5 * p.z / tan_cutoff;
      const int tx = std::min(1, int(u * 2)), ty = std::min(1, int(v * 2));
      const double t = srgb_to_linear(float(kCodes[ty * 2 + tx]) / 255.0f);
      expected[(j / (8 * n)) * 2 + (i / (8 * n))] += 0.5 * t / (M_PI * r2 * std::sqrt(r2)) / (64.0 * n * n);
    }
  const RgbImage light_paths = render(*scene, {}).image;
  const RgbImage light_samples = render_scene(xml("path", 64)).image;
  for (int q = 0; q < 4; ++q) {
    const int x0 = 8 * (q % 2), y0 = 8 * (q / 2);
    EXPECT_NEAR(test::mean_luminance(light_paths, x0, y0, x0 + 8, y0 + 8), expected[q], 0.03 * expected[q]) << "ptracer " << q;
    EXPECT_NEAR(test::mean_luminance(light_samples, x0, y0, x0 + 8, y0 + 8), expected[q], 0.03 * expected[q]) << "path " << q;
  }
}

TEST(TexturedSpot, AConstantTextureIsRefusedNamingIt) {
  const std::string xml = R"(<scene version="3.0.0"><emitter type="spot"><float name="texture" value="0.5"/></emitter></scene>)";
  try {
    render_scene(xml);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("'texture'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scene.xml:1"), std::string::npos) << e.what();
  }
}

TEST(TexturedAreaEmitter, RawTexelsAreRefusedNamingTheParameter) {
  const std::string xml = R"(<scene version="3.0.0"><shape type="rectangle"><emitter type="area">
      <texture name="radiance" type="bitmap"><string name="filename" value=")" +
                          quadrants_png() + R"("/><boolean name="raw" value="true"/></texture></emitter></shape></scene>)";
  try {
    render_scene(xml);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("raw"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scene.xml:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spectra
