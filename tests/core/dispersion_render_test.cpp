// Whole renders through dispersive glass (SCHOTT N-SF11 via "glass:sf11"), checked against
// independent expectations:
// - a dispersive glass sphere under a uniform D65 sky must vanish (white furnace: every path that
//   enters leaves, R + T = 1 at each interface and the 1/η² of entering is undone on leaving, at
//   every wavelength separately), while every camera path that hits it is split to its hero
//   wavelength (RenderStats::secondary_terminated > 0);
// - a thick dispersive slab at normal incidence in front of a uniform light transmits
//   T(λ) = (1 − R(λ))/(1 + R(λ)) with R(λ) = ((n(λ) − 1)/(n(λ) + 1))², so the image's luminance and
//   chromaticity must converge to ∫ cmf·T dλ / ∫ȳ dλ, integrated here on the CIE 1 nm table: the
//   single-wavelength (hero-only) estimator after the split converges to the spectral mean.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render_helpers.h"
#include "spectra/color/embedded_data.h"
#include "spectra/optics/ior.h"

namespace spectra {
namespace {

Vec3 mean_rgb(const RgbImage& img) {
  return Vec3(float(test::mean_channel(img, 0)), float(test::mean_channel(img, 1)), float(test::mean_channel(img, 2)));
}
// Linear Rec. 709 / sRGB → CIE XYZ (IEC 61966-2-1).
Vec3 xyz_of(Vec3 rgb) {
  return Vec3(float(0.4124 * rgb.x + 0.3576 * rgb.y + 0.1805 * rgb.z), float(0.2126 * rgb.x + 0.7152 * rgb.y + 0.0722 * rgb.z),
              float(0.0193 * rgb.x + 0.1192 * rgb.y + 0.9505 * rgb.z));
}

TEST(DispersionRender, DispersiveGlassSphereVanishesInAFurnaceAndSplitsPaths) {
  const auto furnace = [](const std::string& int_ior) {
    return R"(<scene version="3.0.0">
      <integrator type="path"><integer name="max_depth" value="100"/></integrator>
      )" + test::sensor_16px("5", "0, 0, 8", "0, 0, 0") + R"(
      <emitter type="constant"><spectrum name="radiance" type="d65"/></emitter>
      <shape type="sphere"><float name="radius" value="0.3"/>
        <bsdf type="dielectric"><string name="int_ior" value=")" + int_ior + R"("/></bsdf></shape>
    </scene>)";
  };
  RenderSettings settings;
  settings.spp = 1024;
  const RenderResult r = test::render_xml(furnace("glass:sf11"), settings);
  // At fov 5° the sphere (radius 0.3 at distance 8) spans ~6.9 of the 8 pixels from the centre:
  // the central 8×8 pixels see only the sphere, the corners only the sky.
  Vec3 centre, corners;
  for (int y = 4; y < 12; ++y)
    for (int x = 4; x < 12; ++x) centre += r.image.at(x, y) * (1.0f / 64);
  for (int y : {0, 1, 14, 15})
    for (int x : {0, 1, 14, 15}) corners += r.image.at(x, y) * (1.0f / 16);
  const Vec3 c = xyz_of(centre), s = xyz_of(corners);
  const double cx = c.x / (c.x + c.y + c.z), cy = c.y / (c.x + c.y + c.z), sx = s.x / (s.x + s.y + s.z),
               sy = s.y / (s.x + s.y + s.z);
  std::printf("sf11 sphere furnace: centre Y %.4f xy (%.4f, %.4f), sky Y %.4f xy (%.4f, %.4f), split paths %llu of %llu samples\n",
              c.y, cx, cy, s.y, sx, sy, (unsigned long long)r.stats.secondary_terminated,
              (unsigned long long)r.stats.samples);
  // A split path carries one wavelength instead of four, so its colour is far noisier than its
  // luminance (the sRGB red channel is a difference of large X and Y terms): compare luminance
  // tightly and chromaticity loosely (~4 sigma at 64 pixels x 1024 spp).
  EXPECT_NEAR(c.y, s.y, 0.015 * s.y);
  EXPECT_NEAR(s.y, 1.0, 0.01) << "unit-luminance D65 sky";
  EXPECT_NEAR(cx, sx, 0.006);
  EXPECT_NEAR(cy, sy, 0.006);
  EXPECT_EQ(r.stats.invalid_samples, 0);
  // The sphere covers ~60% of the pixels' area; each path is split at most once.
  EXPECT_GT(r.stats.secondary_terminated, r.stats.samples / 3);
  EXPECT_LT(r.stats.secondary_terminated, r.stats.samples);

  // The same scene with a constant index splits nothing.
  const RenderResult constant = test::render_xml(furnace("bk7"));
  EXPECT_EQ(constant.stats.secondary_terminated, 0u);
}

TEST(DispersionRender, DispersiveSlabConvergesToTheSpectralTransmittance) {
  const auto sf11 = make_named_glass("sf11");
  const CsvTable cmf = embedded_table("cie1931_2deg_xyz_1nm.csv");
  const auto lambda = cmf.column("lambda_nm"), xb = cmf.column("xbar"), yb = cmf.column("ybar"), zb = cmf.column("zbar");
  double X = 0, Y = 0, Z = 0, y_integral = 0, T_min = 1, T_max = 0;
  for (size_t i = 0; i < lambda.size(); ++i) {
    const double n = sf11->eta(lambda[i]), R = (n - 1) * (n - 1) / ((n + 1) * (n + 1)), T = (1 - R) / (1 + R);
    const double w = (i == 0 || i + 1 == lambda.size()) ? 0.5 : 1.0;  // trapezoids, 1 nm steps
    X += w * xb[i] * T, Y += w * yb[i] * T, Z += w * zb[i] * T, y_integral += w * yb[i];
    T_min = std::min(T_min, T), T_max = std::max(T_max, T);
  }
  X /= y_integral, Y /= y_integral, Z /= y_integral;

  const std::string xml = R"(<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="64"/></integrator>
    )" + test::sensor_16px("5", "0, 0, 5", "0, 0, 0") + R"(
    <shape type="cube"><transform name="to_world"><scale x="2" y="2" z="0.2"/></transform>
      <bsdf type="dielectric"><string name="int_ior" value="glass:sf11"/><float name="ext_ior" value="1"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="3"/><translate z="-2"/></transform>
      <bsdf type="diffuse"><float name="reflectance" value="0"/></bsdf>
      <emitter type="area"><spectrum name="radiance" value="1"/></emitter></shape>
  </scene>)";
  RenderSettings settings;
  settings.spp = 2048;  // one wavelength per path: ~0.1% noise in Y over 256 pixels
  const RenderResult r = test::render_xml(xml, settings);
  const Vec3 xyz = xyz_of(mean_rgb(r.image));
  const double x = X / (X + Y + Z), y = Y / (X + Y + Z), xi = xyz.x / (xyz.x + xyz.y + xyz.z),
               yi = xyz.y / (xyz.x + xyz.y + xyz.z);
  std::printf("sf11 slab: T(lambda) in [%.4f, %.4f]; Y %.4f (expected %.4f), xy (%.4f, %.4f) (expected (%.4f, %.4f)), "
              "split paths %llu of %llu samples\n",
              T_min, T_max, xyz.y, Y, xi, yi, x, y, (unsigned long long)r.stats.secondary_terminated,
              (unsigned long long)r.stats.samples);
  // Every camera path crosses the front face first, and is split there exactly once.
  EXPECT_EQ(r.stats.secondary_terminated, r.stats.samples);
  EXPECT_NEAR(xyz.y, Y, 0.01 * Y);
  EXPECT_NEAR(xi, x, 0.003);
  EXPECT_NEAR(yi, y, 0.003);
  EXPECT_EQ(r.stats.invalid_samples, 0);
}

}  // namespace
}  // namespace spectra
