// Tests of the independent (PCG32) and Owen-scrambled Sobol samplers: range, determinism,
// uniformity, the (0,2)-sequence stratification of the Sobol points, decorrelation of the
// padded dimensions, and the convergence of a smooth integral against its closed form.
#include "spectra/render/sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <set>
#include <vector>

#include "chi2.h"
#include "spectra/scene/scene_error.h"

namespace spectra {
namespace {

constexpr double kPiD = 3.14159265358979323846;

using Factory = std::function<std::unique_ptr<Sampler>(uint32_t, uint64_t)>;

struct NamedFactory {
  const char* name;
  Factory make;
};

const NamedFactory kFactories[] = {{"independent", make_independent_sampler},
                                   {"sobol", make_sobol_sampler}};

// A fixed mix of 1D and 2D draws, as a path would make them.
std::vector<float> draw_path(Sampler& s, int px, int py, uint32_t index, int draws = 12) {
  s.start_pixel_sample(px, py, index);
  std::vector<float> v;
  for (int i = 0; i < draws; ++i) {
    if (i % 3 == 2) {
      v.push_back(s.get_1d());
    } else {
      const Vec2 u = s.get_2d();
      v.push_back(u.x);
      v.push_back(u.y);
    }
  }
  return v;
}

TEST(Sampler, ValuesAreInTheHalfOpenUnitInterval) {
  for (const NamedFactory& f : kFactories) {
    auto s = f.make(64, 3);
    for (int py = -2; py < 30; ++py)
      for (int px = -2; px < 30; ++px)
        for (uint32_t i : {0u, 1u, 63u, 64u, 1000u, 0xffffffffu}) {
          for (float x : draw_path(*s, px, py, i, 20)) {
            ASSERT_GE(x, 0.0f) << f.name;
            ASSERT_LT(x, 1.0f) << f.name;
          }
        }
  }
}

TEST(Sampler, DeterministicPerPixelSampleAndSeed) {
  for (const NamedFactory& f : kFactories) {
    auto a = f.make(16, 42);
    auto b = f.make(16, 42);
    const std::vector<float> reference = draw_path(*a, 17, 5, 9);
    // Same numbers from another instance, from a clone, and after unrelated work.
    EXPECT_EQ(draw_path(*b, 17, 5, 9), reference) << f.name;
    draw_path(*a, 3, 3, 1);
    std::unique_ptr<Sampler> c = a->clone();
    EXPECT_EQ(draw_path(*c, 17, 5, 9), reference) << f.name;
    EXPECT_EQ(draw_path(*a, 17, 5, 9), reference) << f.name;
    // Different seed, pixel or sample index: different numbers.
    auto other_seed = f.make(16, 43);
    EXPECT_NE(draw_path(*other_seed, 17, 5, 9), reference) << f.name;
    EXPECT_NE(draw_path(*a, 18, 5, 9), reference) << f.name;
    EXPECT_NE(draw_path(*a, 17, 6, 9), reference) << f.name;
    EXPECT_NE(draw_path(*a, 17, 5, 10), reference) << f.name;
    EXPECT_EQ(a->sample_count(), 16u);
    EXPECT_EQ(a->seed(), 42u);
    EXPECT_FALSE(a->to_string().empty());
  }
}

TEST(Sampler, DifferentSeedsGiveUnrelatedNumbers) {
  // Over many pixels, the first number under seed 1 and under seed 2 are uncorrelated
  // (correlation coefficient within 5 standard errors of 0).
  for (const NamedFactory& f : kFactories) {
    auto a = f.make(1, 1), b = f.make(1, 2);
    const int n = 64 * 64;
    double sxy = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
    int equal = 0;
    for (int p = 0; p < n; ++p) {
      a->start_pixel_sample(p % 64, p / 64, 0);
      b->start_pixel_sample(p % 64, p / 64, 0);
      const double x = a->get_1d(), y = b->get_1d();
      equal += x == y;
      sx += x, sy += y, sxy += x * y, sxx += x * x, syy += y * y;
    }
    const double cov = sxy / n - sx / n * sy / n;
    const double r = cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
    EXPECT_LT(std::fabs(r), 5.0 / std::sqrt(n)) << f.name;
    EXPECT_LT(equal, 3) << f.name;
  }
}

TEST(Sampler, RejectsZeroSampleCount) {
  EXPECT_THROW(make_independent_sampler(0, 0), SceneError);
  EXPECT_THROW(make_sobol_sampler(0, 0), SceneError);
  try {
    make_sobol_sampler(0, 0);
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("sample_count"), std::string::npos) << e.what();
  }
}

// Histogram test of one coordinate stream against the uniform density.
void expect_uniform(const std::vector<float>& values, int bins, const std::string& what) {
  std::vector<double> observed(bins, 0.0);
  for (float v : values) observed[std::min(bins - 1, int(v * bins))] += 1;
  const std::vector<double> expected(bins, double(values.size()) / bins);
  const test::PearsonResult r = test::pearson_chi2(observed, expected);
  ASSERT_TRUE(r.ok()) << r.error;
  // Six such tests in this file.
  EXPECT_GT(r.p_value, test::sidak_significance(0.01, 6))
      << what << ": X^2 = " << r.statistic << ", dof " << r.dof;
}

TEST(IndependentSampler, UniformAndUncorrelatedSuccessiveDraws) {
  auto s = make_independent_sampler(4, 0);
  std::vector<float> first, pairs_cell;
  double sxy = 0, sx = 0, sy = 0;
  int n = 0;
  for (int py = 0; py < 64; ++py)
    for (int px = 0; px < 64; ++px)
      for (uint32_t i = 0; i < 4; ++i) {
        s->start_pixel_sample(px, py, i);
        for (int d = 0; d < 8; ++d) {
          const Vec2 u = s->get_2d();
          first.push_back(u.x);
          // 2D histogram of (x, y) pairs flattened to 1D cells of a 16 x 16 grid.
          pairs_cell.push_back((std::min(15, int(u.x * 16)) * 16 + std::min(15, int(u.y * 16)) +
                                0.5f) /
                               256.0f);
          sxy += double(u.x) * u.y, sx += u.x, sy += u.y, ++n;
        }
      }
  expect_uniform(first, 100, "independent 1D");
  expect_uniform(pairs_cell, 256, "independent 2D");
  const double cov = sxy / n - (sx / n) * (sy / n);
  EXPECT_LT(std::fabs(cov), 5.0 / 12.0 / std::sqrt(n));
}

// --- Sobol ------------------------------------------------------------------------------------

// True when each of the 2^m elementary intervals [a/2^k, (a+1)/2^k) x [b/2^(m-k), ...) of every
// shape k = 0..m holds exactly one of the 2^m points: the (0,m,2)-net property.
bool is_0m2_net(const std::vector<Vec2>& points, int m, std::string* why) {
  const uint32_t n = 1u << m;
  if (points.size() != n) return false;
  for (int k = 0; k <= m; ++k) {
    std::vector<int> count(n, 0);
    for (const Vec2& p : points) {
      const uint32_t a = uint32_t(p.x * float(1u << k));
      const uint32_t b = uint32_t(p.y * float(1u << (m - k)));
      ++count[(a << (m - k)) | b];
    }
    for (uint32_t c = 0; c < n; ++c)
      if (count[c] != 1) {
        *why = "intervals 2^-" + std::to_string(k) + " x 2^-" + std::to_string(m - k) + ": cell " +
               std::to_string(c) + " holds " + std::to_string(count[c]) + " points";
        return false;
      }
  }
  return true;
}

TEST(SobolSampler, TwoDimensionalProjectionsAreZeroTwoNets) {
  // 256 samples of one pixel: each of the first two 2D draws is a (0,8,2)-net, and so are its
  // aligned power-of-two prefixes (the (0,2)-sequence property after shuffling).
  const uint32_t spp = 256;
  for (uint64_t seed : {0ull, 12345ull})
    for (auto [px, py] : {std::pair{0, 0}, std::pair{37, 911}}) {
      auto s = make_sobol_sampler(spp, seed);
      std::vector<Vec2> pair0, pair1;
      for (uint32_t i = 0; i < spp; ++i) {
        s->start_pixel_sample(px, py, i);
        pair0.push_back(s->get_2d());
        pair1.push_back(s->get_2d());
      }
      for (const auto* pts : {&pair0, &pair1})
        for (int m = 0; m <= 8; ++m) {
          for (uint32_t block = 0; block < (spp >> m); ++block) {
            const std::vector<Vec2> sub(pts->begin() + block * (1u << m),
                                        pts->begin() + (block + 1) * (1u << m));
            std::string why;
            EXPECT_TRUE(is_0m2_net(sub, m, &why))
                << "pixel (" << px << ", " << py << "), seed " << seed << ", pair "
                << (pts == &pair0 ? 0 : 1) << ", block " << block << " of 2^" << m << ": " << why;
          }
        }
      // The two pairs are scrambled differently.
      EXPECT_NE(pair0[0].x, pair1[0].x);
    }
}

TEST(SobolSampler, OneDimensionalDrawsAreStratified) {
  // 1D draws (van der Corput, shuffled and scrambled): 256 samples fill the 256 intervals of
  // width 1/256 once each, for the first and a later dimension.
  auto s = make_sobol_sampler(256, 9);
  std::set<int> cells_a, cells_b;
  for (uint32_t i = 0; i < 256; ++i) {
    s->start_pixel_sample(4, 2, i);
    cells_a.insert(int(s->get_1d() * 256));
    s->get_2d();
    cells_b.insert(int(s->get_1d() * 256));
  }
  EXPECT_EQ(cells_a.size(), 256u);
  EXPECT_EQ(cells_b.size(), 256u);
}

TEST(SobolSampler, NonPowerOfTwoSampleCounts) {
  // 100 spp: values in range, and the first 64 samples still form a (0,6,2)-net.
  auto s = make_sobol_sampler(100, 5);
  std::vector<Vec2> pts;
  for (uint32_t i = 0; i < 100; ++i) {
    s->start_pixel_sample(8, 8, i);
    const Vec2 u = s->get_2d();
    ASSERT_LT(u.x, 1.0f);
    ASSERT_LT(u.y, 1.0f);
    if (i < 64) pts.push_back(u);
  }
  std::string why;
  EXPECT_TRUE(is_0m2_net(pts, 6, &why)) << why;
}

TEST(SobolSampler, UniformAcrossPixels) {
  // The scramble randomises every pixel: sample 0 of many pixels is uniform, in each coordinate
  // and dimension.
  auto s = make_sobol_sampler(16, 0);
  std::vector<float> x0, y0, x1, d1;
  for (int py = 0; py < 100; ++py)
    for (int px = 0; px < 100; ++px) {
      s->start_pixel_sample(px, py, 0);
      const Vec2 a = s->get_2d();
      const Vec2 b = s->get_2d();
      x0.push_back(a.x), y0.push_back(a.y), x1.push_back(b.x);
      d1.push_back(s->get_1d());
    }
  expect_uniform(x0, 50, "sobol x, pair 0");
  expect_uniform(y0, 50, "sobol y, pair 0");
  expect_uniform(x1, 50, "sobol x, pair 1");
  expect_uniform(d1, 50, "sobol 1D after two pairs");
}

TEST(SobolSampler, PaddedDimensionsAreUncorrelated) {
  // E[(x0 - 1/2)(x2 - 1/2)] over all samples of all pixels is 0 for independent padding, and
  // 1/12 if two dimensions shared their scramble. Standard error: (1/12) / sqrt(n).
  auto s = make_sobol_sampler(64, 0);
  double sum = 0, sum_1d = 0;
  int n = 0;
  for (int p = 0; p < 256; ++p)
    for (uint32_t i = 0; i < 64; ++i) {
      s->start_pixel_sample(p, 0, i);
      const Vec2 a = s->get_2d(), b = s->get_2d();
      const float c = s->get_1d(), d = s->get_1d();
      sum += (a.x - 0.5) * (b.x - 0.5);
      sum_1d += (c - 0.5) * (d - 0.5);
      ++n;
    }
  EXPECT_LT(std::fabs(sum / n), 5.0 / 12.0 / std::sqrt(n));
  EXPECT_LT(std::fabs(sum_1d / n), 5.0 / 12.0 / std::sqrt(n));
}

TEST(Sampler, SobolConvergesFasterThanIndependentOnASmoothIntegrand) {
  // I = integral over [0,1]^2 of sin(pi x) sin(pi y) = 4 / pi^2. Independent sampling has
  // RMS error sigma / sqrt(N), sigma^2 = 1/4 - 16/pi^4; scrambled Sobol does far better on a
  // smooth integrand (O(N^-1.5) in expectation, Owen 1997).
  const double exact = 4.0 / (kPiD * kPiD);
  const double sigma = std::sqrt(0.25 - 16.0 / std::pow(kPiD, 4));
  const uint32_t spp = 1024;
  const int pixels = 256;
  double rms[2] = {0, 0};
  for (int which = 0; which < 2; ++which) {
    auto s = kFactories[which].make(spp, 77);
    double sq = 0;
    for (int p = 0; p < pixels; ++p) {
      double sum = 0;
      for (uint32_t i = 0; i < spp; ++i) {
        s->start_pixel_sample(p % 16, p / 16, i);
        s->get_1d();  // the integrand's pair is not the first dimension
        const Vec2 u = s->get_2d();
        sum += std::sin(kPiD * u.x) * std::sin(kPiD * u.y);
      }
      const double err = sum / spp - exact;
      sq += err * err;
    }
    rms[which] = std::sqrt(sq / pixels);
  }
  const double independent_expected = sigma / std::sqrt(double(spp));
  // The RMS over 256 pixels estimates sigma/sqrt(N) to ~4.4% (1 standard error).
  EXPECT_NEAR(rms[0], independent_expected, 0.2 * independent_expected);
  EXPECT_LT(rms[1], 0.05 * rms[0]) << "independent RMS " << rms[0] << ", sobol RMS " << rms[1];
  std::cout << "RMS error at " << spp << " spp over " << pixels << " pixels: independent "
            << rms[0] << " (expected " << independent_expected << "), sobol " << rms[1] << "\n";
}

}  // namespace
}  // namespace spectra
