// Piecewise-constant distributions: the inverse CDF at hand-computed points, chi-square tests of
// 1D and 2D sampling against f / ∫f (with a control that must fail), and the bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>

#include "chi2.h"
#include "spectra/math/distribution_2d.h"

namespace spectra {
namespace {

constexpr int kTests = 3;  // chi-square tests in this suite that must pass (Sidak correction)

TEST(Distribution1D, InverseCdfAtHandComputedPoints) {
  // f = (1, 3, 0, 4) on 4 cells: ∫f = 8/4 = 2, pdf = f/2 = (0.5, 1.5, 0, 2), CDF at the cell
  // edges 0, 1/8, 1/2, 1/2, 1.
  const Distribution1D d({1, 3, 0, 4});
  EXPECT_DOUBLE_EQ(d.integral(), 2.0);
  float pdf = 0;
  size_t cell = 9;
  // u = 1/16 is halfway through the first cell's CDF range: x = 0.125.
  EXPECT_FLOAT_EQ(d.sample(0.0625f, &pdf, &cell), 0.125f);
  EXPECT_EQ(cell, 0u);
  EXPECT_FLOAT_EQ(pdf, 0.5f);
  // u = 0.3: (0.3 − 1/8) / (3/8) = 0.4667 of cell 1, x = (1 + 0.46667)/4.
  EXPECT_NEAR(d.sample(0.3f, &pdf, &cell), (1 + 0.175f / 0.375f) / 4, 1e-6f);
  EXPECT_EQ(cell, 1u);
  EXPECT_FLOAT_EQ(pdf, 1.5f);
  // u = 1/2 sits on the empty cell's zero-width range and must land in cell 3, at its start.
  EXPECT_FLOAT_EQ(d.sample(0.5f, &pdf, &cell), 0.75f);
  EXPECT_EQ(cell, 3u);
  EXPECT_FLOAT_EQ(pdf, 2.0f);
  EXPECT_LT(d.sample(0.99999994f), 1.0f);
  EXPECT_FLOAT_EQ(d.pdf(0.6f), 0.0f);
  EXPECT_FLOAT_EQ(d.pdf(0.9f), 2.0f);
  EXPECT_FLOAT_EQ(d.pdf(1.5f), 0.0f);
}

TEST(Distribution1D, SamplesFollowTheDensityWithinAndAcrossCells) {
  const std::vector<float> f = {0.5f, 2.0f, 0.0f, 7.0f, 1.0f, 0.1f, 3.0f, 0.0f, 4.0f, 2.5f};
  const Distribution1D d(f);
  // Four sub-bins per cell test the uniformity inside cells as well as the cell weights.
  const int sub = 4, bins = int(f.size()) * sub, n = 200000;
  std::vector<double> observed(bins, 0.0), expected(bins, 0.0);
  std::mt19937_64 rng(7);
  for (int i = 0; i < n; ++i) {
    float pdf = 0;
    const float x = d.sample(float(rng() >> 40) * 0x1p-24f, &pdf);
    ASSERT_GE(x, 0.0f);
    ASSERT_LT(x, 1.0f);
    ASSERT_FLOAT_EQ(pdf, d.pdf(x));
    observed[std::min(int(x * bins), bins - 1)] += 1;
  }
  double integral = 0;
  for (int b = 0; b < bins; ++b) {
    expected[b] = d.pdf((b + 0.5f) / bins) / bins * n;
    integral += d.pdf((b + 0.5f) / bins) / bins;
  }
  EXPECT_NEAR(integral, 1.0, 1e-6);
  const test::PearsonResult r = test::pearson_chi2(observed, expected);
  ASSERT_TRUE(r.ok()) << r.error;
  std::cout << "1D: X^2 = " << r.statistic << ", dof " << r.dof << ", p = " << r.p_value << "\n";
  EXPECT_GT(r.p_value, test::sidak_significance(0.01, kTests));
}

// A 2D function with zeros and a 100:1 range, tested on 2 × 2 sub-bins per cell.
std::vector<float> test_function(size_t nu, size_t nv) {
  std::vector<float> f(nu * nv);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> uni(0.01f, 1.0f);
  for (size_t i = 0; i < f.size(); ++i) f[i] = (i % 7 == 3) ? 0.0f : uni(rng) * uni(rng);
  return f;
}

struct Histogram2D {
  std::vector<double> observed;
  int bx, by;
};

Histogram2D sample_histogram(const Distribution2D& d, int bx, int by, int n, uint64_t seed) {
  Histogram2D h{std::vector<double>(size_t(bx) * by, 0.0), bx, by};
  std::mt19937_64 rng(seed);
  for (int i = 0; i < n; ++i) {
    float pdf = 0;
    const Vec2 u(float(rng() >> 40) * 0x1p-24f, float(rng() >> 40) * 0x1p-24f);
    const Vec2 p = d.sample(u, &pdf);
    EXPECT_FLOAT_EQ(pdf, d.pdf(p));
    const int ix = std::min(int(p.x * bx), bx - 1), iy = std::min(int(p.y * by), by - 1);
    h.observed[size_t(iy) * bx + ix] += 1;
  }
  return h;
}

TEST(Distribution2D, SamplesFollowTheDensity) {
  const size_t nu = 12, nv = 7;
  const std::vector<float> f = test_function(nu, nv);
  const Distribution2D d(f, nu, nv);
  const int bx = int(nu) * 2, by = int(nv) * 2, n = 400000;
  const Histogram2D h = sample_histogram(d, bx, by, n, 3);
  std::vector<double> expected(h.observed.size());
  double integral = 0;
  for (int iy = 0; iy < by; ++iy)
    for (int ix = 0; ix < bx; ++ix) {
      const double p = d.pdf(Vec2((ix + 0.5f) / bx, (iy + 0.5f) / by));
      expected[size_t(iy) * bx + ix] = p / (bx * by) * n;
      integral += p / (bx * by);
      // The density is f / ∫f with ∫f = mean of f.
      double mean = 0;
      for (float v : f) mean += v / f.size();
      EXPECT_NEAR(p, f[size_t(iy / 2) * nu + size_t(ix / 2)] / mean, 1e-4 * p + 1e-6);
    }
  EXPECT_NEAR(integral, 1.0, 1e-5);
  const test::PearsonResult r = test::pearson_chi2(h.observed, expected);
  ASSERT_TRUE(r.ok()) << r.error;
  std::cout << "2D: X^2 = " << r.statistic << ", dof " << r.dof << ", p = " << r.p_value << "\n";
  EXPECT_GT(r.p_value, test::sidak_significance(0.01, kTests));
}

// Control: the same samples against the transposed-row density (the rows' order reversed) must
// be rejected, or the test above could not fail.
TEST(Distribution2D, ChiSquareRejectsAWrongDensity) {
  const size_t nu = 12, nv = 7;
  const std::vector<float> f = test_function(nu, nv);
  std::vector<float> flipped(f.size());
  for (size_t v = 0; v < nv; ++v)
    for (size_t u = 0; u < nu; ++u) flipped[v * nu + u] = f[(nv - 1 - v) * nu + u];
  const Distribution2D d(f, nu, nv), wrong(flipped, nu, nv);
  const int bx = int(nu) * 2, by = int(nv) * 2, n = 400000;
  const Histogram2D h = sample_histogram(d, bx, by, n, 5);
  std::vector<double> expected(h.observed.size());
  for (int iy = 0; iy < by; ++iy)
    for (int ix = 0; ix < bx; ++ix)
      expected[size_t(iy) * bx + ix] = wrong.pdf(Vec2((ix + 0.5f) / bx, (iy + 0.5f) / by)) / (bx * by) * n;
  const test::PearsonResult r = test::pearson_chi2(h.observed, expected);
  std::cout << "control: " << (r.ok() ? "X^2 = " + std::to_string(r.statistic) : r.error) << "\n";
  EXPECT_TRUE(!r.ok() || r.p_value < 1e-6);
}

TEST(Distribution2D, ZeroFunctionAndBadInput) {
  const Distribution2D zero(std::vector<float>(6, 0.0f), 3, 2);
  float pdf = 1;
  zero.sample(Vec2(0.3f, 0.6f), &pdf);
  EXPECT_EQ(pdf, 0.0f);
  EXPECT_EQ(zero.pdf(Vec2(0.5f, 0.5f)), 0.0f);
  EXPECT_THROW(Distribution1D({}), std::invalid_argument);
  EXPECT_THROW(Distribution1D({1, -1}), std::invalid_argument);
  EXPECT_THROW(Distribution1D({1, std::numeric_limits<float>::quiet_NaN()}), std::invalid_argument);
  EXPECT_THROW(Distribution1D({1, std::numeric_limits<float>::infinity()}), std::invalid_argument);
  EXPECT_THROW(Distribution2D(std::vector<float>(5, 1.0f), 3, 2), std::invalid_argument);
}

}  // namespace
}  // namespace spectra
