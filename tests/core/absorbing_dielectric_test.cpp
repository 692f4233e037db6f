// Absorbing glass (`dielectric` with `sigma_a`, Beer–Lambert inside the path integrator) against
// closed forms at normal incidence, where every internal bounce stays on the axis:
// - a slab of thickness d: T = (1 − R)² τ / (1 − R² τ²), τ = exp(−σa d) (the incoherent series of
//   internal reflections, each round trip attenuated by τ²), with a constant and a spectral σa
//   (the latter integrated over the CIE 1 nm table);
// - the diameter of a sphere: the same with d = 2r;
// - next-event estimation inside the glass: a diffuse floor immersed in absorbing glass, lit by a
//   point light inside, seen from above through the top face (max_depth 3: only that path):
//   L = (1 − R)/n² · τ(a) · ρ/π · I/b² · τ(b), a the depth of the floor and b its distance to the
//   light;
// - bad values are errors naming sigma_a.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render_helpers.h"
#include "spectra/color/embedded_data.h"

namespace spectra {
namespace {

constexpr double kPi = 3.14159265358979323846;

double luminance(const RgbImage& img) {
  return 0.2126 * test::mean_channel(img, 0) + 0.7152 * test::mean_channel(img, 1) + 0.0722 * test::mean_channel(img, 2);
}

// At normal incidence from air into n.
double R_normal(double n) { return (n - 1) * (n - 1) / ((n + 1) * (n + 1)); }
double slab_T(double R, double tau) { return (1 - R) * (1 - R) * tau / (1 - R * R * tau * tau); }

std::string before_light(const std::string& glass_xml, const std::string& fov = "5") {
  return R"(<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="64"/></integrator>
    )" + test::sensor_16px(fov, "0, 0, 5", "0, 0, 0") + glass_xml + R"(
    <shape type="rectangle"><transform name="to_world"><scale value="3"/><translate z="-3"/></transform>
      <bsdf type="diffuse"><float name="reflectance" value="0"/></bsdf>
      <emitter type="area"><spectrum name="radiance" value="1"/></emitter></shape>
  </scene>)";
}

std::string slab(const std::string& sigma_a_xml) {
  // Faces at z = ±0.2: d = 0.4.
  return R"(<shape type="cube"><transform name="to_world"><scale x="2" y="2" z="0.2"/></transform>
      <bsdf type="dielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/>)" +
         sigma_a_xml + "</bsdf></shape>";
}

TEST(AbsorbingDielectric, SlabTransmitsTheAttenuatedSeries) {
  RenderSettings settings;
  settings.spp = 256;
  const double R = R_normal(1.5);
  for (double sigma : {0.0, 0.5, 2.0, 6.0}) {
    const RenderResult r = test::render_xml(
        before_light(slab("<float name=\"sigma_a\" value=\"" + std::to_string(sigma) + "\"/>")), settings);
    const double expected = slab_T(R, std::exp(-sigma * 0.4)), Y = luminance(r.image);
    std::printf("slab d 0.4, sigma_a %.1f: T %.4f, closed form %.4f (no absorption %.4f)\n", sigma, Y, expected, slab_T(R, 1));
    EXPECT_NEAR(Y, expected, 0.01 * expected + 2e-4) << "sigma_a " << sigma;
    EXPECT_EQ(r.stats.invalid_samples, 0);
    EXPECT_EQ(r.stats.secondary_terminated, 0u) << "absorption needs no wavelength split";
  }
}

TEST(AbsorbingDielectric, SpectralAbsorptionTintsTheSlab) {
  // σa rising linearly from 0 at 360 nm to 8 at 830 nm: the slab passes blue and absorbs red.
  const CsvTable cmf = embedded_table("cie1931_2deg_xyz_1nm.csv");
  const auto lambda = cmf.column("lambda_nm"), xb = cmf.column("xbar"), yb = cmf.column("ybar"), zb = cmf.column("zbar");
  const double R = R_normal(1.5);
  double X = 0, Y = 0, Z = 0, y_integral = 0;
  for (size_t i = 0; i < lambda.size(); ++i) {
    const double sigma = 8 * (lambda[i] - 360) / 470, T = slab_T(R, std::exp(-sigma * 0.4));
    const double w = (i == 0 || i + 1 == lambda.size()) ? 0.5 : 1.0;
    X += w * xb[i] * T, Y += w * yb[i] * T, Z += w * zb[i] * T, y_integral += w * yb[i];
  }
  X /= y_integral, Y /= y_integral, Z /= y_integral;
  RenderSettings settings;
  settings.spp = 512;
  const RenderResult r = test::render_xml(before_light(slab(R"(<spectrum name="sigma_a" value="360:0, 830:8"/>)")), settings);
  const double rr = test::mean_channel(r.image, 0), g = test::mean_channel(r.image, 1), b = test::mean_channel(r.image, 2);
  // Linear sRGB → XYZ (IEC 61966-2-1).
  const double Xi = 0.4124 * rr + 0.3576 * g + 0.1805 * b, Yi = 0.2126 * rr + 0.7152 * g + 0.0722 * b,
               Zi = 0.0193 * rr + 0.1192 * g + 0.9505 * b;
  std::printf("tinted slab: Y %.4f (expected %.4f), xy (%.4f, %.4f) (expected (%.4f, %.4f)), rgb (%.3f, %.3f, %.3f)\n", Yi, Y,
              Xi / (Xi + Yi + Zi), Yi / (Xi + Yi + Zi), X / (X + Y + Z), Y / (X + Y + Z), rr, g, b);
  EXPECT_NEAR(Yi, Y, 0.01 * Y);
  EXPECT_NEAR(Xi / (Xi + Yi + Zi), X / (X + Y + Z), 0.002);
  EXPECT_NEAR(Yi / (Xi + Yi + Zi), Y / (X + Y + Z), 0.002);
  EXPECT_GT(b, rr) << "red is absorbed most";
}

TEST(AbsorbingDielectric, SphereDiameterAttenuates) {
  // A 0.5° view of the centre of a sphere of radius 0.5: the rays run within 2% of the radius
  // from the axis, where the chord is 2r to 0.03% and incidence normal to 1e-4 in R.
  RenderSettings settings;
  settings.spp = 256;
  const double R = R_normal(1.5), sigma = 1.5, expected = slab_T(R, std::exp(-sigma * 1.0));
  const RenderResult r = test::render_xml(before_light(R"(<shape type="sphere"><float name="radius" value="0.5"/>
      <bsdf type="dielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/>
      <float name="sigma_a" value="1.5"/></bsdf></shape>)", "0.5"), settings);
  const double Y = luminance(r.image);
  std::printf("sphere r 0.5, sigma_a 1.5 along the diameter: T %.4f, closed form %.4f\n", Y, expected);
  EXPECT_NEAR(Y, expected, 0.01 * expected);
}

TEST(AbsorbingDielectric, LightInsideTheGlassIsAttenuatedAlongTheShadowRay) {
  // Glass over y in [-0.5, 1] (top face at y = 1), a floor of reflectance ρ = 0.5 at y = 0 inside
  // it, a point light of intensity 1 at y = 0.5 inside it, the camera above looking down through
  // a 0.5° view (the floor seen lies within 1.6% of b from the axis: cos³ and 1/b² within 0.1%).
  const auto scene = [](double sigma) {
    return R"(<scene version="3.0.0">
      <integrator type="path"><integer name="max_depth" value="3"/></integrator>
      )" + test::sensor_16px("0.5", "0, 3, 0", "0, 0, 0.0001") + R"(
      <shape type="cube"><transform name="to_world"><scale x="5" y="0.75" z="5"/><translate y="0.25"/></transform>
        <bsdf type="dielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/>
          <float name="sigma_a" value=")" + std::to_string(sigma) + R"("/></bsdf></shape>
      <shape type="rectangle"><transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><float name="reflectance" value="0.5"/></bsdf></shape>
      <emitter type="point"><point name="position" x="0" y="0.5" z="0"/><spectrum name="intensity" value="1"/></emitter>
    </scene>)";
  };
  const double n = 1.5, R = R_normal(n), a = 1.0, b = 0.5;
  for (double sigma : {0.0, 1.0, 3.0}) {
    const RenderResult r = test::render_xml(scene(sigma));
    const double expected = (1 - R) / (n * n) * std::exp(-sigma * a) * 0.5 / kPi / (b * b) * std::exp(-sigma * b);
    const double Y = luminance(r.image);
    std::printf("floor in glass, sigma_a %.1f: L %.5f, closed form %.5f\n", sigma, Y, expected);
    EXPECT_NEAR(Y, expected, 0.01 * expected) << "sigma_a " << sigma;
  }
}

std::string scene_with(const std::string& bsdf_xml) {
  return R"(<scene version="3.0.0">
    <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film></sensor>
    <shape type="sphere">)" + bsdf_xml + R"(</shape></scene>)";
}

TEST(AbsorbingDielectric, BadSigmaAIsAnError) {
  const std::string neg = test::build_error(scene_with(R"(<bsdf type="dielectric"><float name="sigma_a" value="-1"/></bsdf>)"));
  EXPECT_NE(neg.find("bad.xml:3"), std::string::npos) << neg;
  EXPECT_NE(neg.find("sigma_a"), std::string::npos) << neg;
  EXPECT_NE(neg.find("non-negative"), std::string::npos) << neg;
  const std::string table = test::build_error(scene_with(R"(<bsdf type="dielectric"><spectrum name="sigma_a" value="400:1, 500:-2"/></bsdf>)"));
  EXPECT_NE(table.find("sigma_a"), std::string::npos) << table;
  EXPECT_EQ(test::build_error(scene_with(R"(<bsdf type="dielectric"><rgb name="sigma_a" value="0.1, 0.5, 0.9"/></bsdf>)")), "(no error)");
}

}  // namespace
}  // namespace spectra
