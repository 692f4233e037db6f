// The four-wide elementary functions of the optics (core/src/optics/lanes.h) against libm over
// their whole input ranges: sin and cos of an angle in quarter turns against long double sinl and
// cosl of the same angle (reduced exactly first, so that the reference carries no error of its
// own argument), e^x and e^x − 1 for x ≤ 0 against exp and expm1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>

#include "optics/lanes.h"

namespace {

using spectra::lanes::D4;

// The largest error of `lane_fn` against `reference` over 800 000 inputs ±10^e, e uniform in
// [lo_exponent, hi_exponent] (the sign from `negative_only`); asserts each is within
// `tolerance(reference value)`. The error is absolute or relative as `relative` says.
double worst_error(std::uint32_t seed, double lo_exponent, double hi_exponent, bool negative_only,
                   const std::function<D4(D4)>& lane_fn, const std::function<double(double)>& reference,
                   const std::function<double(double)>& tolerance, bool relative) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> exponent(lo_exponent, hi_exponent), sign(-1, 1);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    double x[4];
    for (double& v : x) {
      v = std::pow(10.0, exponent(rng));
      if (negative_only || sign(rng) < 0) v = -v;
    }
    const D4 y = lane_fn(spectra::lanes::load(x));
    for (int j = 0; j < 4; ++j) {
      const double ref = reference(x[j]), error = std::abs(y[j] - ref);
      worst = std::max(worst, relative ? error / std::abs(ref) : error);
      EXPECT_LE(error, tolerance(ref)) << "x = " << x[j];
      if (error > tolerance(ref)) return worst;
    }
  }
  return worst;
}

const long double kHalfPi = 1.570796326794896619231321691639751442L;
long double quarter_turns_to_radians(double q) { return (long double)std::fmod(q, 4.0) * kHalfPi; }

TEST(LanesMath, SincosQuarterTurnsMatchesLongDoubleLibm) {
  // Up to 8·20 µm·5/360 nm ≈ 2200 quarter turns (the films' phases), and beyond.
  const auto tolerance = [](double ref) { return 2e-16 + 2e-16 * std::abs(ref); };
  const double sin_error = worst_error(
      7, -8, 6.5, false,
      [](D4 q) { D4 s, c; spectra::lanes::sincos_quarter_turns(q, s, c); return s; },
      [](double q) { return double(sinl(quarter_turns_to_radians(q))); }, tolerance, false);
  const double cos_error = worst_error(
      8, -8, 6.5, false,
      [](D4 q) { D4 s, c; spectra::lanes::sincos_quarter_turns(q, s, c); return c; },
      [](double q) { return double(cosl(quarter_turns_to_radians(q))); }, tolerance, false);
  // Whole quarter turns are exact: the reduction leaves 0.
  D4 s, c;
  spectra::lanes::sincos_quarter_turns(D4{0.0, 1.0, 2.0, -1.0}, s, c);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(s[1], 1.0);
  EXPECT_EQ(c[1], 0.0);
  EXPECT_EQ(s[2], 0.0);
  EXPECT_EQ(c[2], -1.0);
  EXPECT_EQ(s[3], -1.0);
  EXPECT_EQ(c[3], 0.0);
  // Beyond the exact range the unbounded form reduces with fmod and takes libm.
  spectra::lanes::sincos_quarter_turns_unbounded(D4{0x1p53, 0x1p60 + 2048, 3e15, 1.0}, s, c);
  EXPECT_EQ(s[0], 0.0);  // 2^53 quarter turns: a whole number of turns
  EXPECT_EQ(c[0], 1.0);
  EXPECT_NEAR(c[2], double(cosl(quarter_turns_to_radians(3e15))), 1e-15);
  EXPECT_EQ(s[3], 1.0);
  std::printf("sincos_quarter_turns: max |error| against long double libm: sin %.3g, cos %.3g\n", sin_error,
              cos_error);
}

TEST(LanesMath, ExpMatchesLibm) {
  const double worst = worst_error(
      11, -10, 2.85, true, [](D4 x) { return spectra::lanes::exp_nonpositive(x); },
      [](double x) { return std::exp(x); }, [](double ref) { return 1e-15 * ref; }, true);  // a few ulp
  const D4 e = spectra::lanes::exp_nonpositive(D4{0.0, -0.0, -708.0, -745.0});
  EXPECT_EQ(e[0], 1.0);
  EXPECT_EQ(e[1], 1.0);
  EXPECT_NEAR(e[2], std::exp(-708.0), 1e-15 * std::exp(-708.0));
  EXPECT_EQ(e[3], 0.0);  // subnormal in libm (5e-324), flushed here
  std::printf("exp_nonpositive: max relative error against libm %.3g\n", worst);
}

TEST(LanesMath, Expm1MatchesLibm) {
  const double worst = worst_error(
      13, -300, 2.9, true, [](D4 x) { return spectra::lanes::expm1_nonpositive(x); },
      [](double x) { return std::expm1(x); }, [](double ref) { return 1e-15 * std::abs(ref); }, true);
  const D4 e = spectra::lanes::expm1_nonpositive(D4{0.0, -0.34657359027997264, -800.0, -1e-300});
  EXPECT_EQ(e[0], 0.0);
  EXPECT_NEAR(e[1], std::expm1(-0.34657359027997264), 1e-16);
  EXPECT_EQ(e[2], -1.0);
  EXPECT_EQ(e[3], -1e-300);
  std::printf("expm1_nonpositive: max relative error against libm %.3g\n", worst);
}

}  // namespace
