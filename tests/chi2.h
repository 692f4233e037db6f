#pragma once
// Chi-square goodness-of-fit tests for sampling routines: does a sampler draw directions with the
// density its pdf() claims? The test follows the one of pbrt-v4 (bsdfs_test.cpp) and Mitsuba 3
// (mitsuba.python.chi2), written anew here:
//   1. draw N directions with independent uniform numbers and count them in bins over
//      (cos theta, phi), which are equal-area on the sphere;
//   2. integrate pdf() over each bin (nested adaptive Simpson) to get the expected counts;
//   3. pool the bins whose expected count is below 5 (Pearson's statistic is only chi-square
//      distributed when every expected count is large enough), compute Pearson's statistic
//      X^2 = sum (O - E)^2 / E and its p-value from the chi-square distribution with
//      (cells - 1) degrees of freedom;
//   4. accept when p exceeds the significance level, Sidak-corrected for the number of tests
//      of the suite, alpha' = 1 - (1 - alpha)^(1/m), so that a correct suite fails with
//      probability alpha overall.
// It also checks that the pdf integrates to the fraction of valid samples (1 for a sampler
// that never fails), and that every sample is a finite unit vector.
//
// It is generic: a BSDF test binds wo and samples wi (u1 picks the lobe), a light test samples
// directions from a reference point. The bins are fixed in the local frame, so a strongly peaked
// lobe lands in few bins: raise cos_theta_bins (or test in a frame around the lobe) to resolve
// its shape. The p-value uses the regularized incomplete gamma function
// evaluated as in Press et al., "Numerical Recipes" 3rd ed., section 6.2 (series for x < a + 1,
// Lentz's continued fraction otherwise).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "spectra/math/vector.h"

namespace spectra::test {

// ---------------------------------------------------------------------------------------------
// Incomplete gamma function and chi-square distribution.

namespace detail {
// exp(-x) x^a / Gamma(a), the common prefactor of the series and the continued fraction.
inline double gamma_prefactor(double a, double x) {
  return std::exp(-x + a * std::log(x) - std::lgamma(a));
}
constexpr double kGammaEps = 1e-15;
// Enough for a up to ~1e8: the series needs O(sqrt(a)) terms near x = a, the fraction fewer.
constexpr int kGammaMaxIterations = 100000;
}  // namespace detail

// P(a, x) = gamma(a, x) / Gamma(a) by its power series; converges quickly for x < a + 1.
inline double gamma_p_series(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < detail::kGammaMaxIterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::fabs(term) < std::fabs(sum) * detail::kGammaEps) break;
  }
  return sum * detail::gamma_prefactor(a, x);
}

// Q(a, x) = Gamma(a, x) / Gamma(a) by its continued fraction (modified Lentz); x >= a + 1.
inline double gamma_q_continued_fraction(double a, double x) {
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < detail::kGammaMaxIterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < detail::kGammaEps) break;
  }
  return detail::gamma_prefactor(a, x) * h;
}

// Regularized lower incomplete gamma P(a, x), a > 0, x >= 0. NaN for arguments outside.
inline double regularized_gamma_p(double a, double x) {
  if (!(a > 0.0) || !(x >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  return x < a + 1.0 ? gamma_p_series(a, x) : 1.0 - gamma_q_continued_fraction(a, x);
}

// Regularized upper incomplete gamma Q(a, x) = 1 - P(a, x), computed directly in its tail so
// that tiny p-values keep their relative precision.
inline double regularized_gamma_q(double a, double x) {
  if (!(a > 0.0) || !(x >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return 1.0;
  if (std::isinf(x)) return 0.0;
  return x < a + 1.0 ? 1.0 - gamma_p_series(a, x) : gamma_q_continued_fraction(a, x);
}

// Probability that a chi-square variable with `dof` degrees of freedom exceeds `statistic`.
inline double chi2_survival(double statistic, double dof) {
  return regularized_gamma_q(0.5 * dof, 0.5 * statistic);
}

// Per-test significance that keeps the family-wise error rate at alpha over test_count
// independent tests (Sidak 1967).
inline double sidak_significance(double alpha, int test_count) {
  return 1.0 - std::pow(1.0 - alpha, 1.0 / std::max(1, test_count));
}

// ---------------------------------------------------------------------------------------------
// Pearson's chi-square test on arbitrary histograms.

struct PearsonResult {
  double statistic = 0.0;
  int dof = 0;  // cells - 1
  double p_value = 0.0;
  int cells = 0;             // cells after pooling
  int pooled_bins = 0;       // bins whose expected count was below the minimum
  double pooled_expected = 0.0;
  double impossible_observations = 0.0;  // observations in bins of expected count exactly 0
  std::string error;         // non-empty when the test cannot be carried out or fails outright
  bool ok() const { return error.empty(); }
};

// Pools every bin with expected < min_expected into one cell (folded into the smallest regular
// cell when the pool itself stays below the minimum), then computes Pearson's statistic.
// Observations in bins that should be empty (expected exactly 0) fail the test outright.
inline PearsonResult pearson_chi2(const std::vector<double>& observed,
                                  const std::vector<double>& expected,
                                  double min_expected = 5.0) {
  PearsonResult r;
  if (observed.size() != expected.size()) {
    r.error = "observed and expected histograms differ in size";
    return r;
  }
  std::vector<double> cell_observed, cell_expected;
  double pool_observed = 0.0;
  for (size_t i = 0; i < observed.size(); ++i) {
    if (!(expected[i] >= 0.0) || !std::isfinite(expected[i])) {
      r.error = "expected count of bin " + std::to_string(i) + " is negative or not finite";
      return r;
    }
    if (expected[i] == 0.0) r.impossible_observations += observed[i];
    if (expected[i] < min_expected) {
      ++r.pooled_bins;
      pool_observed += observed[i];
      r.pooled_expected += expected[i];
    } else {
      cell_observed.push_back(observed[i]);
      cell_expected.push_back(expected[i]);
    }
  }
  if (r.impossible_observations > 0.0) {
    std::ostringstream s;
    s << r.impossible_observations << " samples fell in bins where the pdf is zero";
    r.error = s.str();
    r.statistic = std::numeric_limits<double>::infinity();
    r.p_value = 0.0;
    return r;
  }
  if (r.pooled_expected >= min_expected) {
    cell_observed.push_back(pool_observed);
    cell_expected.push_back(r.pooled_expected);
  } else if (r.pooled_expected > 0.0 && !cell_expected.empty()) {
    const size_t smallest = size_t(std::min_element(cell_expected.begin(), cell_expected.end()) -
                                   cell_expected.begin());
    cell_observed[smallest] += pool_observed;
    cell_expected[smallest] += r.pooled_expected;
  }
  r.cells = int(cell_expected.size());
  if (r.cells < 2) {
    r.error = "fewer than 2 cells with an expected count of at least " +
              std::to_string(min_expected) + ": use more samples or fewer bins";
    return r;
  }
  for (size_t i = 0; i < cell_expected.size(); ++i) {
    const double diff = cell_observed[i] - cell_expected[i];
    r.statistic += diff * diff / cell_expected[i];
  }
  r.dof = r.cells - 1;
  r.p_value = chi2_survival(r.statistic, r.dof);
  return r;
}

// ---------------------------------------------------------------------------------------------
// Numerical integration.

namespace detail {
template <class F>
double simpson_recurse(const F& f, double a, double b, double fa, double fm, double fb,
                       double whole, double eps, int depth) {
  const double m = 0.5 * (a + b);
  const double flm = f(0.5 * (a + m)), frm = f(0.5 * (m + b));
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm);
  const double right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  const double delta = left + right - whole;
  if (depth <= 0 || std::fabs(delta) <= 15.0 * eps) return left + right + delta / 15.0;
  return simpson_recurse(f, a, m, fa, flm, fm, left, 0.5 * eps, depth - 1) +
         simpson_recurse(f, m, b, fm, frm, fb, right, 0.5 * eps, depth - 1);
}
}  // namespace detail

// Adaptive Simpson quadrature of f over [a, b] to absolute tolerance eps (Lyness 1969, with the
// Richardson correction). The interval starts as `panels` pieces so that a narrow feature
// between the first nodes is not mistaken for a flat function.
template <class F>
double adaptive_simpson(const F& f, double a, double b, double eps, int max_depth,
                        int panels = 4) {
  double total = 0.0;
  const double h = (b - a) / panels;
  double fa = f(a);
  for (int i = 0; i < panels; ++i) {
    const double x0 = a + i * h, x1 = (i + 1 == panels) ? b : a + (i + 1) * h;
    const double fm = f(0.5 * (x0 + x1)), fb = f(x1);
    const double whole = (x1 - x0) / 6.0 * (fa + 4.0 * fm + fb);
    total += detail::simpson_recurse(f, x0, x1, fa, fm, fb, whole, eps / panels, max_depth);
    fa = fb;
  }
  return total;
}

// ---------------------------------------------------------------------------------------------
// The spherical test.

struct Chi2Options {
  int cos_theta_bins = 20;  // equal widths in cos(theta) on [-1, 1]: equal areas
  int phi_bins = 40;        // equal widths in phi on [0, 2 pi)
  double significance = 0.01;
  int test_count = 1;  // chi-square tests in the suite, for the Sidak correction
  double min_expected = 5.0;
  uint64_t seed = 0x5eed;
  // Absolute tolerance of each bin's pdf integral (the integral over the sphere is ~1) and the
  // recursion limit of each of the two nested quadratures.
  double integration_eps = 1e-9;
  int integration_max_depth = 14;
  // When set, the pdf must integrate to this; otherwise to the fraction of valid samples.
  std::optional<double> expected_integral;
  // Allowed |integral - target|, on top of 4 binomial standard deviations of the valid fraction.
  double integral_tolerance = 1e-3;
  double unit_length_tolerance = 1e-3;  // allowed | |w| - 1 | of a sampled direction
};

struct ChiSquareResult {
  bool passed = false;
  double statistic = 0.0;
  int dof = 0;
  double p_value = 0.0;
  double significance = 0.0;  // per-test level after the Sidak correction
  double pdf_integral = 0.0;  // integral of the pdf over the sphere
  double valid_fraction = 0.0;
  int64_t invalid_samples = 0;      // sample() returned nothing
  int64_t bad_directions = 0;       // not finite or not of unit length
  std::string failure;              // why it failed, empty when passed
  std::string report;               // summary, and heat maps when it failed
};

namespace detail {

// Characters from light to dark for the heat maps.
inline char shade(double value, double max_value) {
  static const char kRamp[] = " .:-=+*#%@";
  constexpr int kLevels = int(sizeof(kRamp)) - 2;
  if (!(max_value > 0.0) || !(value > 0.0)) return ' ';
  const int level = int(std::ceil(value / max_value * kLevels));
  return kRamp[std::clamp(level, 1, kLevels)];
}

// Residual (O - E) / sqrt(E) of one bin: '.' within 2 sigma, 'o'/'u' over/under by 2 to 4,
// 'O'/'U' beyond 4, '!' for samples where none are expected.
inline char residual_mark(double observed, double expected) {
  if (expected <= 0.0) return observed > 0.0 ? '!' : ' ';
  const double r = (observed - expected) / std::sqrt(expected);
  if (std::fabs(r) < 2.0) return '.';
  if (r > 0.0) return r < 4.0 ? 'o' : 'O';
  return r > -4.0 ? 'u' : 'U';
}

inline Vec3 direction_from(double cos_theta, double phi) {
  const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
  return {float(sin_theta * std::cos(phi)), float(sin_theta * std::sin(phi)), float(cos_theta)};
}

}  // namespace detail

// Draws sample_count samples from sample(u, u1) with independent uniform numbers and tests
// them against pdf(w), a density per steradian. sample() returns std::nullopt for a failed
// sample (e.g. a BSDF sample below the surface); pdf() must integrate to the probability of a
// valid sample.
inline ChiSquareResult chi2_test(const std::function<std::optional<Vec3>(Vec2 u, float u1)>& sample,
                                 const std::function<double(Vec3)>& pdf, int sample_count,
                                 const Chi2Options& options = {}) {
  ChiSquareResult result;
  const int nz = options.cos_theta_bins, nphi = options.phi_bins;
  if (sample_count <= 0 || nz <= 0 || nphi <= 0) {
    result.failure = "chi2_test needs a positive sample count and bin counts";
    result.report = result.failure;
    return result;
  }
  const double two_pi = 2.0 * 3.14159265358979323846;
  const size_t bins = size_t(nz) * size_t(nphi);

  // 1. Histogram of the samples. The uniform numbers come from the standard library, not from
  // the samplers under test, and have 24 random bits like ours.
  std::mt19937_64 rng(options.seed);
  auto uniform = [&rng]() { return float(rng() >> 40) * 0x1p-24f; };
  std::vector<double> observed(bins, 0.0);
  std::string first_bad;
  for (int i = 0; i < sample_count; ++i) {
    const float u0 = uniform(), u1 = uniform(), u2 = uniform();
    const std::optional<Vec3> w = sample(Vec2(u0, u1), u2);
    if (!w) {
      ++result.invalid_samples;
      continue;
    }
    const double len = std::sqrt(double(w->x) * w->x + double(w->y) * w->y + double(w->z) * w->z);
    if (!is_finite(*w) || !(std::fabs(len - 1.0) <= options.unit_length_tolerance)) {
      if (result.bad_directions++ == 0) {
        std::ostringstream s;
        s << "(" << w->x << ", " << w->y << ", " << w->z << ") from u = (" << u0 << ", " << u1
          << "), u1 = " << u2;
        first_bad = s.str();
      }
      continue;
    }
    const double z = std::clamp(double(w->z) / len, -1.0, 1.0);
    double phi = std::atan2(double(w->y), double(w->x));
    if (phi < 0.0) phi += two_pi;
    const int iz = std::clamp(int((z + 1.0) * 0.5 * nz), 0, nz - 1);
    const int iphi = std::clamp(int(phi / two_pi * nphi), 0, nphi - 1);
    observed[size_t(iz) * nphi + iphi] += 1.0;
  }
  result.valid_fraction = double(sample_count - result.invalid_samples) / sample_count;

  // 2. Expected counts: the pdf integrated over each bin, with dw = dcos(theta) dphi.
  bool bad_pdf = false;
  std::string bad_pdf_example;
  auto density = [&](double cos_theta, double phi) {
    const Vec3 w = detail::direction_from(cos_theta, phi);
    const double p = pdf(w);
    if (!std::isfinite(p) || p < 0.0) {
      if (!bad_pdf) {
        std::ostringstream s;
        s << "pdf(" << w.x << ", " << w.y << ", " << w.z << ") = " << p;
        bad_pdf_example = s.str();
      }
      bad_pdf = true;
      return 0.0;
    }
    return p;
  };
  std::vector<double> expected(bins, 0.0);
  // Each edge is computed once from its index, so neighbouring bins share it exactly and the
  // edge cos(theta) = 0 is exactly 0 (a pdf that is zero below the horizon then integrates to
  // exactly 0 there, which the impossible-sample check relies on).
  auto z_edge = [nz](int i) { return -1.0 + 2.0 * i / nz; };
  auto phi_edge = [nphi, two_pi](int i) { return two_pi * i / nphi; };
  for (int iz = 0; iz < nz && !bad_pdf; ++iz) {
    const double z0 = z_edge(iz), z1 = z_edge(iz + 1);
    for (int iphi = 0; iphi < nphi && !bad_pdf; ++iphi) {
      const double phi0 = phi_edge(iphi), phi1 = phi_edge(iphi + 1);
      const double eps = options.integration_eps;
      const int depth = options.integration_max_depth;
      auto over_phi = [&](double z) {
        return adaptive_simpson([&](double phi) { return density(z, phi); }, phi0, phi1,
                                eps / (z1 - z0), depth);
      };
      const double integral = adaptive_simpson(over_phi, z0, z1, eps, depth);
      expected[size_t(iz) * nphi + iphi] = std::max(0.0, integral);
      result.pdf_integral += integral;
    }
  }
  for (double& e : expected) e *= sample_count;

  // 3. Pearson's test and the other checks, in the order a reader would want them reported.
  const PearsonResult pearson = pearson_chi2(observed, expected, options.min_expected);
  result.statistic = pearson.statistic;
  result.dof = pearson.dof;
  result.p_value = pearson.p_value;
  result.significance = sidak_significance(options.significance, options.test_count);

  const double target = options.expected_integral.value_or(result.valid_fraction);
  const double p_valid = result.valid_fraction;
  const double integral_allowed =
      options.integral_tolerance + 4.0 * std::sqrt(p_valid * (1.0 - p_valid) / sample_count);
  std::ostringstream failure;
  if (bad_pdf) {
    failure << "the pdf is negative or not finite: " << bad_pdf_example;
  } else if (result.bad_directions > 0) {
    failure << result.bad_directions << " sampled directions are not finite unit vectors, e.g. "
            << first_bad;
  } else if (!(std::fabs(result.pdf_integral - target) <= integral_allowed)) {
    failure << "the pdf integrates to " << result.pdf_integral << " over the sphere, expected "
            << target << (options.expected_integral ? "" : " (the fraction of valid samples)")
            << " within " << integral_allowed;
  } else if (!pearson.ok()) {
    failure << pearson.error;
  } else if (!(result.p_value > result.significance)) {
    failure << "the samples do not follow the pdf: p-value " << result.p_value
            << " is below the significance level " << result.significance;
  }
  result.failure = failure.str();
  result.passed = result.failure.empty();

  // 4. Report.
  std::ostringstream report;
  report << "chi-square test: " << (result.passed ? "passed" : "FAILED") << "\n"
         << "  samples " << sample_count << ", invalid " << result.invalid_samples
         << ", bad directions " << result.bad_directions << "\n"
         << "  bins " << nz << " (cos theta) x " << nphi << " (phi), cells after pooling "
         << pearson.cells << " (" << pearson.pooled_bins << " bins pooled, expected "
         << pearson.pooled_expected << ")\n"
         << "  X^2 = " << result.statistic << " with " << result.dof << " dof, p = "
         << result.p_value << ", significance " << result.significance << " (alpha "
         << options.significance << ", Sidak over " << options.test_count << " tests)\n"
         << "  pdf integral " << result.pdf_integral << ", valid fraction "
         << result.valid_fraction << "\n";
  if (!result.passed) {
    report << "  reason: " << result.failure << "\n";
    const double max_count = std::max(*std::max_element(observed.begin(), observed.end()),
                                      *std::max_element(expected.begin(), expected.end()));
    auto map = [&](const char* title, auto cell) {
      report << "  " << title << " (rows: cos theta from +1 down to -1; columns: phi from 0 to "
                                 "2 pi)\n";
      for (int iz = nz - 1; iz >= 0; --iz) {
        report << "  " << std::showpos << std::fixed;
        report.precision(2);
        report << (-1.0 + (iz + 0.5) * 2.0 / nz) << std::noshowpos << std::defaultfloat << " |";
        for (int iphi = 0; iphi < nphi; ++iphi) report << cell(size_t(iz) * nphi + iphi);
        report << "|\n";
      }
    };
    map("observed", [&](size_t i) { return detail::shade(observed[i], max_count); });
    map("expected", [&](size_t i) { return detail::shade(expected[i], max_count); });
    map("residual (O-E)/sqrt(E): '.' |r|<2, o/u over/under 2..4, O/U beyond 4, ! unexpected",
        [&](size_t i) { return detail::residual_mark(observed[i], expected[i]); });
    report.precision(6);
  }
  result.report = report.str();
  return result;
}

}  // namespace spectra::test
