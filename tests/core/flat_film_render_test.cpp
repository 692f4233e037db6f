// Issue 5's flat-film colour check through the whole pipeline (XML → scene → render → film →
// XYZ): a flat soap film (n = 1.33), free-standing in air with black behind it and on a
// semi-infinite glass (n = 1.5), seen at normal incidence under a uniform white sky, rendered at
// every thickness from 0 to 1500 nm in 10 nm steps, against the exact colour computed
// independently with tmm and numpy (tools/tmm_reference.py sky → flat_film_sky_reference.h).
//
// The scene: a `thinfilm` rectangle facing a pinhole camera at fov 0.5° (we have no orthographic
// camera; the corner ray is 0.354° off the axis, whose colour effect the tool computes with tmm
// and the test prints), the sky <rgb value="1, 1, 1"/> everywhere, which the renderer emits as
// D65 at unit luminance (the tool says why), and a black (reflectance 0) plane below the film:
// what the free-standing film transmits, and what enters the glass, ends there, so the glass
// acts as a semi-infinite substrate (the plane is index-matched black: no reflection inside).
// Colours are compared in CIELAB with the sky's own white as the reference white, by CIEDE2000.
//
// The noise. A path that chose one lobe at the film at random (probability P ≥ ¼, weight R(λ)/P)
// would scale all four hero wavelengths of a camera sample by the same 0 or R/P: a lightness
// noise of ~50–60 % per sample, a seed-to-seed CIEDE2000 of ~0.15 at this test's budget and
// ~10 M samples per film to resolve 0.1. The path integrator therefore follows both lobes of a
// film (Bsdf::split_delta_lobes, once per path); what is left is the spread of the four hero
// wavelengths, a few percent per sample (printed), so 16×16 pixels × 128 spp resolve ~0.01.
// The test asserts:
//   - CIEDE2000 ≤ 0.1 to tmm at every thickness, both configurations, and
//     a seed-to-seed spread far below that (so the check resolves it);
//   - the same renders with a 1.36 film, and the naive two-beam formula of the original project as
//     the reference, exceed 0.1 (the test can fail);
//   - the bare sky must match the tool's white within CIEDE2000 0.1 (the sky spectrum and the
//     Lab white are those the renderer uses);
//   - the pinhole's corner rays move the exact colour by far less than 0.1.
// The remaining differences (~0.02 at most) are of the order of the reference's own: the corner
// rays' 0.354° and the tool's 1 nm sums against the renderer's continuous wavelengths.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "chi2.h"
#include "ciede2000.h"
#include "core/flat_film_sky_reference.h"
#include "render_helpers.h"
#include "spectra/color/cie.h"

namespace spectra {
namespace {

constexpr int kSide = 16;   // pixels per image side
// Camera samples per pixel: 128, or SPECTRA_FLAT_FILM_SPP for a long run that shows how far the
// noise falls (README: the figures at 8192).
int spp() {
  static const int n = [] {
    const char* v = std::getenv("SPECTRA_FLAT_FILM_SPP");
    const int parsed = v ? std::atoi(v) : 0;
    return parsed > 0 ? parsed : 128;
  }();
  return n;
}
constexpr int kFilms = 151;  // 0..1500 nm in 10 nm steps

enum class Base { Air, Glass };

const char* name(Base b) {
  return b == Base::Air ? "free-standing film in air" : "film on glass 1.5";
}

std::string flat_film_scene(double thickness_nm, Base base, double film_ior) {
  const std::string base_xml =
      base == Base::Air ? R"(<boolean name="thin_walled" value="true"/>)"
                        : R"(<bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>)";
  const std::string film = R"(<bsdf type="thinfilm"><float name="thickness" value=")" +
                           std::to_string(thickness_nm) + R"("/><float name="film_ior" value=")" +
                           std::to_string(film_ior) + R"("/>)" + base_xml + "</bsdf>";
  return R"(<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="4"/></integrator>
    <sensor type="perspective">
      <float name="fov" value=")" + std::to_string(tmm_reference::kCameraFovDeg) + R"("/>
      <transform name="to_world">
        <lookat origin="0, 0, 10" target="0, 0, 0" up="0, 1, 0"/></transform>
      <sampler type="sobol">
        <integer name="sample_count" value=")" + std::to_string(spp()) + R"("/></sampler>
      <film type="hdrfilm"><integer name="width" value=")" + std::to_string(kSide) + R"("/>
        <integer name="height" value=")" + std::to_string(kSide) + R"("/><rfilter type="box"/></film></sensor>
    <emitter type="constant"><rgb name="radiance" value="1, 1, 1"/></emitter>
    <shape type="rectangle">)" + film + R"(</shape>
    <shape type="rectangle">
      <transform name="to_world"><scale value="10"/><translate z="-1"/></transform>
      <bsdf type="diffuse"><float name="reflectance" value="0"/></bsdf></shape>
  </scene>)";
}

using Xyz = std::array<double, 3>;

// An image's mean XYZ and the covariance of that mean, from its pixels: the box filter of radius
// ½ gives each sample to one pixel, and the sampler scrambles each pixel by its own hash, so the
// pixels are independent estimates of the same colour.
struct ImageColour {
  Xyz mean{};
  double cov[3][3] = {};
  int64_t invalid_samples = 0;
};

ImageColour image_colour(const RenderResult& r) {
  ImageColour c;
  std::vector<Xyz> px;
  for (int y = 0; y < r.image.height; ++y)
    for (int x = 0; x < r.image.width; ++x) {
      const Vec3 v = cie::linear_srgb_to_xyz(r.image.at(x, y));
      px.push_back({v.x, v.y, v.z});
    }
  const double n = double(px.size());
  for (const Xyz& p : px)
    for (int i = 0; i < 3; ++i) c.mean[i] += p[i] / n;
  for (const Xyz& p : px)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        c.cov[i][j] += (p[i] - c.mean[i]) * (p[j] - c.mean[j]) / ((n - 1) * n);
  c.invalid_samples = r.stats.invalid_samples;
  return c;
}

ImageColour render_film(double thickness_nm, Base base, double film_ior, uint64_t seed) {
  RenderSettings s;
  s.seed = seed;
  return image_colour(test::render_xml(flat_film_scene(thickness_nm, base, film_ior), s));
}

test::Lab lab(const Xyz& c) {
  const double* w = tmm_reference::kSkyWhite;
  return test::xyz_to_lab(c[0], c[1], c[2], w[0], w[1], w[2]);
}

Xyz xyz(const double* v) { return {v[0], v[1], v[2]}; }

double delta_e(const Xyz& a, const double* b) { return test::ciede2000(lab(a), lab(xyz(b))); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

const tmm_reference::FlatFilmColour* references(Base b) {
  return b == Base::Air ? tmm_reference::kFlatFilmInAir : tmm_reference::kFlatFilmOnGlass;
}

void check_flat_film(Base base) {
  const auto* ref = references(base);
  std::vector<double> dE, dE_naive, dE_corner, spread, rel_sd;
  int64_t invalid = 0;
  for (int i = 0; i < kFilms; ++i) {
    const double d = ref[i].thickness_nm;
    ASSERT_EQ(d, 10.0 * i);
    // A seed of its own per film: with one seed every film would see the same numbers, and the
    // errors of neighbouring thicknesses would be correlated.
    const uint64_t seed = (base == Base::Air ? 1000 : 2000) + uint64_t(i);
    const ImageColour c = render_film(d, base, 1.33, seed);
    invalid += c.invalid_samples;
    dE.push_back(delta_e(c.mean, ref[i].normal));
    dE_corner.push_back(test::ciede2000(lab(xyz(ref[i].normal)), lab(xyz(ref[i].corner))));
    dE_naive.push_back(delta_e(c.mean, ref[i].naive));
    for (int k = 0; k < 3; ++k)
      if (c.cov[k][k] > 0) rel_sd.push_back(std::sqrt(c.cov[k][k] * kSide * kSide * spp()) / ref[i].normal[k]);
    // The seed-to-seed spread of the image's colour, on every 5th film (every 25th in a long run):
    // ΔE between two seeds.
    if (i % (spp() > 128 ? 25 : 5) == 0)
      spread.push_back(
          test::ciede2000(lab(c.mean), lab(render_film(d, base, 1.33, seed + 500).mean)));
    if (i % 10 == 0) {
      const test::Lab got = lab(c.mean), want = lab(xyz(ref[i].normal));
      std::printf("  %s %5.0f nm: Lab (%.2f, %.2f, %.2f) vs tmm (%.2f, %.2f, %.2f), CIEDE2000 %.3f\n",
                  name(base), d, got.L, got.a, got.b, want.L, want.a, want.b, dE.back());
    }
  }
  const auto worst = std::max_element(dE.begin(), dE.end());
  std::printf("%s, 0-1500 nm in 10 nm steps (%d renders of %dx%d px x %d spp): CIEDE2000 to tmm "
              "median %.3f, max %.3f (at %.0f nm)\n",
              name(base), kFilms, kSide, kSide, spp(), median(dE), *worst,
              10.0 * double(worst - dE.begin()));
  std::printf("  seed-to-seed CIEDE2000 (two seeds, %zu films): median %.3f, max %.3f; one camera "
              "sample's X, Y, Z scatter by %.0f%% (median of the relative standard deviations)\n",
              spread.size(), median(spread), *std::max_element(spread.begin(), spread.end()),
              100 * median(rel_sd));
  const double corner = *std::max_element(dE_corner.begin(), dE_corner.end());
  const double naive = *std::max_element(dE_naive.begin(), dE_naive.end());
  std::printf("  the corner ray's %.3f deg moves the exact colour by at most CIEDE2000 %.2g; control, "
              "the naive two-beam formula as the reference: CIEDE2000 up to %.2f\n",
              tmm_reference::kCornerAngleDeg, corner, naive);
  EXPECT_EQ(invalid, 0);
  EXPECT_LE(*worst, 0.1) << name(base) << " at " << 10.0 * double(worst - dE.begin()) << " nm";
  // The check resolves 0.1: two seeds differ by far less.
  EXPECT_LT(*std::max_element(spread.begin(), spread.end()), 0.03) << name(base);
  // The criterion rejects the naive formula (on glass, where the film reflects little, the
  // missing bounces matter least).
  EXPECT_GT(naive, 0.1) << name(base);
  // The pinhole's spread of angles is far below what the check resolves.
  EXPECT_LT(corner, 0.05);
}

TEST(FlatFilmRender, FreeStandingFilmInAirMatchesTmmUnderAWhiteSky) {
  check_flat_film(Base::Air);
}

TEST(FlatFilmRender, FilmOnGlassMatchesTmmUnderAWhiteSky) { check_flat_film(Base::Glass); }

// A 1.36 film (2.3% off in index) must fail the same criterion: the test can fail.
TEST(FlatFilmRender, AFilmIndexOf1_36IsRejected) {
  for (Base base : {Base::Air, Base::Glass}) {
    const auto* ref = references(base);
    double worst = 0;
    for (int i = 0; i < kFilms; i += 10) {
      const ImageColour c = render_film(ref[i].thickness_nm, base, 1.36, 3000 + uint64_t(i));
      worst = std::max(worst, delta_e(c.mean, ref[i].normal));
    }
    std::printf("control, film_ior 1.36 against the 1.33 reference (%s, every 10th film): "
                "CIEDE2000 up to %.2f\n",
                name(base), worst);
    EXPECT_GT(worst, 0.1) << name(base);
  }
}

// The sky itself, seen directly: only the hero wavelengths' spread, which the sampler
// stratifies. Its colour must be the tool's white: the sky spectrum (D65 at unit
// luminance) and the Lab white of the checks above are those the renderer uses.
TEST(FlatFilmRender, TheSkyIsTheReferenceWhite) {
  const std::string xml = R"(<scene version="3.0.0">
    <integrator type="path"/>
    <sensor type="perspective"><float name="fov" value="0.5"/>
      <sampler type="sobol"><integer name="sample_count" value="256"/></sampler>
      <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/>
        <rfilter type="box"/></film></sensor>
    <emitter type="constant"><rgb name="radiance" value="1, 1, 1"/></emitter>
  </scene>)";
  const ImageColour c = image_colour(test::render_xml(xml));
  const double dE = delta_e(c.mean, tmm_reference::kSkyWhite);
  const double* w = tmm_reference::kSkyWhite;
  std::printf("the sky: XYZ (%.5f, %.5f, %.5f) vs the tool's white (%.5f, %.5f, %.5f), "
              "CIEDE2000 %.4f\n",
              c.mean[0], c.mean[1], c.mean[2], w[0], w[1], w[2], dE);
  EXPECT_LT(dE, 0.1);
  EXPECT_NEAR(c.mean[1], 1.0, 0.005);
}

}  // namespace
}  // namespace spectra
