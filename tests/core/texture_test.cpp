// Textures: the checkerboard pattern at hand-picked uv points, constant textures, the bounds the
// readers enforce, and a render of a textured diffuse plane under a uniform sky (each square
// must show ρ·L exactly, as a furnace).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <functional>
#include <iostream>
#include <limits>
#include <string>

#include "png_bytes.h"
#include "render_helpers.h"
#include "spectra/color/rgb_to_spectrum.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/textures/bitmap.h"
#include "spectra/textures/checkerboard.h"
#include "temp_folder.h"

namespace spectra {
namespace {

// The first scene-level node of `xml`, parsed as if from `path`.
std::shared_ptr<SceneNode> first_node(const std::string& xml, const std::string& path = "tex.xml") {
  static std::vector<SceneDescription> keep;  // the nodes live as long as the test binary
  keep.push_back(parse_scene_description("<scene version=\"3.0.0\">" + xml + "</scene>", path));
  return keep.back().root->children.at(0);
}

SurfaceInteraction at_uv(float u, float v) {
  SurfaceInteraction si;
  si.uv = Vec2(u, v);
  return si;
}

SampledWavelengths wavelengths(float u = 0.3f) { return SampledWavelengths::sample(u); }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kChecker = R"(<bsdf type="diffuse" id="b">
    <texture type="checkerboard" name="reflectance">
      <float name="color0" value="0.9"/><float name="color1" value="0.1"/>
      <transform name="to_uv"><scale x="8" y="4"/></transform>
    </texture></bsdf>)";

TEST(Checkerboard, SquaresAtHandPickedPoints) {
  auto node = first_node(kChecker);
  auto tex = reflectance_texture(*node, "reflectance", 0.5f);
  const SampledWavelengths w = wavelengths();
  // (u', v') = (8u, 4v); color0 where frac(u') and frac(v') are on the same side of 1/2.
  struct Case {
    float u, v, expected;
  } cases[] = {
      {0.01f, 0.01f, 0.9f},   // (0.08, 0.04): both low
      {0.07f, 0.01f, 0.1f},   // (0.56, 0.04): u high
      {0.07f, 0.20f, 0.9f},   // (0.56, 0.80): both high
      {0.01f, 0.20f, 0.1f},   // (0.08, 0.80): v high
      {0.13f, 0.01f, 0.9f},   // (1.04, 0.04): next period
      {-0.01f, 0.01f, 0.1f},  // (-0.08 → frac 0.92, 0.04): negative u wraps
      {0.99f, 0.99f, 0.9f},   // (7.92, 3.96): both high
  };
  for (const Case& c : cases) {
    const SampledSpectrum s = tex->eval(at_uv(c.u, c.v), w);
    for (int i = 0; i < kNumWavelengths; ++i) EXPECT_FLOAT_EQ(s[i], c.expected) << c.u << ", " << c.v;
    EXPECT_FLOAT_EQ(tex->eval_float(at_uv(c.u, c.v)), c.expected) << c.u << ", " << c.v;
  }
  EXPECT_FLOAT_EQ(tex->min_value(), 0.1f);
  EXPECT_FLOAT_EQ(tex->max_value(), 0.9f);
}

TEST(Checkerboard, TranslateShiftsThePattern) {
  // Without to_uv the unit square holds 2 × 2 squares; a translation by ½ in u swaps them.
  auto plain = reflectance_texture(*first_node(R"(<bsdf type="diffuse"><texture type="checkerboard" name="reflectance"/></bsdf>)"),
                                   "reflectance", 0.5f);
  auto shifted = reflectance_texture(*first_node(R"(<bsdf type="diffuse"><texture type="checkerboard" name="reflectance">
      <transform name="to_uv"><translate x="0.5"/></transform></texture></bsdf>)"),
                                     "reflectance", 0.5f);
  // Mitsuba's defaults: color0 0.4, color1 0.2.
  EXPECT_FLOAT_EQ(plain->eval_float(at_uv(0.25f, 0.25f)), 0.4f);
  EXPECT_FLOAT_EQ(plain->eval_float(at_uv(0.75f, 0.25f)), 0.2f);
  EXPECT_FLOAT_EQ(shifted->eval_float(at_uv(0.25f, 0.25f)), 0.2f);
  EXPECT_FLOAT_EQ(shifted->eval_float(at_uv(0.75f, 0.25f)), 0.4f);
}

TEST(Checkerboard, RgbColoursAreUpsampledReflectances) {
  auto tex = reflectance_texture(*first_node(R"(<bsdf type="diffuse"><texture type="checkerboard" name="reflectance">
      <rgb name="color0" value="0.8, 0.1, 0.1"/><rgb name="color1" value="0.1, 0.1, 0.8"/></texture></bsdf>)"),
                                 "reflectance", 0.5f);
  // A red square reflects more at 650 nm than at 450 nm, a blue one the reverse.
  const RgbReflectanceSpectrum red({0.8f, 0.1f, 0.1f});
  SampledWavelengths w = wavelengths(0.0f);
  const SampledSpectrum a = tex->eval(at_uv(0.25f, 0.25f), w), b = tex->eval(at_uv(0.75f, 0.25f), w);
  const SampledSpectrum expected_red = red.sample(w);
  for (int i = 0; i < kNumWavelengths; ++i) EXPECT_FLOAT_EQ(a[i], expected_red[i]);
  EXPECT_GT(red.poly(650.0f), 2 * red.poly(450.0f));
  EXPECT_NE(a[0], b[0]);
  // Its scalar view is the luminance of the colour the scene gave.
  EXPECT_NEAR(tex->eval_float(at_uv(0.25f, 0.25f)), 0.2126f * 0.8f + 0.7152f * 0.1f + 0.0722f * 0.1f, 1e-6f);
}

TEST(ConstantTexture, WrapsTheSpectrumAndItsLuminance) {
  auto node = first_node(R"(<bsdf type="diffuse"><spectrum name="reflectance" value="0.3"/></bsdf>)");
  auto tex = reflectance_texture(*node, "reflectance", 0.5f);
  const SampledWavelengths w = wavelengths();
  for (float u : {0.0f, 0.37f, 12.5f}) {
    EXPECT_FLOAT_EQ(tex->eval(at_uv(u, u), w)[2], 0.3f);
    EXPECT_NEAR(tex->eval_float(at_uv(u, u)), 0.3f, 1e-6f);  // Y of a uniform reflectance
  }
  // D65-weighted Y of a spectrum that is 1 below 560 nm and 0 above is ∫ over 360–560 of
  // D65·ȳ / ∫ D65·ȳ: about half (the ȳ peak sits at 555 nm), independently bounded here.
  auto step = make_tabulated_spectrum({360, 559.999f, 560, 830}, {1, 1, 0, 0});
  const float y = luminance_under_d65(*step);
  EXPECT_GT(y, 0.40f);
  EXPECT_LT(y, 0.60f);
  // The default is a uniform value.
  auto def = reflectance_texture(*first_node(R"(<bsdf type="diffuse"/>)"), "reflectance", 0.5f);
  EXPECT_FLOAT_EQ(def->eval(at_uv(0, 0), w)[0], 0.5f);
}

TEST(FloatTexture, FloatsCheckerboardsAndRanges) {
  auto node = first_node(R"(<bsdf type="thinfilm"><float name="thickness" value="350"/>
      <texture type="checkerboard" name="t2"><float name="color0" value="100"/><float name="color1" value="300"/></texture>
      <rgb name="bad" value="0.1, 0.2, 0.3"/></bsdf>)");
  EXPECT_FLOAT_EQ(float_texture(*node, "thickness", 0)->eval_float(at_uv(0.3f, 0.3f)), 350.0f);
  auto t2 = float_texture(*node, "t2", 0, 0, 1000);
  // As a float, color1 lies on the squares where u and v fall on the same side of ½ (Mitsuba's
  // eval_1; as a spectrum those are color0's, checkerboard.h).
  EXPECT_FLOAT_EQ(t2->eval_float(at_uv(0.25f, 0.25f)), 300.0f);
  EXPECT_FLOAT_EQ(t2->eval_float(at_uv(0.25f, 0.75f)), 100.0f);
  EXPECT_FLOAT_EQ(float_texture(*node, "missing", 42)->eval_float(at_uv(0, 0)), 42.0f);
  const std::string range = error_of([&] { float_texture(*node, "t2", 0, 0, 200); });
  EXPECT_NE(range.find("tex.xml:2"), std::string::npos) << range;
  EXPECT_NE(range.find("'t2'"), std::string::npos) << range;
  EXPECT_NE(range.find("outside the allowed"), std::string::npos) << range;
  const std::string rgb = error_of([&] { float_texture(*node, "bad", 0); });
  EXPECT_NE(rgb.find("tex.xml:3"), std::string::npos) << rgb;
  EXPECT_NE(rgb.find("must be a float or a texture"), std::string::npos) << rgb;
}

TEST(TextureErrors, ReflectanceOutOfRangeAndUnknownPlugins) {
  const std::string bright = test::build_error(R"(<scene version="3.0.0">)" + test::sensor_16px("30", "0,0,5", "0,0,0") +
                                               R"(<shape type="rectangle"><bsdf type="diffuse">
      <texture type="checkerboard" name="reflectance"><float name="color0" value="1.5"/></texture>
    </bsdf></shape></scene>)");
  EXPECT_NE(bright.find("bad.xml:6"), std::string::npos) << bright;
  EXPECT_NE(bright.find("color0"), std::string::npos) << bright;
  EXPECT_NE(bright.find("must not exceed 1"), std::string::npos) << bright;

  const std::string unknown = test::build_error(R"(<scene version="3.0.0">)" + test::sensor_16px("30", "0,0,5", "0,0,0") +
                                                R"(<shape type="rectangle"><bsdf type="diffuse">
      <texture type="voronoi" name="reflectance"/></bsdf></shape></scene>)");
  EXPECT_NE(unknown.find("bad.xml:6"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown texture plugin 'voronoi'"), std::string::npos) << unknown;

  // A parameter that does not take textures says so rather than ignoring it.
  const std::string glass = test::build_error(R"(<scene version="3.0.0">)" + test::sensor_16px("30", "0,0,5", "0,0,0") +
                                              R"(<shape type="rectangle"><bsdf type="dielectric">
      <texture type="checkerboard" name="specular_reflectance"/></bsdf></shape></scene>)");
  EXPECT_NE(glass.find("specular_reflectance"), std::string::npos) << glass;
  EXPECT_NE(glass.find("not supported here"), std::string::npos) << glass;
}

// A checkerboard rectangle facing a camera under a uniform D65 sky of unit luminance: nothing
// else is in view, so each square reflects exactly ρ·L (rgb (ρ, ρ, ρ)).
TEST(TexturedDiffuse, CheckerboardPlaneUnderSkyShowsEachAlbedo) {
  const std::string xml = R"(<scene version="3.0.0">)" + test::sensor_16px("22", "0, 0, 5", "0, 0, 0") + R"(
    <emitter type="constant"><spectrum name="radiance" type="d65"/></emitter>
    <texture type="checkerboard" id="checks"><float name="color0" value="0.8"/><float name="color1" value="0.2"/></texture>
    <shape type="rectangle"><bsdf type="diffuse"><ref name="reflectance" id="checks"/></bsdf></shape>
  </scene>)";
  const RenderResult r = test::render_xml(xml);
  // uv = ((x + 1)/2, (y + 1)/2). Looking down −z with y up, Mitsuba's camera has its +x (the
  // image's left) along world −x: the top left quadrant is x < 0, y > 0 (u < ½ < v), color1;
  // the top right and bottom left ones have x·y > 0, color0.
  auto quadrant = [&](int x0, int y0) {
    Vec3 sum;
    for (int y = y0; y < y0 + 8; ++y)
      for (int x = x0; x < x0 + 8; ++x) sum += r.image.at(x, y) * (1.0f / 64);
    return sum;
  };
  const Vec3 q[4] = {quadrant(0, 0), quadrant(8, 0), quadrant(0, 8), quadrant(8, 8)};
  const float expected[4] = {0.2f, 0.8f, 0.8f, 0.2f};
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(q[i][c], expected[i], 0.02f * expected[i]) << "quadrant " << i << " channel " << c;
  EXPECT_EQ(r.stats.invalid_samples, 0);
}

// ------------------------------------------------------------------------------------ bitmap

namespace bitmap {

namespace fs = std::filesystem;

// A folder per test binary run for the files the tests write.
const fs::path& folder() {
  static const test::TempFolder dir("spectra_texture_test");
  return dir.path();
}

std::string scene_path() { return (folder() / "scene.xml").string(); }

void write_png(const std::string& name, int w, int h, int channels, int bits, const std::vector<uint32_t>& s) {
  test::write_bytes((folder() / name).string(), test::encode_png(w, h, channels, bits, s));
}

// A diffuse bsdf whose reflectance is a bitmap with the given extra parameters.
std::string diffuse_with(const std::string& file, const std::string& params) {
  return R"(<bsdf type="diffuse"><texture type="bitmap" name="reflectance">
      <string name="filename" value=")" + file + R"("/>)" + params + "</texture></bsdf>";
}

std::shared_ptr<const Texture> reflectance_of(const std::string& file, const std::string& params) {
  return reflectance_texture(*first_node(diffuse_with(file, params), scene_path()), "reflectance", 0.5f);
}

std::string reflectance_error(const std::string& file, const std::string& params) {
  return error_of([&] { reflectance_of(file, params); });
}

// 4 × 2 grey codes, top row first.
const std::vector<uint32_t> kCodes = {10, 60, 110, 160,
                                      200, 220, 240, 250};
float code(int x, int y) { return float(kCodes[size_t(y) * 4 + size_t(x)]) / 255.0f; }

TEST(Bitmap, NearestReadsTheTexelUnderUv) {
  write_png("grey.png", 4, 2, 1, 8, kCodes);
  auto tex = reflectance_of("grey.png", R"(<string name="filter_type" value="nearest"/><boolean name="raw" value="true"/>)");
  // uv (0, 0) is the top left corner; texel (x, y) spans [x/4, (x+1)/4] × [y/2, (y+1)/2].
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      EXPECT_FLOAT_EQ(tex->eval_float(at_uv((x + 0.5f) / 4, (y + 0.5f) / 2)), code(x, y)) << x << ", " << y;
      EXPECT_FLOAT_EQ(tex->eval_float(at_uv((x + 0.05f) / 4, (y + 0.95f) / 2)), code(x, y)) << x << ", " << y;
    }
  EXPECT_FLOAT_EQ(tex->eval(at_uv(0.6f, 0.7f), wavelengths())[3], code(2, 1));
  EXPECT_FLOAT_EQ(tex->min_value(), code(0, 0));
  EXPECT_FLOAT_EQ(tex->max_value(), code(3, 1));
}

TEST(Bitmap, WrapModesOutsideTheUnitSquare) {
  write_png("grey.png", 4, 2, 1, 8, kCodes);
  const std::string nearest_raw = R"(<string name="filter_type" value="nearest"/><boolean name="raw" value="true"/>)";
  auto repeat = reflectance_of("grey.png", nearest_raw);
  auto mirror = reflectance_of("grey.png", nearest_raw + R"(<string name="wrap_mode" value="mirror"/>)");
  auto clamp = reflectance_of("grey.png", nearest_raw + R"(<string name="wrap_mode" value="clamp"/>)");
  // u = 1.1 is column index 4 (4.4), u = −0.1 is −1 (−0.4), u = 2.3 is 9; v = 0.25 is row 0.
  // repeat: 4 → 0, −1 → 3, 9 → 1. mirror (period 8: 0 1 2 3 3 2 1 0): 4 → 3, −1 → 0, 9 → 1.
  // clamp: 4 → 3, −1 → 0, 9 → 3.
  EXPECT_FLOAT_EQ(repeat->eval_float(at_uv(1.1f, 0.25f)), code(0, 0));
  EXPECT_FLOAT_EQ(repeat->eval_float(at_uv(-0.1f, 0.25f)), code(3, 0));
  EXPECT_FLOAT_EQ(repeat->eval_float(at_uv(2.3f, 0.25f)), code(1, 0));
  EXPECT_FLOAT_EQ(mirror->eval_float(at_uv(1.1f, 0.25f)), code(3, 0));
  EXPECT_FLOAT_EQ(mirror->eval_float(at_uv(-0.1f, 0.25f)), code(0, 0));
  EXPECT_FLOAT_EQ(mirror->eval_float(at_uv(2.3f, 0.25f)), code(1, 0));
  EXPECT_FLOAT_EQ(clamp->eval_float(at_uv(1.1f, 0.25f)), code(3, 0));
  EXPECT_FLOAT_EQ(clamp->eval_float(at_uv(-0.1f, 0.25f)), code(0, 0));
  EXPECT_FLOAT_EQ(clamp->eval_float(at_uv(2.3f, 0.25f)), code(3, 0));
  // Rows: v = −0.25 is row −1: repeat → 1, mirror → 0, clamp → 0; v = 1.75 is row 3: repeat → 1,
  // mirror (0 1 1 0) → 0, clamp → 1.
  EXPECT_FLOAT_EQ(repeat->eval_float(at_uv(0.1f, -0.25f)), code(0, 1));
  EXPECT_FLOAT_EQ(mirror->eval_float(at_uv(0.1f, -0.25f)), code(0, 0));
  EXPECT_FLOAT_EQ(clamp->eval_float(at_uv(0.1f, -0.25f)), code(0, 0));
  EXPECT_FLOAT_EQ(repeat->eval_float(at_uv(0.1f, 1.75f)), code(0, 1));
  EXPECT_FLOAT_EQ(mirror->eval_float(at_uv(0.1f, 1.75f)), code(0, 0));
  EXPECT_FLOAT_EQ(clamp->eval_float(at_uv(0.1f, 1.75f)), code(0, 1));
  // NaN coordinates read some texel, never outside the image.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(std::isfinite(repeat->eval_float(at_uv(nan, nan))));
  EXPECT_TRUE(std::isfinite(mirror->eval_float(at_uv(1e30f, -1e30f))));
}

TEST(Bitmap, BilinearBlendsTheFourNearestTexelCentres) {
  write_png("grey.png", 4, 2, 1, 8, kCodes);
  auto repeat = reflectance_of("grey.png", R"(<boolean name="raw" value="true"/>)");
  auto clamp = reflectance_of("grey.png", R"(<boolean name="raw" value="true"/><string name="wrap_mode" value="clamp"/>)");
  // Texel centres at ((x + ½)/4, (y + ½)/2). At a centre the texel itself.
  EXPECT_NEAR(repeat->eval_float(at_uv(0.375f, 0.25f)), code(1, 0), 1e-6f);
  // u = 0.4375 is a quarter of the way from centre 1 (0.375) to centre 2 (0.625); v = 0.5 is
  // halfway between the rows.
  const float top = 0.75f * code(1, 0) + 0.25f * code(2, 0), bottom = 0.75f * code(1, 1) + 0.25f * code(2, 1);
  EXPECT_NEAR(repeat->eval_float(at_uv(0.4375f, 0.5f)), 0.5f * (top + bottom), 1e-6f);
  // Left edge u = 0, v = 0.25: halfway between column −1 and column 0. Repeat blends column 3
  // in, clamp gives column 0 alone.
  EXPECT_NEAR(repeat->eval_float(at_uv(0.0f, 0.25f)), 0.5f * (code(3, 0) + code(0, 0)), 1e-6f);
  EXPECT_NEAR(clamp->eval_float(at_uv(0.0f, 0.25f)), code(0, 0), 1e-6f);
}

TEST(Bitmap, SrgbCodesAreDecodedWithTheTransferCurve) {
  // The IEC 61966-2-1 EOTF in closed form, evaluated here in double.
  auto eotf = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  const std::vector<uint32_t> codes8 = {0, 10, 11, 128, 200, 255};
  write_png("srgb8.png", 6, 1, 1, 8, codes8);
  const std::vector<uint32_t> codes16 = {0, 2650, 2651, 32768, 51400, 65535};
  write_png("srgb16.png", 6, 1, 1, 16, codes16);
  auto t8 = reflectance_of("srgb8.png", R"(<string name="filter_type" value="nearest"/>)");
  auto t16 = reflectance_of("srgb16.png", R"(<string name="filter_type" value="nearest"/>)");
  auto raw8 = reflectance_of("srgb8.png", R"(<string name="filter_type" value="nearest"/><boolean name="raw" value="true"/>)");
  for (int x = 0; x < 6; ++x) {
    const float u = (x + 0.5f) / 6;
    EXPECT_NEAR(t8->eval_float(at_uv(u, 0.5f)), eotf(codes8[x] / 255.0), 1e-6) << "8-bit code " << codes8[x];
    EXPECT_NEAR(t16->eval_float(at_uv(u, 0.5f)), eotf(codes16[x] / 65535.0), 1e-6) << "16-bit code " << codes16[x];
    EXPECT_NEAR(raw8->eval_float(at_uv(u, 0.5f)), codes8[x] / 255.0, 1e-7) << "raw code " << codes8[x];
  }
  // Mid grey code 128 is 0.2158 linear, far from its code value 0.502: the decoding happened.
  EXPECT_NEAR(t8->eval_float(at_uv(3.5f / 6, 0.5f)), 0.2158605, 1e-5);
}

TEST(Bitmap, RgbTexelsBecomeUpsampledReflectances) {
  // 2 × 1 RGB (8-bit, plus a fully opaque alpha that is dropped): red and a blue.
  write_png("rgba.png", 2, 1, 4, 8, {230, 30, 20, 255, 15, 40, 210, 255});
  auto tex = reflectance_of("rgba.png", R"(<string name="filter_type" value="nearest"/>)");
  const Vec3 red = {srgb_to_linear(230 / 255.0f), srgb_to_linear(30 / 255.0f), srgb_to_linear(20 / 255.0f)};
  const RgbReflectanceSpectrum expected(red);
  for (float u_w : {0.0f, 0.3f, 0.77f}) {
    const SampledWavelengths w = wavelengths(u_w);
    const SampledSpectrum got = tex->eval(at_uv(0.25f, 0.5f), w), want = expected.sample(w);
    for (int i = 0; i < kNumWavelengths; ++i) EXPECT_NEAR(got[i], want[i], 1e-6f) << w.lambda_nm(i);
  }
  EXPECT_NEAR(tex->eval_float(at_uv(0.25f, 0.5f)), 0.2126f * red.x + 0.7152f * red.y + 0.0722f * red.z, 1e-6f);
  // Bilinear: halfway between the texel centres, the mean of the two texel spectra.
  auto blend = reflectance_of("rgba.png", R"(<string name="wrap_mode" value="clamp"/>)");
  const Vec3 blue = {srgb_to_linear(15 / 255.0f), srgb_to_linear(40 / 255.0f), srgb_to_linear(210 / 255.0f)};
  const SampledWavelengths w = wavelengths(0.5f);
  const SampledSpectrum mid = blend->eval(at_uv(0.5f, 0.5f), w);
  const SampledSpectrum a = RgbReflectanceSpectrum(red).sample(w), b = RgbReflectanceSpectrum(blue).sample(w);
  for (int i = 0; i < kNumWavelengths; ++i) EXPECT_NEAR(mid[i], 0.5f * (a[i] + b[i]), 1e-6f);
  EXPECT_LE(blend->max_value(), 1.0f);
}

TEST(Bitmap, ExrTexelsAreLinearAndScalarExrsGiveFloats) {
  RgbImage img;
  img.width = 2, img.height = 2;
  img.pixels = {0.1f, 0.2f, 0.3f, 0.9f, 0.5f, 0.05f, 0.0f, 1.0f, 0.25f, 0.6f, 0.6f, 0.6f};
  write_exr((folder() / "rgb.exr").string(), img);
  auto tex = reflectance_of("rgb.exr", R"(<string name="filter_type" value="nearest"/>)");
  // No sRGB decoding for a float format: texel (1, 1) is the grey 0.6.
  EXPECT_NEAR(tex->eval(at_uv(0.75f, 0.75f), wavelengths())[1], 0.6f, 1e-5f);
  EXPECT_NEAR(tex->eval_float(at_uv(0.25f, 0.25f)), 0.2126f * 0.1f + 0.7152f * 0.2f + 0.0722f * 0.3f, 1e-6f);

  // A film thickness map in nm, single channel Y.
  ExrChannels y;
  y.width = 3, y.height = 1;
  y.names = {"Y"};
  y.planes = {{250.0f, 400.0f, 700.0f}};
  write_exr_channels((folder() / "thickness.exr").string(), y);
  auto node = first_node(R"(<bsdf type="thinfilm"><texture type="bitmap" name="thickness">
      <string name="filename" value="thickness.exr"/><string name="filter_type" value="nearest"/></texture></bsdf>)",
                         scene_path());
  auto thickness = float_texture(*node, "thickness", 0, 0, 20000);
  EXPECT_FLOAT_EQ(thickness->eval_float(at_uv(0.1f, 0.5f)), 250.0f);
  EXPECT_FLOAT_EQ(thickness->eval_float(at_uv(0.9f, 0.5f)), 700.0f);
  EXPECT_FLOAT_EQ(thickness->max_value(), 700.0f);
  const std::string range = error_of([&] { float_texture(*node, "thickness", 0, 0, 500); });
  EXPECT_NE(range.find("outside the allowed"), std::string::npos) << range;
}

TEST(Bitmap, BadTexelsAreRefusedNamingTheTexel) {
  RgbImage img;
  img.width = 2, img.height = 2;
  img.pixels.assign(12, 0.5f);
  img.pixels[3 * 3 + 1] = 1.5f;  // texel (1, 1), green
  write_exr((folder() / "bright.exr").string(), img);
  const std::string bright = reflectance_error("bright.exr", "");
  EXPECT_NE(bright.find("scene.xml:2"), std::string::npos) << bright;
  EXPECT_NE(bright.find("'filename'"), std::string::npos) << bright;
  EXPECT_NE(bright.find("texel (1, 1)"), std::string::npos) << bright;
  EXPECT_NE(bright.find("outside [0, 1]"), std::string::npos) << bright;
  img.pixels[3 * 3 + 1] = 0.5f;
  img.pixels[3 * 2 + 0] = std::numeric_limits<float>::quiet_NaN();  // texel (0, 1)
  write_exr((folder() / "nan.exr").string(), img);
  const std::string nan = reflectance_error("nan.exr", "");
  EXPECT_NE(nan.find("texel (0, 1)"), std::string::npos) << nan;
  EXPECT_NE(nan.find("not finite"), std::string::npos) << nan;
}

TEST(Bitmap, FileErrorsNameFileLineAndParameter) {
  const std::string missing = reflectance_error("nothere.png", "");
  EXPECT_NE(missing.find("scene.xml:2"), std::string::npos) << missing;
  EXPECT_NE(missing.find("filename"), std::string::npos) << missing;
  EXPECT_NE(missing.find("nothere.png"), std::string::npos) << missing;

  const std::string outside = reflectance_error("../outside.png", "");
  EXPECT_NE(outside.find("scene.xml:2"), std::string::npos) << outside;
  EXPECT_NE(outside.find("filename"), std::string::npos) << outside;

  // A PNG signature and header followed by a corrupt stream, and one cut short.
  std::vector<uint8_t> png = test::encode_png(4, 2, 1, 8, kCodes);
  std::vector<uint8_t> corrupt = png;
  for (size_t i = 41; i < corrupt.size() - 12; ++i) corrupt[i] ^= 0x5a;
  test::write_bytes((folder() / "corrupt.png").string(), corrupt);
  const std::string bad = reflectance_error("corrupt.png", "");
  std::cout << "corrupt PNG: " << bad << "\n" << "outside: " << outside << "\n";
  EXPECT_NE(bad.find("scene.xml:2"), std::string::npos) << bad;
  EXPECT_NE(bad.find("'filename'"), std::string::npos) << bad;
  EXPECT_NE(bad.find("PNG"), std::string::npos) << bad;
  test::write_bytes((folder() / "short.png").string(), std::vector<uint8_t>(png.begin(), png.begin() + 40));
  EXPECT_NE(reflectance_error("short.png", "").find("PNG"), std::string::npos);

  test::write_bytes((folder() / "photo.jpg").string(), {0xff, 0xd8, 0xff, 0xe0, 0, 0x10, 'J', 'F', 'I', 'F'});
  const std::string jpeg = reflectance_error("photo.jpg", "");
  EXPECT_NE(jpeg.find("scene.xml:2"), std::string::npos) << jpeg;
  EXPECT_NE(jpeg.find("JPEG"), std::string::npos) << jpeg;
  test::write_bytes((folder() / "text.png").string(), {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'});
  EXPECT_NE(reflectance_error("text.png", "").find("not a PNG, JPEG, OpenEXR, BMP or Radiance HDR file"), std::string::npos);
}

// JPEGs made with libjpeg-turbo 2.1.5's cjpeg (tests/data/README.md): 16 × 16 in four uniform
// 8 × 8 quadrants, and the same in grey. The codes are djpeg's decoding of the same files.
TEST(Bitmap, JpegTexelsMatchDjpeg) {
  const std::string dir = std::string(SPECTRA_TEST_DATA_DIR) + "/textures/";
  const BitmapData rgb = load_bitmap_file(dir + "quadrants_16x16.jpg", InputLimits{});
  ASSERT_EQ(rgb.width, 16);
  ASSERT_EQ(rgb.height, 16);
  ASSERT_EQ(rgb.channels, 3);
  EXPECT_TRUE(rgb.srgb_encoded);
  const struct {
    int x, y, r, g, b;
  } djpeg[] = {{3, 3, 200, 100, 50}, {12, 3, 30, 160, 220}, {3, 12, 90, 90, 90}, {12, 12, 251, 240, 10}};
  for (const auto& p : djpeg) {
    EXPECT_NEAR(rgb.at(p.x, p.y, 0) * 255, p.r, 1.01) << p.x << ", " << p.y;
    EXPECT_NEAR(rgb.at(p.x, p.y, 1) * 255, p.g, 1.01) << p.x << ", " << p.y;
    EXPECT_NEAR(rgb.at(p.x, p.y, 2) * 255, p.b, 1.01) << p.x << ", " << p.y;
  }
  const BitmapData grey = load_bitmap_file(dir + "quadrants_grey_16x16.jpg", InputLimits{});
  ASSERT_EQ(grey.channels, 1);
  const int codes[4] = {124, 128, 90, 217};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(grey.at(djpeg[i].x, djpeg[i].y, 0) * 255, codes[i], 1.01) << i;
  // Cut short, libjpeg would fill the rest with grey: refused instead.
  std::ifstream in(dir + "quadrants_16x16.jpg", std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(bytes.size() / 2);
  test::write_bytes((folder() / "cut.jpg").string(), bytes);
  try {
    load_bitmap_file((folder() / "cut.jpg").string(), InputLimits{});
    ADD_FAILURE() << "a truncated JPEG loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("JPEG"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cut.jpg"), std::string::npos) << e.what();
  }
}

// A 24-bit BMP written here by the format's definition (BITMAPFILEHEADER, BITMAPINFOHEADER,
// rows of BGR bottom-up, each padded to 4 bytes): its codes come back top row first, as RGB.
std::vector<uint8_t> bmp_24bit(int w, int h, const std::vector<uint8_t>& rgb_top_down) {
  const int row = (3 * w + 3) / 4 * 4;
  const uint32_t size = 54 + uint32_t(row * h);
  std::vector<uint8_t> b(size, 0);
  const auto u32 = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + i] = uint8_t(v >> (8 * i));
  };
  b[0] = 'B', b[1] = 'M';
  u32(2, size), u32(10, 54), u32(14, 40), u32(18, uint32_t(w)), u32(22, uint32_t(h));
  b[26] = 1, b[28] = 24;  // planes, bits per pixel; no compression
  u32(34, uint32_t(row * h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) b[54 + size_t(h - 1 - y) * row + 3 * x + (2 - c)] = rgb_top_down[(size_t(y) * w + x) * 3 + c];
  return b;
}

TEST(Bitmap, BmpTexelsAreItsCodesTopRowFirst) {
  const std::vector<uint8_t> codes = {255, 0, 0, 0, 128, 0, 10, 20, 30, 200, 100, 50, 1, 2, 3, 90, 90, 90};
  test::write_bytes((folder() / "three_by_two.bmp").string(), bmp_24bit(3, 2, codes));
  const BitmapData d = load_bitmap_file((folder() / "three_by_two.bmp").string(), InputLimits{});
  ASSERT_EQ(d.width, 3);
  ASSERT_EQ(d.height, 2);
  ASSERT_EQ(d.channels, 3);
  EXPECT_TRUE(d.srgb_encoded);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(d.at(x, y, c) * 255.0f, float(codes[(size_t(y) * 3 + x) * 3 + c])) << x << y << c;
  // Cut short, and a header declaring more texels than the limit: refused, naming the file.
  std::vector<uint8_t> cut = bmp_24bit(3, 2, codes);
  cut.resize(40);
  test::write_bytes((folder() / "cut.bmp").string(), cut);
  EXPECT_THROW(load_bitmap_file((folder() / "cut.bmp").string(), InputLimits{}), std::runtime_error);
  std::vector<uint8_t> short_texels = bmp_24bit(3, 2, codes);
  short_texels.resize(short_texels.size() - 4);  // stb would fill the missing texels with black
  test::write_bytes((folder() / "short.bmp").string(), short_texels);
  EXPECT_THROW(load_bitmap_file((folder() / "short.bmp").string(), InputLimits{}), std::runtime_error);
  InputLimits small;
  small.max_image_texels = 5;
  try {
    load_bitmap_file((folder() / "three_by_two.bmp").string(), small);
    ADD_FAILURE() << "6 texels loaded under a limit of 5";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("max_image_texels"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("three_by_two.bmp"), std::string::npos) << e.what();
  }
}

// A Radiance HDR file in its flat (not run-length) form, as the format defines it: a "#?RADIANCE"
// header, a blank line, "-Y h +X w", then four bytes per texel, mantissas R, G, B and a shared
// exponent E, top row first. A texel decodes to m · 2^(E − 136) (Walter's rgbe.c; Ward's
// original adds half a code, 0.2% at these values).
TEST(Bitmap, RadianceHdrTexelsAreMantissasTimesTheirExponent) {
  std::string bytes = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 2\n";
  const uint8_t texels[8] = {128, 64, 32, 129, 200, 100, 10, 140};
  bytes.append(reinterpret_cast<const char*>(texels), sizeof texels);
  test::write_bytes((folder() / "sky.hdr").string(), std::vector<uint8_t>(bytes.begin(), bytes.end()));
  const BitmapData d = load_bitmap_file((folder() / "sky.hdr").string(), InputLimits{});
  ASSERT_EQ(d.width, 2);
  ASSERT_EQ(d.height, 1);
  ASSERT_EQ(d.channels, 3);
  EXPECT_FALSE(d.srgb_encoded);
  for (int x = 0; x < 2; ++x)
    for (int c = 0; c < 3; ++c)
      EXPECT_FLOAT_EQ(d.at(x, 0, c), std::ldexp(float(texels[4 * x + c]), int(texels[4 * x + 3]) - 136)) << x << c;
  test::write_bytes((folder() / "cut.hdr").string(), std::vector<uint8_t>(bytes.begin(), bytes.end() - 5));
  EXPECT_THROW(load_bitmap_file((folder() / "cut.hdr").string(), InputLimits{}), std::runtime_error);
  // A width that is not a number reads as 0 (found by bmp_hdr_fuzzer): an image with no texels
  // is refused, not returned empty.
  std::string no_width = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X ANC2\n";
  no_width.append(reinterpret_cast<const char*>(texels), sizeof texels);
  test::write_bytes((folder() / "no_width.hdr").string(), std::vector<uint8_t>(no_width.begin(), no_width.end()));
  EXPECT_THROW(load_bitmap_file((folder() / "no_width.hdr").string(), InputLimits{}), std::runtime_error);
  // stb_image loops for ever on a run-length literal of length 0, which a truncated file (padded
  // with zeros) also holds (found by bmp_hdr_fuzzer as a timeout): refused before it decodes.
  std::string zero_run = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 8\n";
  for (uint8_t c : {2, 2, 0, 8, 0}) zero_run.push_back(char(c));
  test::write_bytes((folder() / "zero_run.hdr").string(), std::vector<uint8_t>(zero_run.begin(), zero_run.end()));
  EXPECT_THROW(load_bitmap_file((folder() / "zero_run.hdr").string(), InputLimits{}), std::runtime_error);
}

TEST(Bitmap, ParameterErrors) {
  write_png("rgb.png", 1, 1, 3, 8, {10, 20, 30});
  const std::string filter = reflectance_error("rgb.png", R"(
      <string name="filter_type" value="trilinear"/>)");
  EXPECT_NE(filter.find("scene.xml:3"), std::string::npos) << filter;
  EXPECT_NE(filter.find("'filter_type'"), std::string::npos) << filter;
  const std::string wrap = reflectance_error("rgb.png", R"(
      <string name="wrap_mode" value="tile"/>)");
  EXPECT_NE(wrap.find("scene.xml:3"), std::string::npos) << wrap;
  EXPECT_NE(wrap.find("'wrap_mode'"), std::string::npos) << wrap;
  // Mitsuba's two refusals: a raw RGB reflectance, and an sRGB colour read as a scalar.
  EXPECT_NE(reflectance_error("rgb.png", R"(<boolean name="raw" value="true"/>)").find("raw"), std::string::npos);
  auto node = first_node(R"(<bsdf type="thinfilm"><texture type="bitmap" name="thickness">
      <string name="filename" value="rgb.png"/></texture></bsdf>)", scene_path());
  EXPECT_NE(error_of([&] { float_texture(*node, "thickness", 0); }).find("raw = true"), std::string::npos);
  // With raw = true the luminance of the stored values is the scalar.
  auto raw = first_node(R"(<bsdf type="thinfilm"><texture type="bitmap" name="thickness">
      <string name="filename" value="rgb.png"/><boolean name="raw" value="true"/></texture></bsdf>)", scene_path());
  EXPECT_NEAR(float_texture(*raw, "thickness", 0)->eval_float(at_uv(0.5f, 0.5f)),
              (0.2126f * 10 + 0.7152f * 20 + 0.0722f * 30) / 255.0f, 1e-6f);
}

// The bitmap on a rectangle under a uniform D65 sky: each texel's quadrant shows ρ·L. Texel
// (0, 0), the top left of the image, holds uv ∈ [0, ½]², which is world x < 0, y < 0 on the
// rectangle: the bottom left of the camera's view (see CheckerboardPlaneUnderSkyShowsEachAlbedo).
TEST(TexturedDiffuse, BitmapPlaneUnderSkyShowsEachTexel) {
  write_png("quad.png", 2, 2, 1, 8, {51, 102, 153, 204});  // raw: 0.2, 0.4, 0.6, 0.8
  const std::string xml = R"(<scene version="3.0.0">)" + test::sensor_16px("22", "0, 0, 5", "0, 0, 0") + R"(
    <emitter type="constant"><spectrum name="radiance" type="d65"/></emitter>
    <shape type="rectangle">)" + bitmap::diffuse_with("quad.png", R"(<string name="filter_type" value="nearest"/>
      <boolean name="raw" value="true"/>)") + R"(</shape></scene>)";
  const RenderResult r = render(*build_scene(parse_scene_description(xml, scene_path())), {});
  auto quadrant = [&](int x0, int y0) {
    double sum = 0;
    for (int y = y0; y < y0 + 8; ++y)
      for (int x = x0; x < x0 + 8; ++x) sum += r.image.at(x, y).y / 64.0;
    return sum;
  };
  // Image quadrants (left/right, top/bottom) ↔ texels: bottom left (0, 0), bottom right (1, 0),
  // top left (0, 1), top right (1, 1).
  EXPECT_NEAR(quadrant(0, 8), 0.2, 0.004);
  EXPECT_NEAR(quadrant(8, 8), 0.4, 0.008);
  EXPECT_NEAR(quadrant(0, 0), 0.6, 0.012);
  EXPECT_NEAR(quadrant(8, 0), 0.8, 0.016);
}

}  // namespace bitmap

}  // namespace
}  // namespace spectra
