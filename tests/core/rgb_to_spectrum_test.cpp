// Tests of the Jakob & Hanika 2019 RGB → spectrum upsampling (core/src/color/rgb_to_spectrum.cpp and
// the table fitted by tools/rgb2spec_opt.cpp).
//
// Colours are computed here independently of core/src/color/cie.cpp: the CIE 1931 2° CMFs and D65 are
// read from the embedded CSV tables and integrated at 1 nm by the rectangle rule, and XYZ ↔
// linear sRGB use the IEC 61966-2-1 matrices written out below.
#include "spectra/color/rgb_to_spectrum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <sstream>
#include <vector>

#include "spectra/color/embedded_data.h"
#include "spectra/color/sampled_wavelengths.h"

namespace spectra {
namespace {

using Vec3d = std::array<double, 3>;

// 1 nm CMFs and D65 from 360 to 830 nm.
struct Colorimetry {
  std::vector<double> lambda_nm, xbar, ybar, zbar, d65;
  double y_integral = 0;   // Σ ȳ
  double d65_y = 0;        // Σ ȳ·D65

  Colorimetry() {
    const CsvTable cmf = embedded_table("cie1931_2deg_xyz_1nm.csv");
    lambda_nm = cmf.column("lambda_nm");
    xbar = cmf.column("xbar");
    ybar = cmf.column("ybar");
    zbar = cmf.column("zbar");
    const CsvTable d = embedded_table("cie_d65_5nm.csv");
    const std::vector<double> dl = d.column("lambda_nm"), dv = d.column("relative_power");
    for (double l : lambda_nm) d65.push_back(d65_at(dl, dv, l));
    for (size_t k = 0; k < lambda_nm.size(); ++k) {
      y_integral += ybar[k];
      d65_y += ybar[k] * d65[k];
    }
  }

  // CIE practice: linear interpolation of the 5 nm table; held constant past its last sample
  // (780 nm), where ȳ < 1e-4 of its peak.
  static double d65_at(const std::vector<double>& l, const std::vector<double>& v, double x) {
    if (x <= l.front()) return v.front();
    if (x >= l.back()) return v.back();
    const size_t i = size_t(std::upper_bound(l.begin(), l.end(), x) - l.begin());
    const double f = (x - l[i - 1]) / (l[i] - l[i - 1]);
    return v[i - 1] * (1 - f) + v[i] * f;
  }

  // D65 scaled to unit luminance (Y = 1) at wavelength index k.
  double d65_unit_luminance(size_t k) const { return d65[k] * y_integral / d65_y; }

  // XYZ of a reflectance under D65, Y(perfect white) = 1.
  Vec3d reflectance_xyz(const std::function<double(double)>& s) const {
    Vec3d xyz{};
    for (size_t k = 0; k < lambda_nm.size(); ++k) {
      const double e = s(lambda_nm[k]) * d65[k];
      xyz[0] += xbar[k] * e;
      xyz[1] += ybar[k] * e;
      xyz[2] += zbar[k] * e;
    }
    for (double& c : xyz) c /= d65_y;
    return xyz;
  }

  // XYZ of an emitted spectrum, normalised by Σȳ like the film (so D65 of unit luminance has
  // Y = 1).
  Vec3d emission_xyz(const std::function<double(size_t)>& radiance_at_index) const {
    Vec3d xyz{};
    for (size_t k = 0; k < lambda_nm.size(); ++k) {
      const double e = radiance_at_index(k);
      xyz[0] += xbar[k] * e;
      xyz[1] += ybar[k] * e;
      xyz[2] += zbar[k] * e;
    }
    for (double& c : xyz) c /= y_integral;
    return xyz;
  }
};

const Colorimetry& cie() {
  static const Colorimetry c;
  return c;
}

// IEC 61966-2-1:1999 (sRGB), Rec. 709 primaries, D65 white.
Vec3d xyz_to_srgb(const Vec3d& c) {
  return {3.2404542 * c[0] - 1.5371385 * c[1] - 0.4985314 * c[2],
          -0.9692660 * c[0] + 1.8760108 * c[1] + 0.0415560 * c[2],
          0.0556434 * c[0] - 0.2040259 * c[1] + 1.0572252 * c[2]};
}
Vec3d srgb_to_xyz(const Vec3d& c) {
  return {0.4124564 * c[0] + 0.3575761 * c[1] + 0.1804375 * c[2],
          0.2126729 * c[0] + 0.7151522 * c[1] + 0.0721750 * c[2],
          0.0193339 * c[0] + 0.1191920 * c[1] + 0.9503041 * c[2]};
}

// CIE 1976 L*a*b* (CIE 015:2018) relative to the sRGB white.
Vec3d lab(const Vec3d& xyz) {
  const Vec3d white = srgb_to_xyz({1, 1, 1});
  auto f = [](double u) {
    constexpr double d = 6.0 / 29.0;
    return u > d * d * d ? std::cbrt(u) : u / (3 * d * d) + 4.0 / 29.0;
  };
  const double fx = f(xyz[0] / white[0]), fy = f(xyz[1] / white[1]), fz = f(xyz[2] / white[2]);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}
double delta_e76(const Vec3d& a, const Vec3d& b) {
  const Vec3d la = lab(a), lb = lab(b);
  return std::sqrt((la[0] - lb[0]) * (la[0] - lb[0]) + (la[1] - lb[1]) * (la[1] - lb[1]) +
                   (la[2] - lb[2]) * (la[2] - lb[2]));
}

// Wavelengths whose hero is at lambda_nm (uniform mode: λ = 360 + u·470 nm).
SampledWavelengths wavelengths_at(float lambda_nm) {
  const float u = (lambda_nm - kLambdaMinNm) / (kLambdaMaxNm - kLambdaMinNm);
  return SampledWavelengths::sample(std::min(u, std::nextafter(1.0f, 0.0f)),
                                    WavelengthSampling::Uniform);
}

std::string str(const Vec3d& v) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return s.str();
}

// (a) Round trip over a 17³ grid of the sRGB cube, and (b) the reflectance range.
TEST(RgbToSpectrum, RoundTripOverTheSrgbCube) {
  constexpr int kSteps = 16;
  double max_de = 0, sum_de = 0, max_rgb_err = 0, sum_rgb_err = 0;
  Vec3d worst_de_rgb{}, worst_rgb_rgb{};
  int n = 0;
  for (int r = 0; r <= kSteps; ++r)
    for (int g = 0; g <= kSteps; ++g)
      for (int b = 0; b <= kSteps; ++b) {
        const Vec3d target = {double(r) / kSteps, double(g) / kSteps, double(b) / kSteps};
        const RgbReflectanceSpectrum spec{
            Vec3(float(target[0]), float(target[1]), float(target[2]))};
        double min_s = 1, max_s = 0;
        const Vec3d xyz = cie().reflectance_xyz([&](double l) {
          const double s = spec.poly(float(l));
          min_s = std::min(min_s, s);
          max_s = std::max(max_s, s);
          return s;
        });
        // (b) a reflectance never leaves [0, 1], and max_value bounds it from above.
        ASSERT_GE(min_s, 0.0) << str(target);
        ASSERT_LE(max_s, 1.0) << str(target);
        ASSERT_GE(spec.poly.max_value(), max_s - 1e-6) << str(target);
        ASSERT_LE(spec.poly.max_value(), 1.0f) << str(target);

        const double de = delta_e76(xyz, srgb_to_xyz(target));
        const Vec3d rgb = xyz_to_srgb(xyz);
        double rgb_err = 0;
        for (int c = 0; c < 3; ++c) rgb_err = std::max(rgb_err, std::fabs(rgb[c] - target[c]));
        if (de > max_de) max_de = de, worst_de_rgb = target;
        if (rgb_err > max_rgb_err) max_rgb_err = rgb_err, worst_rgb_rgb = target;
        sum_de += de;
        sum_rgb_err += rgb_err;
        ++n;
      }
  const double mean_de = sum_de / n, mean_rgb_err = sum_rgb_err / n;
  std::cout << "round trip over 17^3 sRGB colours: CIE76 dE max " << max_de << " at "
            << str(worst_de_rgb) << ", mean " << mean_de << "; |linear sRGB error| max "
            << max_rgb_err << " at " << str(worst_rgb_rgb) << ", mean " << mean_rgb_err << "\n";
  RecordProperty("max_delta_e76", std::to_string(max_de));
  RecordProperty("mean_delta_e76", std::to_string(mean_de));
  RecordProperty("max_rgb_error", std::to_string(max_rgb_err));
  RecordProperty("mean_rgb_error", std::to_string(mean_rgb_err));
  // Measured with the 3 × 64³ table (the fit itself reaches ΔE ≤ 1e-4 at the nodes, so this is
  // the error of trilinear interpolation between nodes): ΔE max 0.229 (at the dark saturated
  // blue (0, 0, 1/16), where the sigmoid's offset changes fastest with brightness), mean 0.0177;
  // linear sRGB error max 8.0e-4, mean 1.5e-4. The bounds leave about 1.5× margin for other
  // compilers and float rounding; all are far below a just-noticeable difference (ΔE ≈ 1).
  EXPECT_LT(max_de, 0.35);
  EXPECT_LT(mean_de, 0.03);
  EXPECT_LT(max_rgb_err, 1.5e-3);
  EXPECT_LT(mean_rgb_err, 3e-4);
}

// (b) Out-of-range inputs are clamped, and every value stays in [0, 1] and finite.
TEST(RgbToSpectrum, ReflectanceClampsItsInput) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<std::pair<Vec3, Vec3>> cases = {
      {{1.5f, -0.2f, 0.5f}, {1.0f, 0.0f, 0.5f}},
      {{inf, 0.25f, -inf}, {1.0f, 0.25f, 0.0f}},
      {{nan, 0.3f, 0.6f}, {0.0f, 0.3f, 0.6f}},
      {{2.0f, 2.0f, 2.0f}, {1.0f, 1.0f, 1.0f}},
  };
  for (const auto& [input, clamped] : cases) {
    const RgbReflectanceSpectrum a(input), b(clamped);
    EXPECT_EQ(a.poly.c0, b.poly.c0);
    EXPECT_EQ(a.poly.c1, b.poly.c1);
    EXPECT_EQ(a.poly.c2, b.poly.c2);
    for (float l = kLambdaMinNm; l <= kLambdaMaxNm; l += 0.5f) {
      const float s = a.poly(l);
      ASSERT_TRUE(s >= 0.0f && s <= 1.0f) << l << " nm: " << s;
    }
    for (float u = 0; u < 1; u += 0.01f) {
      const SampledSpectrum s = a.sample(SampledWavelengths::sample(u));
      for (int i = 0; i < kNumWavelengths; ++i) ASSERT_TRUE(s[i] >= 0.0f && s[i] <= 1.0f);
    }
  }
}

// (c) A grey (x, x, x) is the constant spectrum x: c0 = c1 = 0 and c2 = S⁻¹(x).
TEST(RgbToSpectrum, GreyIsConstant) {
  for (float x : {0.0f, 1e-6f, 1e-4f, 0.01f, 0.18f, 0.5f, 0.73f, 0.999f, 1.0f}) {
    const RgbReflectanceSpectrum spec(Vec3(x, x, x));
    EXPECT_EQ(spec.poly.c0, 0.0f) << x;
    EXPECT_EQ(spec.poly.c1, 0.0f) << x;
    const float first = spec.poly(kLambdaMinNm);
    for (float l = kLambdaMinNm; l <= kLambdaMaxNm; l += 1.0f) ASSERT_EQ(spec.poly(l), first);
    // S(S⁻¹(x)) = x up to rounding of c2 to float: |δS| ≤ S'(c2)·|c2|·2⁻²⁴ ≤ 2⁻²⁵ relative.
    EXPECT_NEAR(first, x, 4e-7 * std::max(x, 1e-3f)) << x;
    EXPECT_EQ(spec.poly.max_value(), first);
  }
  EXPECT_EQ(RgbReflectanceSpectrum(Vec3(0, 0, 0)).poly(550), 0.0f);
  EXPECT_EQ(RgbReflectanceSpectrum(Vec3(1, 1, 1)).poly(550), 1.0f);
}

// The sigmoid S(x) = ½ + x / (2√(1 + x²)) at closed-form points and at infinities.
TEST(RgbToSpectrum, SigmoidPolynomialClosedForms) {
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ((SigmoidPolynomial{0, 0, inf})(500), 1.0f);
  EXPECT_EQ((SigmoidPolynomial{0, 0, -inf})(500), 0.0f);
  EXPECT_EQ((SigmoidPolynomial{1e30f, 0, 0})(500), 1.0f);
  EXPECT_EQ((SigmoidPolynomial{-1e30f, 0, 0})(500), 0.0f);
  EXPECT_EQ((SigmoidPolynomial{0, 0, 0})(500), 0.5f);
  // S(√3) = ½ + √3 / 4; S(−1000) = 1 / (4·10⁶) to first order in 1/x²: ½ − ½·(1 − 1/(2x²)).
  EXPECT_NEAR((SigmoidPolynomial{0, 0, std::sqrt(3.0f)})(700), 0.5 + std::sqrt(3.0) / 4, 1e-7);
  EXPECT_NEAR((SigmoidPolynomial{0, 0, -1000.0f})(700), 2.5e-7, 1e-12);
  // p(λ) = −10⁻³ (λ − 550)²: maximum 0 at 550 nm, so max_value = S(0) = ½.
  const SigmoidPolynomial bump{-1e-3f, 1.1f, -302.5f};
  EXPECT_NEAR(bump.max_value(), 0.5f, 1e-5f);
  EXPECT_NEAR(bump(550), 0.5f, 1e-5f);
  // Increasing p(λ) = 0.01 λ − 5: maximum at 830 nm, p = 3.3.
  const SigmoidPolynomial ramp{0, 0.01f, -5};
  EXPECT_NEAR(ramp.max_value(), 0.5 + 3.3 / (2 * std::sqrt(1 + 3.3 * 3.3)), 1e-6);
}

// (d) rgb (1, 1, 1) as an emitter is D65 of unit luminance: XYZ = D65 white with Y = 1.
TEST(RgbToSpectrum, WhiteIlluminantIsUnitLuminanceD65) {
  const RgbIlluminantSpectrum white(Vec3(1, 1, 1));
  EXPECT_EQ(white.scale, 2.0f);
  const Vec3d xyz = cie().emission_xyz([&](size_t k) {
    return white.scale * white.poly(float(cie().lambda_nm[k])) * cie().d65_unit_luminance(k);
  });
  const Vec3d rgb = xyz_to_srgb(xyz);
  std::cout << "RgbIlluminantSpectrum(1,1,1): XYZ " << str(xyz) << ", linear sRGB " << str(rgb)
            << "\n";
  EXPECT_NEAR(xyz[1], 1.0, 1e-6);
  // CIE 015:2018 Table T.3: D65 white (2°) x = 0.31272, y = 0.32903 → X = 0.95043, Z = 1.08880.
  EXPECT_NEAR(xyz[0], 0.95043, 2e-4);
  EXPECT_NEAR(xyz[2], 1.08880, 2e-4);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[c], 1.0, 1e-3);
}

// The emitter's sample() is scale · upsampled reflectance · unit-luminance D65 at every hero
// wavelength (checked against this file's own D65 interpolation).
TEST(RgbToSpectrum, IlluminantSampleMatchesItsDefinition) {
  const RgbIlluminantSpectrum e(Vec3(17, 12, 4));
  EXPECT_EQ(e.scale, 34.0f);
  const double norm = cie().y_integral / cie().d65_y;
  const CsvTable d = embedded_table("cie_d65_5nm.csv");
  const std::vector<double> dl = d.column("lambda_nm"), dv = d.column("relative_power");
  for (float l = kLambdaMinNm; l < kLambdaMaxNm; l += 7.3f) {
    const SampledWavelengths w = wavelengths_at(l);
    const SampledSpectrum s = e.sample(w);
    for (int i = 0; i < kNumWavelengths; ++i) {
      const double lambda = w.lambda_nm(i);
      const double expected =
          e.scale * e.poly(float(lambda)) * Colorimetry::d65_at(dl, dv, lambda) * norm;
      ASSERT_NEAR(s[i], expected, 1e-5 * std::max(expected, 1.0)) << lambda << " nm";
    }
  }
  // Black: zero everywhere, no NaN from a zero scale; negative components count as 0.
  for (const Vec3 rgb : {Vec3(0, 0, 0), Vec3(-1, -2, -3)}) {
    const RgbIlluminantSpectrum black(rgb);
    EXPECT_EQ(black.scale, 0.0f);
    for (float u = 0; u < 1; u += 0.05f)
      EXPECT_TRUE(black.sample(SampledWavelengths::sample(u)).is_black());
  }
  EXPECT_TRUE(RgbReflectanceSpectrum(Vec3(0, 0, 0)).sample(wavelengths_at(555)).is_black());
}

// (e) The Cornell box light, rgb (17, 12, 4). Mitsuba 3 reads about (17.055, 12.003, 4.050) in
// linear sRGB when the emitter is seen directly. Its srgb_d65 spectrum uses the same convention
// as ours (src/spectra/srgb_d65.cpp: intensity = 2·max(rgb), coefficients of rgb / intensity,
// times its d65 plugin scaled by intensity / 10568, i.e. D65 of Y ≈ 1, as d65.cpp says).
// We measure (16.998, 11.994, 3.995): within 0.15% of the requested (17, 12, 4), while
// Mitsuba's figures are +0.32%, +0.03%, +1.25% off it. The remaining difference to Mitsuba
// (−0.33%, −0.08%, −1.36%) is the fit and interpolation error of Mitsuba's own coefficient
// table at rgb / intensity = (0.5, 0.35, 0.12): 0.05 in blue is 0.0015 in reflectance units,
// the size of a table interpolation error. So we check the convention through the round trip
// (0.5%) and Mitsuba's figures within 1.5%.
TEST(RgbToSpectrum, CornellBoxLightMatchesMitsuba) {
  const RgbIlluminantSpectrum light(Vec3(17, 12, 4));
  EXPECT_EQ(light.scale, 34.0f);
  const Vec3d xyz = cie().emission_xyz([&](size_t k) {
    return light.scale * light.poly(float(cie().lambda_nm[k])) * cie().d65_unit_luminance(k);
  });
  const Vec3d rgb = xyz_to_srgb(xyz);
  const Vec3d requested = {17, 12, 4};
  const Vec3d mitsuba = {17.055, 12.003, 4.050};
  std::cout << "RgbIlluminantSpectrum(17,12,4): linear sRGB " << str(rgb) << " (Mitsuba 3: "
            << str(mitsuba) << ")\n";
  for (int c = 0; c < 3; ++c) {
    RecordProperty("cornell_light_rgb_" + std::to_string(c), std::to_string(rgb[c]));
    EXPECT_NEAR(rgb[c], requested[c], 0.005 * requested[c]) << "channel " << c;
    EXPECT_NEAR(rgb[c], mitsuba[c], 0.015 * mitsuba[c]) << "channel " << c;
  }
}

}  // namespace
}  // namespace spectra
