// Complex Fresnel amplitudes of one interface against closed forms (normal incidence, the real
// dielectric formulas of fresnel.h, Born & Wolf's conductor reflectance), the branch convention of
// N cosθ, energy conservation with T computed as a Poynting flux, and tmm's zero-thickness rows.
#include "spectra/optics/complex_fresnel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/tmm_reference_cases.h"
#include "spectra/optics/fresnel.h"

namespace spectra {
namespace {

using C = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;
double radians(double degrees) { return degrees * kPi / 180.0; }

TEST(ComplexFresnel, NormalIncidenceAmplitudesAreTheClosedForm) {
  for (const C N : {C(1.5, 0), C(1.33, 0), C(0.27, 2.9), C(2.0, 0.3), C(0.6, 0)}) {
    for (double n0 : {1.0, 1.5}) {
      const auto a = fresnel_amplitudes(1.0, n0, N);
      const C r = (n0 - N) / (n0 + N), t = 2.0 * n0 / (n0 + N);
      EXPECT_LT(std::abs(a.r_s - r), 1e-15) << N;
      EXPECT_LT(std::abs(a.r_p + r), 1e-15) << N;  // Born & Wolf / tmm sign: r_p = −r_s
      EXPECT_LT(std::abs(a.t_s - t), 1e-15) << N;
      EXPECT_LT(std::abs(a.t_p - t), 1e-15) << N;
    }
  }
}

TEST(ComplexFresnel, NormalComponentTakesTheDecayingBranch) {
  // Evanescent past the critical angle: purely imaginary, Im > 0.
  const C evanescent = n_cos_theta(C(1.0, 0.0), 1.5, std::cos(radians(60)));
  EXPECT_EQ(evanescent.real(), 0.0);
  EXPECT_NEAR(evanescent.imag(), std::sqrt(1.5 * 1.5 * 0.75 - 1.0), 1e-15);
  // Absorbing medium: Re > 0 (power flows in) and Im > 0 (it decays), at every angle.
  for (double deg : {0.0, 30.0, 60.0, 89.9, 90.0}) {
    const C y = n_cos_theta(C(0.27, 2.9), 1.0, std::cos(radians(deg)));
    EXPECT_GT(y.real(), 0.0) << deg;
    EXPECT_GT(y.imag(), 0.0) << deg;
    EXPECT_NEAR(std::norm(y * y - (C(0.27, 2.9) * C(0.27, 2.9) - std::pow(std::sin(radians(deg)), 2))),
                0.0, 1e-26);
  }
  // A medium matching the ambient gives exactly n₀cosθ₀, even at grazing incidence in float
  // (√(1 − sin²θ) would lose cos²θ = 1e-8 to rounding).
  EXPECT_EQ(n_cos_theta(std::complex<float>(1.33f, 0.0f), 1.33f, 1e-4f),
            std::complex<float>(1.33f * 1e-4f, 0.0f));
}

TEST(ComplexFresnel, LosslessReflectanceMatchesRealDielectricFresnel) {
  for (double eta : {1.333, 1.5, 2.42, 1.0 / 1.5}) {
    for (double deg = 0; deg <= 90; deg += 2.5) {
      const double c = std::cos(radians(deg));
      const auto p = fresnel_interface(c, 1.0, C(eta, 0.0));
      const auto d = fresnel_dielectric(c, eta);
      EXPECT_NEAR(p.R_s, d.R_s, 1e-14) << eta << " " << deg;
      EXPECT_NEAR(p.R_p, d.R_p, 1e-14) << eta << " " << deg;
      // T is the transmitted Poynting flux, computed independently of R.
      EXPECT_NEAR(p.R_s + p.T_s, 1.0, 1e-14) << eta << " " << deg;
      EXPECT_NEAR(p.R_p + p.T_p, 1.0, 1e-14) << eta << " " << deg;
      if (d.R == 1.0) {  // total internal reflection
        EXPECT_EQ(p.T_s, 0.0);
        EXPECT_EQ(p.T_p, 0.0);
      }
    }
  }
}

TEST(ComplexFresnel, ConductorReflectanceMatchesAndTheRestIsAbsorbed) {
  for (const C N : {C(0.27, 2.9), C(0.47, 2.4), C(1.2, 7.0), C(2.0, 0.3)}) {
    for (double deg = 0; deg < 90; deg += 5) {
      const double c = std::cos(radians(deg));
      const auto p = fresnel_interface(c, 1.0, N);
      const auto f = fresnel_conductor(c, N.real(), N.imag());
      EXPECT_NEAR(p.R_s, f.R_s, 1e-14) << N << " " << deg;
      EXPECT_NEAR(p.R_p, f.R_p, 1e-14) << N << " " << deg;
      // The flux into an absorbing half-space is all the light not reflected.
      EXPECT_NEAR(p.R_s + p.T_s, 1.0, 1e-13) << N << " " << deg;
      EXPECT_NEAR(p.R_p + p.T_p, 1.0, 1e-13) << N << " " << deg;
    }
  }
}

TEST(ComplexFresnel, GrazingIncidenceReflectsEverythingUnlessThereIsNoInterface) {
  for (const C N : {C(1.5, 0), C(0.27, 2.9), C(1.0, 0.5)}) {
    const auto p = fresnel_interface(0.0, 1.0, N);
    EXPECT_EQ(p.R_s, 1.0);
    EXPECT_EQ(p.R_p, 1.0);
    EXPECT_EQ(p.T_s, 0.0);
    EXPECT_EQ(p.T_p, 0.0);
  }
  const auto none = fresnel_interface(0.0, 1.33, C(1.33, 0.0));
  EXPECT_EQ(none.R(), 0.0);
  EXPECT_EQ(none.T(), 1.0);
}

TEST(ComplexFresnel, MatchesTmmAtZeroThickness) {
  int checked = 0;
  for (const auto& c : tmm_reference::cases()) {
    if (c.layers.size() != 1 || c.layers[0].thickness_nm != 0.0) continue;
    const auto a = fresnel_amplitudes(c.cos_theta_i, c.eta_ambient, c.substrate);
    const auto p = fresnel_interface(c.cos_theta_i, c.eta_ambient, c.substrate);
    EXPECT_LT(std::abs(a.r_s - c.r_s), 1e-12) << c.name;
    EXPECT_LT(std::abs(a.r_p - c.r_p), 1e-12) << c.name;
    EXPECT_LT(std::abs(a.t_s - c.t_s), 1e-12) << c.name;
    EXPECT_LT(std::abs(a.t_p - c.t_p), 1e-12) << c.name;
    EXPECT_NEAR(p.R_s, c.R_s, 1e-12) << c.name;
    EXPECT_NEAR(p.R_p, c.R_p, 1e-12) << c.name;
    EXPECT_NEAR(p.T_s, c.T_s, 1e-12) << c.name;
    EXPECT_NEAR(p.T_p, c.T_p, 1e-12) << c.name;
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

TEST(ComplexFresnel, FloatAgreesWithDouble) {
  for (const C N : {C(1.5, 0), C(0.27, 2.9), C(0.8, 0.0)}) {
    for (double deg = 0; deg <= 90; deg += 3) {
      const double c = std::cos(radians(deg));
      const auto d = fresnel_interface(c, 1.0, N);
      const auto f = fresnel_interface(float(c), 1.0f, std::complex<float>(N));
      EXPECT_NEAR(f.R_s, d.R_s, 2e-6) << N << " " << deg;
      EXPECT_NEAR(f.R_p, d.R_p, 2e-6) << N << " " << deg;
      EXPECT_NEAR(f.T_s, d.T_s, 2e-6) << N << " " << deg;
      EXPECT_NEAR(f.T_p, d.T_p, 2e-6) << N << " " << deg;
    }
  }
}

}  // namespace
}  // namespace spectra
