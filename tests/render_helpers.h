#pragma once
// Helpers for tests that build or render small scenes written inline.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <utility>
#include <string>
#include <vector>

#include "spectra/color/cie.h"
#include "spectra/render/image.h"
#include "spectra/render/render.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"

namespace spectra::test {

// The showcase scenes (scenes/*.xml), sorted by path.
inline std::vector<std::string> showcase_scene_paths() {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(SPECTRA_SCENES_DIR))
    if (entry.path().extension() == ".xml") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

inline RenderResult render_xml(const std::string& xml, const RenderSettings& settings = {},
                               const std::map<std::string, std::string>& defines = {}) {
  const SceneDescription desc = parse_scene_description(xml, "inline.xml", defines);
  const auto scene = build_scene(desc);
  return render(*scene, settings);
}

// The message of the SceneError that building `xml` raises, or "(no error)".
inline std::string build_error(const std::string& xml) {
  try {
    build_scene(parse_scene_description(xml, "bad.xml"));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

// A scene of one sphere with `bsdf_xml` seen by a 4 × 4 camera, for the builder's errors: the
// BSDF starts on line 4, so an error in its n-th line is reported at line n + 3.
inline std::string sphere_scene_with(const std::string& bsdf_xml) {
  return "<scene version=\"3.0.0\">\n"
         "<sensor type=\"perspective\"><film type=\"hdrfilm\"><integer name=\"width\" value=\"4\"/>"
         "<integer name=\"height\" value=\"4\"/></film></sensor>\n"
         "<shape type=\"sphere\">\n" +
         bsdf_xml + "\n</shape></scene>";
}

// relMSE = mean((x − ref)² / (ref² + 0.01)) over pixels and channels (tests/data/README.md).
inline double rel_mse(const RgbImage& x, const RgbImage& ref) {
  double s = 0;
  for (size_t i = 0; i < x.pixels.size(); ++i) {
    const double d = double(x.pixels[i]) - ref.pixels[i];
    s += d * d / (double(ref.pixels[i]) * ref.pixels[i] + 0.01);
  }
  return s / x.pixels.size();
}

// Luminance Y of a linear sRGB colour, and its mean over an image.
inline double luminance_of(Vec3 rgb) { return cie::linear_srgb_to_xyz(rgb).y; }
// Over pixels [x0, x1) × [y0, y1).
inline double mean_luminance(const RgbImage& image, int x0, int y0, int x1, int y1) {
  double sum = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) sum += luminance_of(image.at(x, y));
  return sum / (double(x1 - x0) * (y1 - y0));
}
inline double mean_luminance(const RgbImage& image) { return mean_luminance(image, 0, 0, image.width, image.height); }

inline double mean_channel(const RgbImage& img, int c) {
  double s = 0;
  for (int i = 0; i < img.width * img.height; ++i) s += img.pixels[3 * i + c];
  return s / (img.width * img.height);
}

// A 16×16 box-filtered camera at `spp` samples per pixel, looking from `origin` to `target`.
inline std::string sensor_16px(const std::string& fov_degrees, const std::string& origin, const std::string& target,
                               int spp = 64) {
  return R"(<sensor type="perspective"><float name="fov" value=")" + fov_degrees + R"("/>
      <transform name="to_world"><lookat origin=")" + origin + R"(" target=")" + target + R"(" up="0, 1, 0"/></transform>
      <sampler type="independent"><integer name="sample_count" value=")" + std::to_string(spp) + R"("/></sampler>
      <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/>
        <rfilter type="box"/></film></sensor>)";
}

// A sphere of radius 0.3 with `bsdf_xml` under a uniform D65 sky, seen by sensor_16px at fov 5°:
// the furnace of render_test (diffuse: exactly ρ·L_sky) and specular_bsdf_test (glass: L_sky).
// Gives the mean of the central pixels (sphere) and of the corner pixels (sky).
struct SkyFurnace {
  Vec3 centre, corners;
  int64_t invalid_samples = 0;
};
// The furnace's default sky: uniform D65 radiance from every direction.
inline const std::string kUniformD65Sky = R"(<emitter type="constant"><spectrum name="radiance" type="d65"/></emitter>)";
// `sky_xml` replaces the sky emitter (an envmap, say), `scene_path` names the scene for the files
// it reads, and `spp` the samples per pixel (noisier BSDFs need more than 64).
inline SkyFurnace sphere_under_sky(const std::string& bsdf_xml, bool flip_normals, int max_depth = 6,
                                   const std::string& sky_xml = kUniformD65Sky,
                                   const std::string& scene_path = "inline.xml", int spp = 64) {
  const std::string xml = R"(<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value=")" + std::to_string(max_depth) + R"("/></integrator>
    )" + sensor_16px("5", "0, 0, 8", "0, 0, 0", spp) + sky_xml + R"(
    <shape type="sphere"><float name="radius" value="0.3"/>
      <boolean name="flip_normals" value=")" + std::string(flip_normals ? "true" : "false") + R"("/>)" +
                          bsdf_xml + R"(</shape>
  </scene>)";
  const RenderResult r = render(*build_scene(parse_scene_description(xml, scene_path)), {});
  // At fov 5° the sphere spans ~7 of the 8 pixels from the centre: the central pixels see only
  // the sphere, the corners only the sky. Each pixel's spectral estimate has ~2% noise at 64 spp,
  // so compare means over 16 pixels (~0.5%).
  Vec3 centre, corners;
  for (int y = 6; y < 10; ++y)
    for (int x = 6; x < 10; ++x) centre += r.image.at(x, y) * (1.0f / 16);
  for (int y : {0, 1, 14, 15})
    for (int x : {0, 1, 14, 15}) corners += r.image.at(x, y) * (1.0f / 16);
  return {centre, corners, r.stats.invalid_samples};
}

// The checks of the rough sphere furnaces (rough_bsdf_test, coated_rough_bsdf_test), each sphere
// rendered by sphere_under_sky: a convex mirror sphere reflects each camera ray once into the sky,
// so it shows its directional albedo near normal incidence, `mirror_albedo`, to 0.02 in every
// channel; a rough glass sphere loses a little at each interaction and stays below the sky (up to
// its 2 % noise) and above 0.8 of it. Neither may have invalid samples.
inline void expect_rough_spheres_furnace(const SkyFurnace& mirror, double mirror_albedo, const SkyFurnace& glass) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(mirror.centre[c] / mirror.corners[c], mirror_albedo, 0.02) << "channel " << c;
    EXPECT_LT(glass.centre[c], glass.corners[c] * 1.02f) << "channel " << c;
    EXPECT_GT(glass.centre[c], glass.corners[c] * 0.8f) << "channel " << c;
  }
  EXPECT_EQ(mirror.invalid_samples, 0);
  EXPECT_EQ(glass.invalid_samples, 0);
}

}  // namespace spectra::test
