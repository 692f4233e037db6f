// Tests of the warps (core/src/math/warp.cpp) and of the chi-square harness (tests/chi2.h) that
// checks them. Every distribution is tested against its closed-form density; the harness
// itself is checked against tabulated chi-square quantiles and shown to reject wrong pdfs.
#include "spectra/math/warp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "chi2.h"

namespace spectra {
namespace {

using test::chi2_test;
using test::Chi2Options;
using test::ChiSquareResult;

constexpr double kPiD = 3.14159265358979323846;
constexpr int kSamples = 1000000;
// Chi-square tests in this file that a correct implementation must pass (for Sidak).
constexpr int kPassingChi2Tests = 12;

Chi2Options options() {
  Chi2Options o;
  o.test_count = kPassingChi2Tests;
  return o;
}

// Uniform numbers for the non-spherical tests, independent of the samplers under test.
class Uniform {
 public:
  explicit Uniform(uint64_t seed) : rng_(seed) {}
  float operator()() { return float(rng_() >> 40) * 0x1p-24f; }
  Vec2 vec2() {
    const float x = (*this)(), y = (*this)();
    return {x, y};
  }

 private:
  std::mt19937_64 rng_;
};

// --- The harness itself -----------------------------------------------------------------------

TEST(Chi2Harness, IncompleteGammaMatchesClosedForms) {
  // Q(1, x) = exp(-x); Q(1/2, x) = erfc(sqrt(x)); P(a, x) + Q(a, x) = 1.
  for (double x : {1e-3, 0.1, 0.5, 1.0, 2.0, 5.0, 20.0, 100.0}) {
    EXPECT_NEAR(test::regularized_gamma_q(1.0, x), std::exp(-x), 1e-13 * std::exp(-x) + 1e-15)
        << "x = " << x;
    EXPECT_NEAR(test::regularized_gamma_q(0.5, x), std::erfc(std::sqrt(x)),
                1e-12 * std::erfc(std::sqrt(x)) + 1e-15)
        << "x = " << x;
    for (double a : {0.5, 3.0, 50.0, 400.0})
      EXPECT_NEAR(test::regularized_gamma_p(a, x) + test::regularized_gamma_q(a, x), 1.0, 1e-12);
  }
  // Q(n, x) = exp(-x) sum_{k<n} x^k / k! for integer n.
  const double x = 7.5;
  double sum = 0.0, term = 1.0;
  for (int k = 0; k < 10; ++k) {
    sum += term;
    term *= x / (k + 1);
  }
  EXPECT_NEAR(test::regularized_gamma_q(10.0, x), std::exp(-x) * sum, 1e-13);
  EXPECT_TRUE(std::isnan(test::regularized_gamma_q(-1.0, 1.0)));
  EXPECT_EQ(test::regularized_gamma_q(2.0, 0.0), 1.0);
  EXPECT_EQ(test::regularized_gamma_q(2.0, INFINITY), 0.0);
}

TEST(Chi2Harness, SurvivalMatchesTabulatedQuantiles) {
  // Upper 5% and 1% points of the chi-square distribution (NIST/SEMATECH e-Handbook of
  // Statistical Methods, table 1.3.6.7.4).
  struct Quantile {
    int dof;
    double x, p;
  };
  for (const Quantile& q : {Quantile{1, 3.841, 0.05}, Quantile{1, 6.635, 0.01},
                            Quantile{10, 18.307, 0.05}, Quantile{10, 23.209, 0.01},
                            Quantile{100, 124.342, 0.05}, Quantile{100, 135.807, 0.01}})
    EXPECT_NEAR(test::chi2_survival(q.x, q.dof), q.p, 2e-4 * q.p / 0.01)
        << q.dof << " dof at " << q.x;
  // Two degrees of freedom: the survival function is exp(-x/2).
  EXPECT_NEAR(test::chi2_survival(9.0, 2), std::exp(-4.5), 1e-14);
  // Large dof: the Wilson-Hilferty approximation is accurate to ~1e-3 here.
  const double k = 2000, x = 2100;
  const double z = (std::cbrt(x / k) - (1 - 2 / (9 * k))) / std::sqrt(2 / (9 * k));
  EXPECT_NEAR(test::chi2_survival(x, k), 0.5 * std::erfc(z / std::sqrt(2.0)), 1e-3);
}

TEST(Chi2Harness, SidakCorrection) {
  EXPECT_NEAR(test::sidak_significance(0.01, 1), 0.01, 1e-15);
  // (1 - a')^m = 1 - a.
  const double a = test::sidak_significance(0.01, 10);
  EXPECT_NEAR(std::pow(1.0 - a, 10), 0.99, 1e-14);
}

TEST(Chi2Harness, PearsonPoolsSmallBinsAndFlagsImpossibleSamples) {
  // Exact fit: statistic 0, p = 1; the two bins with expected < 5 are pooled into one cell.
  const test::PearsonResult exact = test::pearson_chi2({10, 20, 30, 2, 3}, {10, 20, 30, 2, 3});
  ASSERT_TRUE(exact.ok()) << exact.error;
  EXPECT_EQ(exact.pooled_bins, 2);
  EXPECT_EQ(exact.cells, 4);
  EXPECT_EQ(exact.dof, 3);
  EXPECT_DOUBLE_EQ(exact.statistic, 0.0);
  EXPECT_DOUBLE_EQ(exact.p_value, 1.0);
  // Hand-computed statistic: (12-10)^2/10 + (8-10)^2/10 = 0.8 with 1 dof.
  const test::PearsonResult two = test::pearson_chi2({12, 8}, {10, 10});
  EXPECT_DOUBLE_EQ(two.statistic, 0.8);
  EXPECT_NEAR(two.p_value, std::erfc(std::sqrt(0.4)), 1e-12);
  // A sample where the pdf says none can be is an outright failure.
  const test::PearsonResult impossible = test::pearson_chi2({10, 10, 1}, {10.5, 10.5, 0});
  EXPECT_FALSE(impossible.ok());
  EXPECT_EQ(impossible.p_value, 0.0);
}

TEST(Chi2Harness, AdaptiveSimpsonIntegratesKinksAndSteps) {
  auto cube = [](double x) { return x * x * x; };
  EXPECT_NEAR(test::adaptive_simpson(cube, 0.0, 2.0, 1e-12, 20), 4.0, 1e-12);
  auto step = [](double x) { return x < 0.3 ? 1.0 : 0.0; };
  EXPECT_NEAR(test::adaptive_simpson(step, 0.0, 1.0, 1e-9, 30), 0.3, 1e-7);
  auto kink = [](double x) { return std::fabs(x - 0.37); };
  EXPECT_NEAR(test::adaptive_simpson(kink, 0.0, 1.0, 1e-10, 30),
              0.5 * (0.37 * 0.37 + 0.63 * 0.63), 1e-9);
}

// --- Spherical distributions ------------------------------------------------------------------

// Prints the figures of every spherical test, so a log shows how far from the threshold it is.
void log_result(const char* what, const ChiSquareResult& r) {
  std::cout << what << ": X^2 = " << r.statistic << ", dof " << r.dof << ", p = " << r.p_value
            << " (threshold " << r.significance << "), pdf integral " << r.pdf_integral << "\n";
}

void expect_pass(const char* what, const ChiSquareResult& r) {
  log_result(what, r);
  EXPECT_TRUE(r.passed) << r.report;
}

TEST(WarpChi2, CosineHemisphere) {
  const ChiSquareResult r = chi2_test(
      [](Vec2 u, float) { return std::optional<Vec3>(warp::square_to_cosine_hemisphere(u)); },
      [](Vec3 w) { return w.z > 0 ? w.z / kPiD : 0.0; }, kSamples, options());
  expect_pass("cosine hemisphere", r);
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-6);
}

TEST(WarpChi2, CosineHemispherePdfFunctionIsTheCosineDensity) {
  // The library's pdf, tested by the same harness, and checked pointwise against cos/pi.
  const ChiSquareResult r = chi2_test(
      [](Vec2 u, float) { return std::optional<Vec3>(warp::square_to_cosine_hemisphere(u)); },
      [](Vec3 w) { return double(warp::square_to_cosine_hemisphere_pdf(w)); }, kSamples,
      options());
  expect_pass("cosine hemisphere (library pdf)", r);
  EXPECT_FLOAT_EQ(warp::square_to_cosine_hemisphere_pdf(Vec3(0, 0, 1)), float(1.0 / kPiD));
  EXPECT_FLOAT_EQ(warp::square_to_cosine_hemisphere_pdf(Vec3(0.6f, 0, 0.8f)), float(0.8 / kPiD));
  EXPECT_EQ(warp::square_to_cosine_hemisphere_pdf(Vec3(0, 0, -1)), 0.0f);
}

TEST(WarpChi2, UniformSphere) {
  const ChiSquareResult r = chi2_test(
      [](Vec2 u, float) { return std::optional<Vec3>(warp::square_to_uniform_sphere(u)); },
      [](Vec3) { return double(warp::square_to_uniform_sphere_pdf()); }, kSamples, options());
  expect_pass("uniform sphere", r);
  EXPECT_NEAR(warp::square_to_uniform_sphere_pdf(), 1.0 / (4.0 * kPiD), 1e-8);
}

TEST(WarpChi2, UniformHemisphere) {
  const ChiSquareResult r = chi2_test(
      [](Vec2 u, float) { return std::optional<Vec3>(warp::square_to_uniform_hemisphere(u)); },
      [](Vec3 w) { return w.z > 0 ? 1.0 / (2.0 * kPiD) : 0.0; }, kSamples, options());
  expect_pass("uniform hemisphere", r);
  EXPECT_NEAR(warp::square_to_uniform_hemisphere_pdf(), 1.0 / (2.0 * kPiD), 1e-8);
}

// Closed-form density of a uniform cone: 1 / (2 pi (1 - cos_theta_max)) inside, 0 outside.
double cone_density(Vec3 w, double cos_theta_max) {
  return w.z >= cos_theta_max ? 1.0 / (2.0 * kPiD * (1.0 - cos_theta_max)) : 0.0;
}

TEST(WarpChi2, UniformCone) {
  // A cone narrower than a hemisphere, one wider, and the whole sphere.
  for (float cos_theta_max : {0.3f, -0.45f, -1.0f}) {
    const ChiSquareResult r = chi2_test(
        [=](Vec2 u, float) {
          return std::optional<Vec3>(warp::square_to_uniform_cone(u, cos_theta_max));
        },
        [=](Vec3 w) { return cone_density(w, cos_theta_max); }, kSamples, options());
    log_result("uniform cone", r);
    EXPECT_TRUE(r.passed) << "cos_theta_max " << cos_theta_max << "\n" << r.report;
    EXPECT_NEAR(warp::square_to_uniform_cone_pdf(cos_theta_max),
                1.0 / (2.0 * kPiD * (1.0 - cos_theta_max)), 1e-6);
  }
}

TEST(WarpChi2, TiltedConeAsSeenFromASphereLight) {
  // Light sampling rotates the cone onto the direction of the light: its rim then cuts the
  // bins along a curve, which the quadrature must resolve.
  const Vec3 axis = normalize(Vec3(0.6f, -0.3f, 0.5f));
  const Frame frame(axis);
  const float cos_theta_max = 0.8f;
  const ChiSquareResult r = chi2_test(
      [&](Vec2 u, float) {
        return std::optional<Vec3>(frame.to_world(warp::square_to_uniform_cone(u, cos_theta_max)));
      },
      [&](Vec3 w) {
        return double(dot(w, axis)) >= cos_theta_max
                   ? 1.0 / (2.0 * kPiD * (1.0 - cos_theta_max))
                   : 0.0;
      },
      kSamples, options());
  expect_pass("tilted cone", r);
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-4);
}

TEST(WarpChi2, PeakedLobe) {
  // A Phong-like lobe (n + 1) / (2 pi) cos^n(theta), n = 200, sampled by cos(theta) =
  // u^(1/(n+1)): nearly all samples fall in the top band of bins, most bins are pooled.
  const double n = 200;
  const ChiSquareResult r = chi2_test(
      [&](Vec2 u, float) {
        const double z = std::pow(double(u.x), 1.0 / (n + 1.0));
        const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
        const double phi = 2.0 * kPiD * u.y;
        return std::optional<Vec3>(
            Vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), float(z)));
      },
      [&](Vec3 w) { return w.z > 0 ? (n + 1.0) / (2.0 * kPiD) * std::pow(double(w.z), n) : 0.0; },
      kSamples, options());
  expect_pass("cos^200 lobe", r);
}

TEST(WarpChi2, LightSamplingStyleUseWithFailedSamples) {
  // A sampler that fails for half of its inputs (like a BSDF sample below the surface): its pdf
  // integrates to the probability of success, 1/2, and the harness accepts it.
  const ChiSquareResult r = chi2_test(
      [](Vec2 u, float u1) -> std::optional<Vec3> {
        if (u1 < 0.5f) return std::nullopt;
        return warp::square_to_uniform_sphere(u);
      },
      [](Vec3) { return 0.5 / (4.0 * kPiD); }, kSamples, options());
  expect_pass("uniform sphere, half failed", r);
  EXPECT_NEAR(r.valid_fraction, 0.5, 0.005);
}

// --- The harness rejects wrong pdfs and wrong samplers -----------------------------------------

TEST(WarpChi2, RejectsCosineSamplesAgainstUniformHemispherePdf) {
  const ChiSquareResult r = chi2_test(
      [](Vec2 u, float) { return std::optional<Vec3>(warp::square_to_cosine_hemisphere(u)); },
      [](Vec3 w) { return w.z > 0 ? 1.0 / (2.0 * kPiD) : 0.0; }, kSamples, options());
  log_result("cosine samples vs uniform pdf (must fail)", r);
  EXPECT_FALSE(r.passed) << r.report;
  EXPECT_LT(r.p_value, 1e-12);
  std::cout << r.report;
  // The report explains the failure with heat maps.
  EXPECT_NE(r.report.find("FAILED"), std::string::npos);
  EXPECT_NE(r.report.find("residual"), std::string::npos);
}

TEST(WarpChi2, RejectsSubtlyBiasedSphereSampler) {
  // z = 1 - 2 u^1.03 instead of 1 - 2 u: a 3% bias in the exponent.
  const ChiSquareResult r = chi2_test(
      [](Vec2 u, float) {
        Vec3 w = warp::square_to_uniform_sphere(Vec2(std::pow(u.x, 1.03f), u.y));
        return std::optional<Vec3>(w);
      },
      [](Vec3) { return 1.0 / (4.0 * kPiD); }, kSamples, options());
  log_result("biased sphere (must fail)", r);
  EXPECT_FALSE(r.passed) << r.report;
}

TEST(WarpChi2, RejectsUnnormalisedPdf) {
  // Samples of a cone checked against the density of a slightly wider cone: the shape inside
  // is right, the normalisation is not.
  const ChiSquareResult r = chi2_test(
      [](Vec2 u, float) { return std::optional<Vec3>(warp::square_to_uniform_cone(u, 0.3f)); },
      [](Vec3 w) { return w.z >= 0.3 ? 1.0 / (2.0 * kPiD * (1.0 - 0.28)) : 0.0; }, kSamples,
      options());
  log_result("unnormalised cone pdf (must fail)", r);
  EXPECT_FALSE(r.passed) << r.report;
  EXPECT_NE(r.failure.find("integrates"), std::string::npos) << r.failure;
}

TEST(WarpChi2, RejectsSamplesOutsideTheSupport) {
  // Uniform sphere samples against a hemisphere pdf: half the samples are where the pdf is 0.
  const ChiSquareResult r = chi2_test(
      [](Vec2 u, float) { return std::optional<Vec3>(warp::square_to_uniform_sphere(u)); },
      [](Vec3 w) { return w.z > 0 ? 1.0 / (2.0 * kPiD) : 0.0; }, kSamples, options());
  log_result("sphere samples vs hemisphere pdf (must fail)", r);
  EXPECT_FALSE(r.passed) << r.report;
}

TEST(WarpChi2, RejectsNonUnitDirections) {
  const ChiSquareResult r = chi2_test(
      [](Vec2 u, float) { return std::optional<Vec3>(warp::square_to_uniform_sphere(u) * 1.01f); },
      [](Vec3) { return 1.0 / (4.0 * kPiD); }, 1000, options());
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.bad_directions, 1000);
}

// --- Cone details -----------------------------------------------------------------------------

TEST(Warp, ConeStaysInsideAndIsPreciseWhenNarrow) {
  Uniform uniform(7);
  const float cos_theta_max = std::cos(1e-3f);  // a 1 mrad half-angle: 1 - cos ~ 5e-7
  for (int i = 0; i < 10000; ++i) {
    const Vec3 w = warp::square_to_uniform_cone(uniform.vec2(), cos_theta_max);
    EXPECT_NEAR(norm(w), 1.0f, 1e-6f);
    EXPECT_GE(w.z, cos_theta_max);
    // sin(theta) must be <= sin(theta_max) ~ 1e-3 and not collapse to 0 for every sample.
    EXPECT_LE(std::hypot(w.x, w.y), 1.0001e-3f);
  }
  // Half the samples (by solid angle) lie within theta < theta_max / sqrt(2).
  int inside = 0;
  for (int i = 0; i < 10000; ++i) {
    const Vec3 w = warp::square_to_uniform_cone(uniform.vec2(), cos_theta_max);
    inside += std::hypot(w.x, w.y) < 1e-3f / std::sqrt(2.0f);
  }
  EXPECT_NEAR(inside / 10000.0, 0.5, 0.025);
}

TEST(Warp, DegenerateConeIsADelta) {
  EXPECT_TRUE(std::isinf(warp::square_to_uniform_cone_pdf(1.0f)));
  const Vec3 w = warp::square_to_uniform_cone(Vec2(0.7f, 0.2f), 1.0f);
  EXPECT_EQ(w.z, 1.0f);
  EXPECT_EQ(w.x, 0.0f);
  // Out-of-range cosines are clamped: below -1 is the whole sphere.
  EXPECT_NEAR(warp::square_to_uniform_cone_pdf(-3.0f), 1.0 / (4.0 * kPiD), 1e-8);
}

// --- Concentric disk --------------------------------------------------------------------------

TEST(WarpDisk, KnownPoints) {
  // Centre to centre, edge midpoints to the axes, corners to the diagonals.
  auto expect_at = [](Vec2 u, float x, float y) {
    const Vec2 d = warp::square_to_uniform_disk_concentric(u);
    EXPECT_NEAR(d.x, x, 1e-6f) << "u = (" << u.x << ", " << u.y << ")";
    EXPECT_NEAR(d.y, y, 1e-6f) << "u = (" << u.x << ", " << u.y << ")";
  };
  const float h = float(std::sqrt(0.5));
  expect_at({0.5f, 0.5f}, 0, 0);
  expect_at({1.0f, 0.5f}, 1, 0);
  expect_at({0.5f, 1.0f}, 0, 1);
  expect_at({0.0f, 0.5f}, -1, 0);
  expect_at({0.5f, 0.0f}, 0, -1);
  expect_at({1.0f, 1.0f}, h, h);
  expect_at({0.0f, 0.0f}, -h, -h);
  expect_at({0.75f, 0.5f}, 0.5f, 0);
}

TEST(WarpDisk, SquareBoundaryMapsToCircleAndInteriorInside) {
  for (int i = 0; i <= 100; ++i) {
    const float t = i / 100.0f;
    for (Vec2 u : {Vec2(t, 0), Vec2(t, 1), Vec2(0, t), Vec2(1, t)}) {
      const Vec2 d = warp::square_to_uniform_disk_concentric(u);
      EXPECT_NEAR(std::hypot(d.x, d.y), 1.0f, 1e-6f);
    }
  }
  Uniform uniform(3);
  for (int i = 0; i < 100000; ++i) {
    const Vec2 u = uniform.vec2();
    const Vec2 d = warp::square_to_uniform_disk_concentric(u);
    // Concentric squares map to concentric circles: radius = Chebyshev distance to the centre.
    const float r = std::max(std::fabs(2 * u.x - 1), std::fabs(2 * u.y - 1));
    ASSERT_NEAR(std::hypot(d.x, d.y), r, 2e-6f);
  }
}

TEST(WarpDisk, AreaPreservingJacobian) {
  // The map takes area 1 to area pi with constant density: |det J| = pi everywhere (away from
  // the diagonal seams, where the derivative jumps).
  Uniform uniform(11);
  const double h = 1e-3;
  int checked = 0;
  while (checked < 2000) {
    const Vec2 u = uniform.vec2();
    const double a = 2.0 * u.x - 1.0, b = 2.0 * u.y - 1.0;
    if (std::fabs(std::fabs(a) - std::fabs(b)) < 4 * h || std::fabs(a) < 4 * h ||
        std::fabs(b) < 4 * h || std::fabs(a) > 1 - 4 * h || std::fabs(b) > 1 - 4 * h)
      continue;
    auto at = [](double x, double y) {
      return warp::square_to_uniform_disk_concentric(Vec2(float(x), float(y)));
    };
    const Vec2 px = at(u.x + h, u.y), mx = at(u.x - h, u.y);
    const Vec2 py = at(u.x, u.y + h), my = at(u.x, u.y - h);
    const double j00 = (px.x - mx.x) / (2 * h), j10 = (px.y - mx.y) / (2 * h);
    const double j01 = (py.x - my.x) / (2 * h), j11 = (py.y - my.y) / (2 * h);
    EXPECT_NEAR(std::fabs(j00 * j11 - j01 * j10), kPiD, 2e-2)
        << "u = (" << u.x << ", " << u.y << ")";
    ++checked;
  }
}

TEST(WarpDisk, UniformOverEqualAreaCells) {
  // Cells of equal area: 20 rings equal in r^2, times 40 sectors.
  const int rings = 20, sectors = 40, n = kSamples;
  std::vector<double> observed(rings * sectors, 0.0);
  Uniform uniform(5);
  for (int i = 0; i < n; ++i) {
    const Vec2 d = warp::square_to_uniform_disk_concentric(uniform.vec2());
    double phi = std::atan2(d.y, d.x);
    if (phi < 0) phi += 2 * kPiD;
    const int ir = std::min(rings - 1, int((d.x * d.x + d.y * d.y) * rings));
    const int is = std::min(sectors - 1, int(phi / (2 * kPiD) * sectors));
    observed[ir * sectors + is] += 1;
  }
  const std::vector<double> expected(rings * sectors, double(n) / (rings * sectors));
  const test::PearsonResult r = test::pearson_chi2(observed, expected);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_GT(r.p_value, test::sidak_significance(0.01, kPassingChi2Tests))
      << "X^2 = " << r.statistic << ", dof " << r.dof;
}

// --- Triangle ---------------------------------------------------------------------------------

TEST(WarpTriangle, InsideAndUniformOverSubTriangles) {
  // Split the triangle b1, b2 >= 0, b1 + b2 <= 1 into k^2 congruent sub-triangles (a k x k grid
  // of squares cut by their anti-diagonals); each must receive the same share.
  const int k = 16, n = kSamples;
  // Bin (square, half): the lower half of square (ix, iy) exists when ix + iy <= k - 1, the
  // upper half when ix + iy <= k - 2. Halves outside the triangle expect nothing, so a sample
  // outside fails the test.
  auto bin = [k](int ix, int iy, bool upper) { return (iy * k + ix) * 2 + (upper ? 1 : 0); };
  std::vector<double> observed(2 * k * k, 0.0), expected(2 * k * k, 0.0);
  for (int iy = 0; iy < k; ++iy)
    for (int ix = 0; ix < k; ++ix) {
      if (ix + iy <= k - 1) expected[bin(ix, iy, false)] = double(n) / (k * k);
      if (ix + iy <= k - 2) expected[bin(ix, iy, true)] = double(n) / (k * k);
    }
  Uniform uniform(13);
  double m1 = 0, m2 = 0, m11 = 0, m12 = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2 b = warp::square_to_uniform_triangle(uniform.vec2());
    ASSERT_GE(b.x, 0.0f);
    ASSERT_GE(b.y, 0.0f);
    ASSERT_LE(b.x + b.y, 1.0f + 1e-6f);
    m1 += b.x;
    m2 += b.y;
    m11 += double(b.x) * b.x;
    m12 += double(b.x) * b.y;
    const double x = double(b.x) * k, y = double(b.y) * k;
    const int ix = std::min(k - 1, int(x)), iy = std::min(k - 1, int(y));
    // On the hypotenuse's squares a rounding excess of b1 + b2 over 1 stays in the lower half.
    const bool upper = ix + iy <= k - 2 && (x - ix) + (y - iy) > 1.0;
    observed[bin(ix, iy, upper)] += 1;
  }
  const test::PearsonResult r = test::pearson_chi2(observed, expected);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_GT(r.p_value, test::sidak_significance(0.01, kPassingChi2Tests))
      << "X^2 = " << r.statistic << ", dof " << r.dof;
  // Moments of the uniform (Dirichlet(1,1,1)) barycentrics: E[b] = 1/3, E[b1^2] = 1/6,
  // E[b1 b2] = 1/12; the standard errors are below 3e-4, so 2e-3 is a wide margin.
  EXPECT_NEAR(m1 / n, 1.0 / 3.0, 2e-3);
  EXPECT_NEAR(m2 / n, 1.0 / 3.0, 2e-3);
  EXPECT_NEAR(m11 / n, 1.0 / 6.0, 2e-3);
  EXPECT_NEAR(m12 / n, 1.0 / 12.0, 2e-3);
}

}  // namespace
}  // namespace spectra
