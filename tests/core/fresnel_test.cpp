// Fresnel reflectance against independent closed forms: normal incidence, energy conservation
// with the transmitted power computed here from Snell's law, Brewster's angle, total internal
// reflection, and the real-arithmetic conductor formulas of Born & Wolf.
#include "spectra/optics/fresnel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "spectra/color/embedded_data.h"

namespace spectra {
namespace {

constexpr double kPi = 3.14159265358979323846;
double radians(double degrees) { return degrees * kPi / 180.0; }

TEST(FresnelDielectric, NormalIncidenceMatchesClosedForm) {
  for (double eta : {1.0 / 1.5, 1.333, 1.5, 2.42, 4.0}) {
    const double expected = std::pow((eta - 1) / (eta + 1), 2);
    const auto d = fresnel_dielectric(1.0, eta);
    EXPECT_NEAR(d.R, expected, 1e-15) << eta;
    EXPECT_NEAR(d.R_s, expected, 1e-15) << eta;
    EXPECT_NEAR(d.R_p, expected, 1e-15) << eta;
    EXPECT_NEAR(d.cos_theta_t, -1.0, 1e-15);
    // The same interface seen from the other side reflects the same at normal incidence.
    EXPECT_NEAR(fresnel_dielectric(-1.0, 1.0 / eta).R, expected, 1e-15);
    EXPECT_NEAR(fresnel_dielectric(1.0f, float(eta)).R, float(expected), 1e-7f);
  }
}

// T from the transmitted power: T = (n_t cosθt)/(n_i cosθi) |t|², with the amplitude
// transmission coefficients t_s = 2 n_i cosθi / (n_i cosθi + n_t cosθt) and
// t_p = 2 n_i cosθi / (n_t cosθi + n_i cosθt) (Born & Wolf §1.5.3), θt from Snell's law.
struct Transmittance {
  double T_s, T_p, cos_t;
};
Transmittance transmitted_power(double theta_i, double eta) {
  const double c_i = std::cos(theta_i);
  const double theta_t = std::asin(std::sin(theta_i) / eta);
  const double c_t = std::cos(theta_t);
  const double t_s = 2 * c_i / (c_i + eta * c_t);
  const double t_p = 2 * c_i / (eta * c_i + c_t);
  const double factor = eta * c_t / c_i;
  return {factor * t_s * t_s, factor * t_p * t_p, c_t};
}

TEST(FresnelDielectric, ReflectedPlusTransmittedIsOneAtEveryAngle) {
  for (double eta : {1.333, 1.5, 2.42, 1.0 / 1.5, 1.0 / 2.42}) {
    for (double deg = 0; deg < 90.0; deg += 0.25) {
      const double theta = radians(deg);
      if (eta < 1 && std::sin(theta) >= eta) continue;  // TIR, tested separately
      const Transmittance t = transmitted_power(theta, eta);
      const auto d = fresnel_dielectric(std::cos(theta), eta);
      EXPECT_NEAR(d.R_s + t.T_s, 1.0, 1e-12) << "eta " << eta << " at " << deg << " deg";
      EXPECT_NEAR(d.R_p + t.T_p, 1.0, 1e-12) << "eta " << eta << " at " << deg << " deg";
      EXPECT_NEAR(d.R, 0.5 * (d.R_s + d.R_p), 1e-15);
      EXPECT_NEAR(d.cos_theta_t, -t.cos_t, 1e-9) << deg;
      // Seen from the other side (negative cosine) the relative index is 1/eta_given.
      const auto back = fresnel_dielectric(-std::cos(theta), 1.0 / eta);
      EXPECT_NEAR(back.R_s + t.T_s, 1.0, 1e-12);
      EXPECT_NEAR(back.R_p + t.T_p, 1.0, 1e-12);
      EXPECT_NEAR(back.cos_theta_t, t.cos_t, 1e-9);
      EXPECT_NEAR(back.eta_ti, eta, 1e-15);
      // The float version, per wavelength on the render path, conserves energy to float. Within
      // half a degree of the critical angle R has a near-infinite slope in cosθi, so rounding
      // the input cosine to float alone moves R by up to ~1e-5.
      const auto f = fresnel_dielectric(float(std::cos(theta)), float(eta));
      const bool near_critical = eta < 1 && theta > std::asin(eta) - radians(0.5);
      const double tolerance = near_critical ? 1e-4 : 2e-6;
      EXPECT_NEAR(f.R_s + t.T_s, 1.0, tolerance) << deg;
      EXPECT_NEAR(f.R_p + t.T_p, 1.0, tolerance) << deg;
    }
  }
}

TEST(FresnelDielectric, ParallelReflectanceVanishesAtBrewstersAngle) {
  for (double eta : {1.333, 1.5, 1.78, 2.42, 1.0 / 1.5, 1.0 / 2.42}) {
    const double theta_B = std::atan(eta);
    const auto d = fresnel_dielectric(std::cos(theta_B), eta);
    EXPECT_LT(d.R_p, 1e-28) << eta;
    EXPECT_GT(d.R_s, 1e-3) << eta;  // only p is extinguished
    const auto f = fresnel_dielectric(float(std::cos(theta_B)), float(eta));
    EXPECT_LT(f.R_p, 1e-12f) << eta;
  }
}

TEST(FresnelDielectric, TotalInternalReflectionPastTheCriticalAngle) {
  for (double eta : {1.0 / 1.333, 1.0 / 1.5, 1.0 / 2.42}) {
    const double theta_c = std::asin(eta);
    for (double deg = theta_c * 180 / kPi + 1e-6; deg <= 90.0; deg += 0.1) {
      const auto d = fresnel_dielectric(std::cos(radians(deg)), eta);
      EXPECT_EQ(d.R, 1.0) << deg;
      EXPECT_EQ(d.R_s, 1.0);
      EXPECT_EQ(d.R_p, 1.0);
      EXPECT_EQ(d.cos_theta_t, 0.0);
      const auto f = fresnel_dielectric(float(std::cos(radians(deg))), float(eta));
      if (deg > theta_c * 180 / kPi + 1e-3) {  // beyond float resolution of the angle
        EXPECT_EQ(f.R, 1.0f) << deg;
      }
    }
    // Exactly at the critical angle R has an infinite slope (R ≈ 1 − c·√Δ), so round-off of
    // order ε in cos²θt moves R by ~√ε: it must be 1 to that, and finite.
    const auto at = fresnel_dielectric(std::cos(theta_c), eta);
    EXPECT_GE(at.R, 1.0 - 1e-6);
    EXPECT_LE(at.R, 1.0);
    const auto at_f = fresnel_dielectric(float(std::cos(theta_c)), float(eta));
    EXPECT_GE(at_f.R, 1.0f - 2e-3f);
    EXPECT_LE(at_f.R, 1.0f);
    // Just inside, light is transmitted.
    EXPECT_LT(fresnel_dielectric(std::cos(theta_c - 1e-3), eta).R, 0.99);
  }
}

TEST(FresnelDielectric, HardCasesAreFinite) {
  // Index-matched boundary: no reflection at any angle, even grazing (where 0/0 threatens).
  for (double c : {1.0, 0.5, 0.0, -0.0, -0.5, -1.0}) {
    EXPECT_EQ(fresnel_dielectric(c, 1.0).R, 0.0) << c;
    EXPECT_EQ(fresnel_dielectric(float(c), 1.0f).R, 0.0f) << c;
  }
  // Grazing incidence onto a denser medium reflects everything.
  EXPECT_NEAR(fresnel_dielectric(0.0, 1.5).R, 1.0, 1e-15);
  EXPECT_NEAR(fresnel_dielectric(0.0f, 1.5f).R, 1.0f, 1e-7f);
  EXPECT_GT(fresnel_dielectric(std::cos(radians(89.9)), 1.5).R, 0.98);
  EXPECT_LT(fresnel_dielectric(std::cos(radians(89.9)), 1.5).R, 1.0);
}

// Born & Wolf, Principles of Optics, §14.2 (eqs. 14.2(21)–(24) in real form, a² and b² are
// the squared real and imaginary parts of the complex n·cosθt relative to the ambient medium).
struct BornWolf {
  double R_s, R_p;
};
BornWolf born_wolf_conductor(double theta, double n, double k) {
  const double s = std::sin(theta), c = std::cos(theta), t = std::tan(theta);
  const double u = n * n - k * k - s * s;
  const double root = std::sqrt(u * u + 4 * n * n * k * k);
  const double a2 = 0.5 * (root + u), b2 = 0.5 * (root - u);
  const double a = std::sqrt(a2);
  const double R_s = (a2 + b2 - 2 * a * c + c * c) / (a2 + b2 + 2 * a * c + c * c);
  const double R_p = R_s * (a2 + b2 - 2 * a * s * t + s * s * t * t) /
                     (a2 + b2 + 2 * a * s * t + s * s * t * t);
  return {R_s, R_p};
}

// Au at 600 nm, linearly interpolated in the tabulated n and k of core/data/conductors/Au.csv.
std::pair<double, double> gold_at_600nm() {
  const CsvTable table = embedded_table("conductors/Au.csv");
  const auto lambda = table.column("lambda_nm"), n = table.column("n"), k = table.column("k");
  for (size_t i = 0; i + 1 < lambda.size(); ++i) {
    if (lambda[i] <= 600 && 600 <= lambda[i + 1]) {
      const double w = (600 - lambda[i]) / (lambda[i + 1] - lambda[i]);
      return {n[i] + w * (n[i + 1] - n[i]), k[i] + w * (k[i + 1] - k[i])};
    }
  }
  ADD_FAILURE() << "Au.csv does not cover 600 nm";
  return {0, 0};
}

TEST(FresnelConductor, GoldAtNormalIncidenceMatchesClosedForm) {
  const auto [n, k] = gold_at_600nm();
  ASSERT_GT(k, 2.0);  // a metal: the table is the one we think it is
  const double expected = ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
  const auto d = fresnel_conductor(1.0, n, k);
  EXPECT_NEAR(d.R, expected, 1e-14);
  EXPECT_NEAR(d.R_s, expected, 1e-14);
  EXPECT_NEAR(d.R_p, expected, 1e-14);
  EXPECT_NEAR(fresnel_conductor(1.0f, float(n), float(k)).R, float(expected), 1e-6f);
  // In water (n₁ = 1.333): ((n − n₁)² + k²)/((n + n₁)² + k²).
  const double n1 = 1.333;
  EXPECT_NEAR(fresnel_conductor(1.0, n, k, n1).R,
              ((n - n1) * (n - n1) + k * k) / ((n + n1) * (n + n1) + k * k), 1e-14);
  std::printf("Au 600 nm: n = %.6f, k = %.6f, R(0 deg) = %.6f\n", n, k, d.R);
}

TEST(FresnelConductor, GoldAt45And80DegreesMatchesBornWolf) {
  const auto [n, k] = gold_at_600nm();
  for (double deg : {45.0, 80.0}) {
    const double theta = radians(deg);
    const BornWolf bw = born_wolf_conductor(theta, n, k);
    const auto d = fresnel_conductor(std::cos(theta), n, k);
    EXPECT_NEAR(d.R_s, bw.R_s, 1e-12) << deg;
    EXPECT_NEAR(d.R_p, bw.R_p, 1e-12) << deg;
    EXPECT_NEAR(d.R, 0.5 * (bw.R_s + bw.R_p), 1e-12) << deg;
    const auto f = fresnel_conductor(float(std::cos(theta)), float(n), float(k));
    EXPECT_NEAR(f.R_s, bw.R_s, 2e-6) << deg;
    EXPECT_NEAR(f.R_p, bw.R_p, 2e-6) << deg;
    // Relative to an ambient medium the same formula holds with n/n₁ and k/n₁.
    const double n1 = 1.5;
    const BornWolf bw1 = born_wolf_conductor(theta, n / n1, k / n1);
    const auto d1 = fresnel_conductor(std::cos(theta), n, k, n1);
    EXPECT_NEAR(d1.R_s, bw1.R_s, 1e-12) << deg;
    EXPECT_NEAR(d1.R_p, bw1.R_p, 1e-12) << deg;
    std::printf("Au 600 nm at %g deg: R_s = %.6f (Born & Wolf %.6f), R_p = %.6f (%.6f)\n", deg,
                d.R_s, bw.R_s, d.R_p, bw.R_p);
  }
}

TEST(FresnelConductor, AllTabulatedMetalsStayInZeroOneAndReflectFullyAtGrazing) {
  for (const char* metal : {"Au", "Ag", "Cu", "Al"}) {
    const CsvTable table = embedded_table(std::string("conductors/") + metal + ".csv");
    const auto n = table.column("n"), k = table.column("k");
    for (size_t i = 0; i < n.size(); ++i) {
      for (double deg = 0; deg <= 90.0; deg += 5) {
        const auto f = fresnel_conductor(float(std::cos(radians(deg))), float(n[i]), float(k[i]));
        EXPECT_TRUE(f.R >= 0.0f && f.R <= 1.0f) << metal << " " << i << " " << deg;
        // Born & Wolf's p-form has tanθ, singular at 90°: compare below it.
        if (deg < 90) {
          const BornWolf bw = born_wolf_conductor(radians(deg), n[i], k[i]);
          EXPECT_NEAR(f.R, 0.5 * (bw.R_s + bw.R_p), 3e-6) << metal << " " << i << " " << deg;
        }
      }
      EXPECT_NEAR(fresnel_conductor(0.0f, float(n[i]), float(k[i])).R, 1.0f, 1e-6f) << metal;
    }
  }
}

TEST(FresnelConductor, ZeroExtinctionEqualsTheDielectric) {
  for (double n : {1.333, 1.5, 2.42}) {
    for (double n1 : {1.0, 1.2, 1.6, 3.0}) {  // n1 > n gives total internal reflection
      for (double deg = 0; deg <= 90.0; deg += 0.5) {
        const double c = std::cos(radians(deg));
        const auto conductor = fresnel_conductor(c, n, 0.0, n1);
        const auto dielectric = fresnel_dielectric(c, n / n1);
        // Near the critical angle both have an infinite slope; compare away from it.
        const double sin_c = n / n1;
        if (sin_c < 1 && std::abs(std::sin(radians(deg)) - sin_c) < 1e-6) continue;
        EXPECT_NEAR(conductor.R_s, dielectric.R_s, 1e-12) << n << " " << n1 << " " << deg;
        EXPECT_NEAR(conductor.R_p, dielectric.R_p, 1e-12) << n << " " << n1 << " " << deg;
      }
    }
  }
}

}  // namespace
}  // namespace spectra
