// The `envmap` emitter: Mitsuba 3's direction ↔ texel convention at hand-computed directions,
// a chi-square test of its direction sampling against its pdf (with a control that must fail),
// the pdf's integral over the sphere by independent quadrature, a white furnace, a diffuse plane
// against the irradiance integrated over the map's texels, linearity with an area light, and the
// bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>

#include "chi2.h"
#include "png_bytes.h"
#include "render_helpers.h"
#include "spectra/emitters/emitter.h"
#include "spectra/color/spectrum.h"
#include "spectra/textures/bitmap_file.h"
#include "temp_folder.h"

namespace spectra {
namespace {

namespace fs = std::filesystem;

constexpr double kPiD = 3.14159265358979323846;

const fs::path& folder() {
  static const test::TempFolder dir("spectra_envmap_test");
  return dir.path();
}
std::string scene_path() { return (folder() / "scene.xml").string(); }

BitmapData rgb_map(int w, int h, Vec3 fill) {
  BitmapData d;
  d.width = w, d.height = h, d.channels = 3;
  d.texels.resize(size_t(w) * h * 3);
  for (size_t i = 0; i < size_t(w) * h; ++i) d.texels[3 * i] = fill.x, d.texels[3 * i + 1] = fill.y, d.texels[3 * i + 2] = fill.z;
  return d;
}
void set(BitmapData& d, int x, int y, Vec3 v) {
  float* p = &d.texels[(size_t(y) * d.width + x) * 3];
  p[0] = v.x, p[1] = v.y, p[2] = v.z;
}
Vec3 get(const BitmapData& d, int x, int y) {
  const float* p = &d.texels[(size_t(y) * d.width + x) * 3];
  return {p[0], p[1], p[2]};
}
void write_map(const std::string& name, const BitmapData& d) {
  RgbImage img;
  img.width = d.width, img.height = d.height, img.pixels = d.texels;
  write_exr((folder() / name).string(), img);
}

// Mitsuba 3's latitude–longitude convention, stated here on its own: θ = π v, φ = 2π u,
// local d = (sin φ sin θ, cos θ, −cos φ sin θ).
Vec3 direction_of(double u, double v) {
  const double theta = kPiD * v, phi = 2 * kPiD * u;
  return Vec3(float(std::sin(phi) * std::sin(theta)), float(std::cos(theta)), float(-std::cos(phi) * std::sin(theta)));
}

SampledWavelengths wavelengths(float u = 0.37f) { return SampledWavelengths::sample(u); }

// A grey radiance g as an envmap gives it: g·D65 (unit luminance), at the hero wavelengths.
void expect_grey(const SampledSpectrum& s, float g, const SampledWavelengths& w, const char* what) {
  const auto d65 = make_d65_spectrum(1.0f);
  for (int i = 0; i < kNumWavelengths; ++i)
    EXPECT_NEAR(s[i], g * d65->eval(w.lambda_nm(i)), 2e-4f * g * d65->eval(w.lambda_nm(i)) + 1e-6f)
        << what << " at " << w.lambda_nm(i) << " nm";
}

TEST(Envmap, TexelsSitWhereMitsubaPutsThem) {
  // 16 × 9: columns at u = (x + ½)/16, rows at v = y/8 (row 0 the zenith, row 8 the nadir).
  BitmapData m = rgb_map(16, 9, {0.1f, 0.1f, 0.1f});
  for (int x = 0; x < 16; ++x) set(m, x, 0, {3, 3, 3}), set(m, x, 8, {0.5f, 0.5f, 0.5f});
  set(m, 0, 4, {1, 1, 1});
  set(m, 15, 4, {2, 2, 2});
  set(m, 3, 4, {4, 4, 4});
  set(m, 4, 4, {6, 6, 6});
  const Vec3 bright = {40, 20, 10};
  set(m, 5, 3, bright);
  auto env = make_envmap_emitter(m, 1.0f, Transform(), "m");
  const SampledWavelengths w = wavelengths();
  expect_grey(env->eval_environment({0, 1, 0}, w), 3.0f, w, "zenith (+y) = row 0");
  expect_grey(env->eval_environment({0, -1, 0}, w), 0.5f, w, "nadir (−y) = row 8");
  // −z: φ = 0, u = 0, half a texel left of column 0's centre, on row 4 (v = ½): columns 15 and 0.
  expect_grey(env->eval_environment({0, 0, -1}, w), 1.5f, w, "−z");
  // +x: φ = π/2, u = ¼ = 4/16, between the centres of columns 3 and 4.
  expect_grey(env->eval_environment({1, 0, 0}, w), 5.0f, w, "+x");
  // At the centre of texel (5, 3) the radiance is that texel's rgb illuminant (rgb × D65).
  const Vec3 d = direction_of(5.5 / 16, 3.0 / 8);
  const auto expected = make_rgb_illuminant_spectrum(bright);
  for (float u : {0.0f, 0.3f, 0.8f}) {
    const SampledWavelengths wl = wavelengths(u);
    const SampledSpectrum got = env->eval_environment(d, wl);
    for (int i = 0; i < kNumWavelengths; ++i)
      EXPECT_NEAR(got[i], expected->eval(wl.lambda_nm(i)), 1e-3f * expected->eval(wl.lambda_nm(i))) << wl.lambda_nm(i);
  }
  // to_world rotates the map and scale multiplies it: a 90° turn about +y takes local +x to
  // world −z.
  auto turned = make_envmap_emitter(m, 2.0f, Transform::rotate({0, 1, 0}, 90), "m");
  expect_grey(turned->eval_environment({0, 0, -1}, w), 10.0f, w, "rotated +x, scale 2");
  // A degenerate direction reads some texel and stays finite.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(env->eval_environment({nan, nan, nan}, w).is_finite());
  EXPECT_TRUE(env->eval_environment({0, 0, 0}, w).is_finite());
  EXPECT_EQ(env->pdf(Vec3(), nullptr, {nan, 0, 0}), 0.0f);
}

// A map with a smooth gradient, a bright patch, a black band and a colourful texel.
BitmapData busy_map(int w, int h) {
  BitmapData m = rgb_map(w, h, {0, 0, 0});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float g = 0.3f + float(x) / w + 0.25f * std::sin(float(y));
      set(m, x, y, {g, 0.5f * g, 0.8f});
    }
  for (int x = 0; x < w; ++x) set(m, x, h / 2 + 1, {0, 0, 0});  // no light at all in this band
  set(m, w / 3, h / 4, {80, 60, 40});
  set(m, w / 3 + 1, h / 4, {40, 30, 20});
  return m;
}

TEST(Envmap, DirectionSamplingFollowsThePdf) {
  const BitmapData m = busy_map(32, 16);
  const Transform to_world = Transform::rotate({1, 1, 0}, 35);
  auto env = make_envmap_emitter(m, 1.0f, to_world, "busy");
  auto other = make_envmap_emitter(m, 1.0f, Transform::rotate({1, 1, 0}, 55), "busy, rotated otherwise");
  const SampledWavelengths w = wavelengths();
  const Vec3 ref(0.3f, -0.2f, 1.0f);
  auto sample = [&](Vec2 u, float) -> std::optional<Vec3> {
    auto s = env->sample(ref, u, w);
    if (!s) return std::nullopt;
    EXPECT_NEAR(s->pdf, env->pdf(ref, nullptr, s->wi), 1e-3f * s->pdf);
    EXPECT_TRUE(s->radiance.is_finite());
    return s->wi;
  };
  test::Chi2Options o;
  o.cos_theta_bins = 20;
  o.phi_bins = 40;
  o.test_count = 1;
  o.integration_eps = 1e-7;
  o.expected_integral = 1.0;
  o.integral_tolerance = 2e-3;
  const auto r = test::chi2_test(sample, [&](Vec3 d) { return double(env->pdf(ref, nullptr, d)); }, 400000, o);
  std::cout << r.report;
  EXPECT_TRUE(r.passed) << r.report;
  // Control: the same samples against the pdf of the map turned by 55° instead must be rejected.
  const auto wrong = test::chi2_test(sample, [&](Vec3 d) { return double(other->pdf(ref, nullptr, d)); }, 400000, o);
  std::cout << "control: p = " << wrong.p_value << ", " << wrong.failure << "\n";
  EXPECT_FALSE(wrong.passed);
}

TEST(Envmap, PdfIntegratesToOneOverTheSphere) {
  // Midpoint rule over (θ, φ) with dω = sin θ dθ dφ, on a map that is not 2:1.
  for (auto [w, h] : {std::pair{32, 16}, std::pair{10, 7}}) {
    auto env = make_envmap_emitter(busy_map(w, h), 1.0f, Transform::rotate({0, 0, 1}, 20), "busy");
    const int nt = 1200, np = 2400;
    double integral = 0;
    for (int i = 0; i < nt; ++i) {
      const double theta = (i + 0.5) * kPiD / nt;
      for (int j = 0; j < np; ++j) {
        const double phi = (j + 0.5) * 2 * kPiD / np;
        const Vec3 d(float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)), float(std::cos(theta)));
        integral += env->pdf(Vec3(), nullptr, d) * std::sin(theta) * (kPiD / nt) * (2 * kPiD / np);
      }
    }
    std::cout << w << " × " << h << ": ∫ pdf dω = " << integral << "\n";
    EXPECT_NEAR(integral, 1.0, 2e-3) << w << " × " << h;
  }
}

TEST(Envmap, WhiteFurnaceLikeTheConstantEmitter) {
  {
    auto env = make_envmap_emitter(rgb_map(64, 32, {1, 1, 1}), 1.0f, Transform(), "white");
    const SampledWavelengths w = wavelengths();
    expect_grey(env->eval_environment({0.2f, 0.3f, -0.93f}, w), 1.0f, w, "white map");
  }
  write_map("white.exr", rgb_map(64, 32, {1, 1, 1}));
  const std::string sky = R"(<emitter type="envmap"><string name="filename" value="white.exr"/></emitter>)";
  const test::SkyFurnace f = test::sphere_under_sky(R"(<bsdf type="diffuse"><float name="reflectance" value="0.7"/></bsdf>)",
                                                    false, 6, sky, scene_path());
  // rgb (1, 1, 1) × D65 is the constant emitter's unit-luminance D65 sky: the pixels that see
  // the sky get the same radiance at the same wavelengths, so they agree to rounding.
  const test::SkyFurnace reference = test::sphere_under_sky(R"(<bsdf type="diffuse"><float name="reflectance" value="0.7"/></bsdf>)", false);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(f.corners[c], reference.corners[c], 1e-4) << c;
    EXPECT_NEAR(f.corners[c], 1.0, 0.025) << c;  // spectral noise of 16 pixels at 64 spp
    EXPECT_NEAR(f.centre[c], 0.7 * f.corners[c], 0.02 * 0.7) << c;
  }
  EXPECT_EQ(f.invalid_samples, 0);
}

// The linear-sRGB radiance of the map in local direction of (u, v), interpolated as Mitsuba's
// layout prescribes (columns periodic at (x + ½)/W, rows at y/(H − 1)), in double.
struct MapRgb {
  const BitmapData& m;
  double channel(double u, double v, int c) const {
    const int w = m.width, h = m.height;
    const double x = u * w - 0.5, y = v * (h - 1);
    const int x0 = int(std::floor(x)), y0 = std::min(int(std::floor(y)), h - 2);
    const double tx = x - x0, ty = y - y0;
    auto at = [&](int xi, int yi) { return double(get(m, ((xi % w) + w) % w, yi)[c]); };
    return (1 - ty) * ((1 - tx) * at(x0, y0) + tx * at(x0 + 1, y0)) + ty * ((1 - tx) * at(x0, y0 + 1) + tx * at(x0 + 1, y0 + 1));
  }
};

// Irradiance on a surface of normal n (world) under the map: ∫ L(ω) max(0, n·ω) dω, as a sum over
// the map's cells in (u, v) with dω = 2π² sin(π v) du dv and 12 × 12 midpoints per cell.
Vec3 irradiance(const BitmapData& m, const Transform& to_world, Vec3 n, bool flip_v = false) {
  const MapRgb map{m};
  const int su = m.width * 12, sv = (m.height - 1) * 12;
  double e[3] = {0, 0, 0};
  for (int j = 0; j < sv; ++j) {
    const double v = (j + 0.5) / sv;
    for (int i = 0; i < su; ++i) {
      const double u = (i + 0.5) / su;
      const Vec3 d = to_world.apply_vector(direction_of(u, v));
      const double cosine = dot(d, n);
      if (cosine <= 0) continue;
      const double weight = cosine * 2 * kPiD * kPiD * std::sin(kPiD * v) / (double(su) * sv);
      for (int c = 0; c < 3; ++c) e[c] += weight * map.channel(u, flip_v ? 1 - v : v, c);
    }
  }
  return {float(e[0]), float(e[1]), float(e[2])};
}

// A large diffuse plane (normal +y) seen from above by a 16 × 16 camera at 256 spp, under the
// map `file` rotated by `rotate_x_degrees` about x; plus optional extra XML (an area light).
// `integrator` names the integrator and `plane_scale` the plane's half-width.
std::string plane_scene(const std::string& env_xml, const std::string& extra = "", const std::string& integrator = "path",
                        const std::string& plane_scale = "20") {
  return R"(<scene version="3.0.0"><integrator type=")" + integrator + R"("><integer name="max_depth" value="2"/></integrator>
    <sensor type="perspective"><float name="fov" value="20"/>
      <transform name="to_world"><lookat origin="0.3, 4, 1" target="0, 0, 0" up="0, 1, 0"/></transform>
      <sampler type="independent"><integer name="sample_count" value="256"/></sampler>
      <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/><rfilter type="box"/></film>
    </sensor>)" + env_xml + extra + R"(
    <shape type="rectangle"><transform name="to_world"><scale value=")" + plane_scale + R"("/><rotate x="1" angle="-90"/></transform>
      <bsdf type="diffuse"><float name="reflectance" value="0.6"/></bsdf></shape></scene>)";
}

Vec3 mean_rgb(const RenderResult& r) {
  return {float(test::mean_channel(r.image, 0)), float(test::mean_channel(r.image, 1)), float(test::mean_channel(r.image, 2))};
}

TEST(Envmap, DiffusePlaneMatchesTheIntegratedIrradiance) {
  const BitmapData m = busy_map(32, 16);
  write_map("busy.exr", m);
  const std::string env = R"(<emitter type="envmap"><string name="filename" value="busy.exr"/>
      <transform name="to_world"><rotate x="1" angle="30"/></transform></emitter>)";
  const RenderResult r = render(*build_scene(parse_scene_description(plane_scene(env), scene_path())), {});
  const Vec3 got = mean_rgb(r);
  const Transform to_world = Transform::rotate({1, 0, 0}, 30);
  // A Lambertian surface of albedo ρ reflects L = ρ E / π.
  const Vec3 expected = irradiance(m, to_world, {0, 1, 0}) * float(0.6 / kPiD);
  const Vec3 flipped = irradiance(m, to_world, {0, 1, 0}, true) * float(0.6 / kPiD);
  std::cout << "plane: rendered " << got.x << ", " << got.y << ", " << got.z << "; quadrature " << expected.x << ", "
            << expected.y << ", " << expected.z << "; with the map upside down " << flipped.x << ", " << flipped.y
            << ", " << flipped.z << "\n";
  for (int c = 0; c < 3; ++c) {
    // 65536 samples (~0.5% noise) and the rgb → spectrum → rgb round trip of the upsampling.
    EXPECT_NEAR(got[c], expected[c], 0.025 * expected[c]) << c;
    // Control: the wrong orientation is far off, so the agreement above means something.
    EXPECT_GT(std::fabs(flipped[c] - expected[c]), 0.15 * expected[c]) << c;
  }
  EXPECT_EQ(r.stats.invalid_samples, 0);
}

RenderSettings spp_1024() {
  RenderSettings s;
  s.spp = 1024;  // the mean's noise is ~0.7% (a busy map: the light paths' weights vary)
  return s;
}

TEST(Envmap, ParticlesFromTheMapGiveTheIntegratedIrradianceToo) {
  // The particle tracer launches its light paths by the map's importance sampling from the scene's
  // bounding disk (emitted_ray.h): the plane must show the same ρ E / π. A plane of half-width 1
  // fills the view, so that most light paths that meet it land in the image.
  const BitmapData m = busy_map(32, 16);
  write_map("busy.exr", m);
  const std::string env = R"(<emitter type="envmap"><string name="filename" value="busy.exr"/>
      <transform name="to_world"><rotate x="1" angle="30"/></transform></emitter>)";
  const RenderResult r =
      render(*build_scene(parse_scene_description(plane_scene(env, "", "ptracer", "1"), scene_path())), spp_1024());
  const Vec3 got = mean_rgb(r);
  const Vec3 expected = irradiance(m, Transform::rotate({1, 0, 0}, 30), {0, 1, 0}) * float(0.6 / kPiD);
  std::cout << "ptracer plane: rendered " << got.x << ", " << got.y << ", " << got.z << "; quadrature " << expected.x
            << ", " << expected.y << ", " << expected.z << "\n";
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 0.03 * expected[c]) << c;
  EXPECT_EQ(r.stats.invalid_samples, 0);
}

TEST(Envmap, WithAnAreaLightTheContributionsAdd) {
  const BitmapData m = busy_map(32, 16);
  write_map("busy.exr", m);
  const std::string env = R"(<emitter type="envmap"><string name="filename" value="busy.exr"/></emitter>)";
  // A black rectangle above the plane, emitting or not: it shades the map equally in every run,
  // so the image with both lights is the sum of the images with each.
  auto light = [](bool emitting) {
    return std::string(R"(<shape type="rectangle"><transform name="to_world"><rotate x="1" angle="90"/>
      <translate x="2" y="2" z="0"/></transform><bsdf type="diffuse"><float name="reflectance" value="0"/></bsdf>)") +
           (emitting ? R"(<emitter type="area"><rgb name="radiance" value="10, 8, 6"/></emitter>)" : "") + "</shape>";
  };
  auto run = [&](const std::string& xml) {
    return mean_rgb(render(*build_scene(parse_scene_description(xml, scene_path())), {}));
  };
  const Vec3 both = run(plane_scene(env, light(true))), env_only = run(plane_scene(env, light(false))),
             area_only = run(plane_scene("", light(true)));
  std::cout << "both " << both.x << ", env " << env_only.x << ", area " << area_only.x << " (red)\n";
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(area_only[c], 0.1f * env_only[c]) << c;  // both lights matter
    EXPECT_NEAR(both[c], env_only[c] + area_only[c], 0.03 * (env_only[c] + area_only[c])) << c;
  }
}

std::string env_error(const std::string& params) {
  return test::build_error(R"(<scene version="3.0.0">)" + test::sensor_16px("30", "0,0,5", "0,0,0") +
                           R"(<emitter type="envmap">)" + params + "</emitter></scene>");
}

std::string env_error_at(const std::string& params) {
  try {
    build_scene(parse_scene_description(R"(<scene version="3.0.0">)" + test::sensor_16px("30", "0,0,5", "0,0,0") +
                                            R"(<emitter type="envmap">)" + params + "</emitter></scene>",
                                        scene_path()));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Envmap, BadInputsAreRefusedNamingFileAndTexel) {
  const std::string missing = env_error_at(R"(
      <string name="filename" value="none.exr"/>)");
  EXPECT_NE(missing.find("scene.xml:6"), std::string::npos) << missing;
  EXPECT_NE(missing.find("'filename'"), std::string::npos) << missing;

  BitmapData m = rgb_map(8, 4, {1, 1, 1});
  set(m, 6, 2, {1, std::numeric_limits<float>::quiet_NaN(), 1});
  write_map("nan.exr", m);
  const std::string nan = env_error_at(R"(
      <string name="filename" value="nan.exr"/>)");
  EXPECT_NE(nan.find("scene.xml:6"), std::string::npos) << nan;
  EXPECT_NE(nan.find("nan.exr"), std::string::npos) << nan;
  EXPECT_NE(nan.find("texel (6, 2)"), std::string::npos) << nan;
  EXPECT_NE(nan.find("not finite"), std::string::npos) << nan;
  set(m, 6, 2, {1, 1, 1});
  set(m, 1, 3, {-0.5f, 1, 1});
  write_map("negative.exr", m);
  const std::string negative = env_error_at(R"(<string name="filename" value="negative.exr"/>)");
  EXPECT_NE(negative.find("texel (1, 3)"), std::string::npos) << negative;
  EXPECT_NE(negative.find("negative"), std::string::npos) << negative;

  write_map("tiny.exr", rgb_map(2, 2, {1, 1, 1}));
  EXPECT_NE(env_error_at(R"(<string name="filename" value="tiny.exr"/>)").find("at least 2 × 3"), std::string::npos);

  write_map("ok.exr", rgb_map(8, 4, {1, 1, 1}));
  const std::string scaled = env_error_at(R"(<string name="filename" value="ok.exr"/>
      <transform name="to_world"><scale value="2"/></transform>)");
  EXPECT_NE(scaled.find("scene.xml:6"), std::string::npos) << scaled;
  EXPECT_NE(scaled.find("rotation"), std::string::npos) << scaled;
  EXPECT_NE(env_error_at(R"(<string name="filename" value="ok.exr"/><float name="scale" value="-1"/>)").find("scale"),
            std::string::npos);

  // A finite texel times a finite scale can still overflow a path sample to Inf and NaN:
  // refused above kMaxEmittedValue, naming the texel.
  const std::string bright = env_error_at(R"(<string name="filename" value="ok.exr"/><float name="scale" value="1e20"/>)");
  EXPECT_NE(bright.find("texel (0, 0) = (1, 1, 1) times scale 1e+20 emits more than the largest radiance allowed"),
            std::string::npos) << bright;
  set(m, 1, 3, {3e38f, 1, 1});
  write_map("bright.exr", m);
  EXPECT_NE(env_error_at(R"(<string name="filename" value="bright.exr"/>)").find("texel (1, 3)"), std::string::npos);
  EXPECT_EQ(env_error_at(R"(<string name="filename" value="ok.exr"/><float name="scale" value="1e15"/>)"), "(no error)");

  // A PNG header announcing 20000 × 20000 texels is refused before anything is allocated.
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> ihdr;
  test::put_be32(ihdr, 20000);
  test::put_be32(ihdr, 20000);
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});
  test::put_chunk(png, "IHDR", ihdr);
  test::put_chunk(png, "IDAT", {0x78, 0x01, 0, 0, 0});
  test::put_chunk(png, "IEND", {});
  test::write_bytes((folder() / "huge.png").string(), png);
  const std::string huge = env_error_at(R"(<string name="filename" value="huge.png"/>)");
  EXPECT_NE(huge.find("exceeds the limit"), std::string::npos) << huge;

  // Attached to a shape.
  const std::string on_shape = test::build_error(R"(<scene version="3.0.0">)" + test::sensor_16px("30", "0,0,5", "0,0,0") +
                                                 R"(<shape type="sphere"><emitter type="envmap"/></shape></scene>)");
  EXPECT_NE(on_shape.find("cannot be attached to a shape"), std::string::npos) << on_shape;
}

TEST(Envmap, NonLatLongAspectWarnsAndPngMapsAreDecoded) {
  // 4 × 4 PNG of sRGB code 188 (linear 0.5029): not 2:1, so a warning; the radiance is decoded.
  std::vector<uint32_t> codes(4 * 4 * 3, 188);
  test::write_bytes((folder() / "square.png").string(), test::encode_png(4, 4, 3, 8, codes));
  const auto scene = build_scene(parse_scene_description(
      R"(<scene version="3.0.0">)" + test::sensor_16px("30", "0,0,5", "0,0,0") +
          R"(<emitter type="envmap"><string name="filename" value="square.png"/></emitter></scene>)",
      scene_path()));
  ASSERT_EQ(scene->warnings.size(), 1u);
  EXPECT_NE(scene->warnings[0].find("2:1"), std::string::npos) << scene->warnings[0];
  EXPECT_NE(scene->warnings[0].find("scene.xml:5"), std::string::npos) << scene->warnings[0];
  const SampledWavelengths w = wavelengths();
  const double linear = std::pow((188 / 255.0 + 0.055) / 1.055, 2.4);
  expect_grey(scene->environment_emitters().at(0)->eval_environment({0.3f, 0.5f, -0.8f}, w), float(linear), w, "png");
}

}  // namespace
}  // namespace spectra
