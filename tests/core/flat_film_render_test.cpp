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
// What a render can show in a test's time. Each camera path picks reflection or transmission at
// the film with probability P ≥ ¼ (thinfilm.h) and carries R(λ)/P, and its four hero wavelengths
// estimate X, Y and Z with a spread of their own. The two multiply, and the sampler decorrelates
// its dimensions (padding, sobol_sampler.cpp), so stratifying each of them does not remove their
// product: a camera sample's X, Y, Z scatter by ~50–60 % (effective, from the pixels' spread;
// printed), 0.3–0.9 % for an image of 16×16 pixels × 128 spp, which is a seed-to-seed CIEDE2000
// of ~0.15 (median) and up to ~0.6 on the pale high-order films (printed). ≤ 0.1 at every
// thickness with noise well below it needs ~10 M camera samples per film (the noise falls as
// 1/√N), about 300 times this test's budget. So the test asserts what the noise allows, with
// statistics that know the noise:
//   - each image's mean XYZ against tmm by its Mahalanobis distance under the covariance of the
//     mean (from the 256 independent pixels), χ²(3) for an unbiased renderer, and their sum
//     χ²(3 · films) (each film has its own seed, so the terms are independent); a bias of the
//     order of the noise, ~0.1–0.3 CIEDE2000 per film and less over the sequence, fails;
//   - the same renders with a 1.36 film, and the naive two-beam formula of the original project as
//     the reference, must both be rejected (the test can fail);
//   - the bare sky, which has no lobe choice and little noise, must match the tool's white within
//     CIEDE2000 0.1 (the sky spectrum and the Lab white are those the renderer uses).
// It prints the CIEDE2000 to tmm per configuration (median, max), dominated by that noise.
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
#include "spectra/cie.h"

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

// (m − ref)ᵀ Σ⁻¹ (m − ref) for an unbiased mean is Hotelling's T² = 3(n − 1)/(n − 3) F(3, n − 3)
// over n pixels; scaled by (n − 3)/(n − 1) it is χ²(3) to within 1/n. Returns −1 when Σ is
// degenerate (a black film: every pixel exactly 0).
double mahalanobis2(const ImageColour& c, const double* ref) {
  const auto& a = c.cov;
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  const double scale = a[0][0] * a[1][1] * a[2][2];
  if (!(scale > 0) || !(det > 1e-9 * scale)) return -1;
  double inv[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      inv[i][j] = (a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]) / det;
    }
  const double d[3] = {c.mean[0] - ref[0], c.mean[1] - ref[1], c.mean[2] - ref[2]};
  double q = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) q += d[i] * inv[i][j] * d[j];
  constexpr double n = kSide * kSide;
  return q * (n - 3) / (n - 1);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

const tmm_reference::FlatFilmColour* references(Base b) {
  return b == Base::Air ? tmm_reference::kFlatFilmInAir : tmm_reference::kFlatFilmOnGlass;
}

// Sums of Mahalanobis distances against a reference over a set of films.
struct Chi2Sum {
  double statistic = 0;
  int dof = 0;
  double worst_single_p = 1;
  void add(double d2) {
    if (d2 < 0) return;
    statistic += d2;
    dof += 3;
    worst_single_p = std::min(worst_single_p, test::chi2_survival(d2, 3));
  }
  double p() const { return dof ? test::chi2_survival(statistic, dof) : 1.0; }
};

void check_flat_film(Base base) {
  const auto* ref = references(base);
  std::vector<double> dE, dE_corner, spread, rel_sd;
  Chi2Sum fit, naive;
  int64_t invalid = 0;
  for (int i = 0; i < kFilms; ++i) {
    const double d = ref[i].thickness_nm;
    ASSERT_EQ(d, 10.0 * i);
    // A seed of its own per film: with one seed every film would see the same numbers, and the
    // errors of neighbouring thicknesses would be correlated instead of independent χ² terms.
    const uint64_t seed = (base == Base::Air ? 1000 : 2000) + uint64_t(i);
    const ImageColour c = render_film(d, base, 1.33, seed);
    invalid += c.invalid_samples;
    dE.push_back(delta_e(c.mean, ref[i].normal));
    dE_corner.push_back(test::ciede2000(lab(xyz(ref[i].normal)), lab(xyz(ref[i].corner))));
    const double d2 = mahalanobis2(c, ref[i].normal);
    fit.add(d2);
    naive.add(mahalanobis2(c, ref[i].naive));
    if (d2 >= 0)
      for (int k = 0; k < 3; ++k)
        rel_sd.push_back(std::sqrt(c.cov[k][k] * kSide * kSide * spp()) / ref[i].normal[k]);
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
  std::printf("  against tmm: chi2 %.1f for %d dof (p = %.3g), smallest single-film p %.3g; the "
              "corner ray's %.3f deg moves the exact colour by at most CIEDE2000 %.2g\n",
              fit.statistic, fit.dof, fit.p(), fit.worst_single_p, tmm_reference::kCornerAngleDeg,
              *std::max_element(dE_corner.begin(), dE_corner.end()));
  std::printf("  control, the naive two-beam formula as the reference: chi2 %.3g for %d dof "
              "(p = %.3g)\n",
              naive.statistic, naive.dof, naive.p());
  EXPECT_EQ(invalid, 0);
  // Unbiased within the noise: the whole sequence (p > 1e-3 per configuration) and every film
  // (Šidák-corrected for the 2 × 151 films of the suite).
  EXPECT_GT(fit.p(), 1e-3) << name(base);
  EXPECT_GT(fit.worst_single_p, test::sidak_significance(1e-3, 2 * kFilms)) << name(base);
  EXPECT_LT(naive.p(), 1e-12) << name(base);
  // The pinhole's spread of angles is far below what the check resolves.
  EXPECT_LT(*std::max_element(dE_corner.begin(), dE_corner.end()), 0.05);
}

TEST(FlatFilmRender, FreeStandingFilmInAirMatchesTmmUnderAWhiteSky) {
  check_flat_film(Base::Air);
}

TEST(FlatFilmRender, FilmOnGlassMatchesTmmUnderAWhiteSky) { check_flat_film(Base::Glass); }

// A 1.36 film (2.3% off in index) must be rejected by the same statistic: the test can fail.
TEST(FlatFilmRender, AFilmIndexOf1_36IsRejected) {
  for (Base base : {Base::Air, Base::Glass}) {
    const auto* ref = references(base);
    Chi2Sum wrong;
    double worst = 0;
    for (int i = 0; i < kFilms; i += 10) {
      const ImageColour c = render_film(ref[i].thickness_nm, base, 1.36, 3000 + uint64_t(i));
      wrong.add(mahalanobis2(c, ref[i].normal));
      worst = std::max(worst, delta_e(c.mean, ref[i].normal));
    }
    std::printf("control, film_ior 1.36 against the 1.33 reference (%s, every 10th film): chi2 "
                "%.3g for %d dof (p = %.3g), CIEDE2000 up to %.2f\n",
                name(base), wrong.statistic, wrong.dof, wrong.p(), worst);
    EXPECT_LT(wrong.p(), 1e-12) << name(base);
  }
}

// The sky itself, seen directly: no lobe choice, so only the hero wavelengths' spread, which the
// sampler stratifies. Its colour must be the tool's white: the sky spectrum (D65 at unit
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
