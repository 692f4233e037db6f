// The Airy thin film against independent references: tmm (tools/tmm_reference.py, every hard case
// it covers), the bare interface at zero thickness and for index-matched films, the
// quarter-wave anti-reflection closed form, Airy's closed form for a free-standing plate
// (Born & Wolf §7.6.1), energy conservation, total internal reflection and grazing incidence.
#include "spectra/optics/airy_film.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "core/tmm_reference_cases.h"
#include "spectra/optics/complex_fresnel.h"

namespace spectra {
namespace {

using C = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;
double radians(double degrees) { return degrees * kPi / 180.0; }

void expect_rt_near(const PolarizedRT<double>& a, const PolarizedRT<double>& b, double tol,
                    const std::string& what) {
  EXPECT_NEAR(a.R_s, b.R_s, tol) << what;
  EXPECT_NEAR(a.R_p, b.R_p, tol) << what;
  EXPECT_NEAR(a.T_s, b.T_s, tol) << what;
  EXPECT_NEAR(a.T_p, b.T_p, tol) << what;
}

TEST(ThinFilm, MatchesTmmOnEveryHardCase) {
  int checked = 0;
  for (const auto& c : tmm_reference::cases()) {
    if (c.layers.size() != 1) continue;
    const C film(c.layers[0].n, c.layers[0].k);
    const double d = c.layers[0].thickness_nm;
    const double tol = c.tolerance;  // 1e-10, or looser where the case is ill-conditioned
    const auto p = airy_film(c.cos_theta_i, c.eta_ambient, film, d, c.substrate, c.wavelength_nm);
    const auto a =
        airy_film_amplitudes(c.cos_theta_i, c.eta_ambient, film, d, c.substrate, c.wavelength_nm);
    expect_rt_near(p, {c.R_s, c.R_p, c.T_s, c.T_p}, tol, c.name);
    EXPECT_LT(std::abs(a.r_s - c.r_s), tol) << c.name;
    EXPECT_LT(std::abs(a.r_p - c.r_p), tol) << c.name;
    EXPECT_LT(std::abs(a.t_s - c.t_s), tol) << c.name;
    EXPECT_LT(std::abs(a.t_p - c.t_p), tol) << c.name;
    for (double v : {p.R_s, p.R_p, p.T_s, p.T_p}) EXPECT_TRUE(std::isfinite(v)) << c.name;
    // Float, the renderer's precision, on the same cases.
    const auto f = airy_film(float(c.cos_theta_i), float(c.eta_ambient), std::complex<float>(film),
                             float(d), std::complex<float>(c.substrate), float(c.wavelength_nm));
    const double ftol = d > 5000 ? 2e-3 : 2e-4;
    EXPECT_NEAR(f.R_s, c.R_s, ftol) << c.name;
    EXPECT_NEAR(f.R_p, c.R_p, ftol) << c.name;
    EXPECT_NEAR(f.T_s, c.T_s, ftol) << c.name;
    EXPECT_NEAR(f.T_p, c.T_p, ftol) << c.name;
    ++checked;
  }
  EXPECT_GE(checked, 25);
}

TEST(ThinFilm, ZeroThicknessIsTheBareInterface) {
  for (const C film : {C(1.33, 0), C(2.4, 0), C(1.0, 0), C(0.47, 2.4), C(0.9, 0)}) {
    for (const C sub : {C(1.5, 0), C(0.27, 2.9), C(1.0, 0)}) {
      for (double n0 : {1.0, 1.5}) {
        for (double deg = 0; deg <= 90; deg += 7.5) {
          const double c = std::cos(radians(deg));
          const auto f = airy_film(c, n0, film, 0.0, sub, 550.0);
          expect_rt_near(f, fresnel_interface(c, n0, sub), 1e-13, "d = 0");
        }
      }
    }
  }
}

TEST(ThinFilm, FilmMatchingAmbientOrSubstrateIsInvisible) {
  for (double d : {10.0, 333.0, 5000.0, 20000.0}) {
    for (const C sub : {C(1.5, 0), C(0.27, 2.9)}) {
      for (double deg = 0; deg <= 90; deg += 5) {
        const double c = std::cos(radians(deg));
        expect_rt_near(airy_film(c, 1.2, C(1.2, 0), d, sub, 480.0), fresnel_interface(c, 1.2, sub),
                       1e-12, "film = ambient");
        // Same reflectance; for an absorbing substrate T is the flux reaching the substrate
        // proper, after the film (made of it) has absorbed its share, so only R is the bare one.
        const auto same = airy_film(c, 1.0, sub, d, sub, 480.0);
        const auto bare = fresnel_interface(c, 1.0, sub);
        EXPECT_NEAR(same.R_s, bare.R_s, 1e-12) << d << " " << deg;
        EXPECT_NEAR(same.R_p, bare.R_p, 1e-12) << d << " " << deg;
        if (sub.imag() == 0) expect_rt_near(same, bare, 1e-12, "film = substrate");
      }
    }
  }
}

TEST(ThinFilm, QuarterWaveCoatingReachesTheClosedFormMinimum) {
  const double n1 = 1.0, n2 = 1.38, n3 = 1.52, design_nm = 550.0;
  const double expected = std::pow((n1 * n3 - n2 * n2) / (n1 * n3 + n2 * n2), 2);
  const auto f = airy_film(1.0, n1, C(n2, 0), design_nm / (4 * n2), C(n3, 0), design_nm);
  EXPECT_NEAR(f.R(), expected, 1e-15);
  EXPECT_NEAR(f.R_s, f.R_p, 1e-16);
  // A minimum: neighbouring wavelengths reflect more, and it is far below the bare glass.
  EXPECT_GT(airy_film(1.0, n1, C(n2, 0), design_nm / (4 * n2), C(n3, 0), 500.0).R(), f.R());
  EXPECT_GT(airy_film(1.0, n1, C(n2, 0), design_nm / (4 * n2), C(n3, 0), 600.0).R(), f.R());
  EXPECT_LT(f.R(), 0.3 * std::pow((n3 - n1) / (n3 + n1), 2));
}

// Airy's formula for a lossless plate in one medium (Born & Wolf §7.6.1): with the single
// interface reflectance ρ² and the one-way phase δ, R = F sin²δ / (1 + F sin²δ),
// F = 4ρ²/(1 − ρ²)². Per polarisation with the real amplitudes of the plate's first face.
TEST(ThinFilm, ThinWalledMatchesAiryPlateFormula) {
  for (double n : {1.33, 1.5, 2.4}) {
    for (double d : {0.0, 50.0, 430.0, 1500.0, 20000.0}) {
      for (double deg = 0; deg < 90; deg += 6) {
        for (double lambda : {380.0, 550.0, 777.0}) {
          const double c0 = std::cos(radians(deg)), s0 = std::sin(radians(deg));
          const double c1 = std::sqrt(1 - s0 * s0 / (n * n));
          const double rho_s = (c0 - n * c1) / (c0 + n * c1);
          const double rho_p = (n * c0 - c1) / (n * c0 + c1);
          const double delta = 2 * kPi * n * d * c1 / lambda;
          auto airy = [&](double rho) {
            const double F = 4 * rho * rho / std::pow(1 - rho * rho, 2);
            const double s2 = std::pow(std::sin(delta), 2);
            return F * s2 / (1 + F * s2);
          };
          const auto f = airy_film_thin_walled(c0, 1.0, C(n, 0), d, lambda);
          const double tol = 1e-13 * (1 + d / 100);  // the phase δ is relative to its size
          EXPECT_NEAR(f.R_s, airy(rho_s), tol) << n << " " << d << " " << deg;
          EXPECT_NEAR(f.R_p, airy(rho_p), tol) << n << " " << d << " " << deg;
          EXPECT_NEAR(f.R_s + f.T_s, 1.0, 1e-13);
          EXPECT_NEAR(f.R_p + f.T_p, 1.0, 1e-13);
        }
      }
    }
  }
}

// One prepared film (angle and indices fixed) evaluated at many thicknesses and wavelengths, as a
// BSDF does for its hero wavelengths, against the same closed form.
TEST(ThinFilm, PreparedFilmMatchesAiryPlateFormulaAtEveryWavelength) {
  const double n = 1.33, deg = 35.0;
  const double c0 = std::cos(radians(deg)), s0 = std::sin(radians(deg));
  const double c1 = std::sqrt(1 - s0 * s0 / (n * n));
  const double rho_s = (c0 - n * c1) / (c0 + n * c1), rho_p = (n * c0 - c1) / (n * c0 + c1);
  const AiryFilm<double> film(c0, 1.0, C(n, 0), C(1.0, 0));
  const AiryFilm<float> film_f(float(c0), 1.0f, {float(n), 0.0f}, {1.0f, 0.0f});
  for (double d = 0; d <= 1500; d += 37.5) {
    for (double lambda = 360; lambda <= 830; lambda += 11.75) {
      const double delta = 2 * kPi * n * d * c1 / lambda;
      auto airy = [&](double rho) {
        const double F = 4 * rho * rho / std::pow(1 - rho * rho, 2);
        const double s2 = std::pow(std::sin(delta), 2);
        return F * s2 / (1 + F * s2);
      };
      const auto f = film(d, lambda);
      EXPECT_NEAR(f.R_s, airy(rho_s), 1e-13) << d << " " << lambda;
      EXPECT_NEAR(f.R_p, airy(rho_p), 1e-13) << d << " " << lambda;
      EXPECT_NEAR(f.T_s, 1 - airy(rho_s), 1e-13) << d << " " << lambda;
      const auto g = film_f(float(d), float(lambda));
      EXPECT_NEAR(g.R_s, airy(rho_s), 2e-6) << d << " " << lambda;
      EXPECT_NEAR(g.R_p, airy(rho_p), 2e-6) << d << " " << lambda;
    }
  }
}

TEST(ThinFilm, LosslessFilmsConserveEnergy) {
  for (const C film : {C(1.33, 0), C(2.4, 0), C(1.0, 0), C(1.2, 0)}) {
    for (const C sub : {C(1.5, 0), C(1.0, 0), C(1.7, 0)}) {
      for (double n0 : {1.0, 1.5}) {
        for (double d : {0.0, 1.0, 120.0, 999.0, 20000.0}) {
          for (double deg = 0; deg <= 90; deg += 2.5) {
            const auto f = airy_film(std::cos(radians(deg)), n0, film, d, sub, 510.0);
            EXPECT_NEAR(f.R_s + f.T_s, 1.0, 1e-12) << film << sub << n0 << " " << d << " " << deg;
            EXPECT_NEAR(f.R_p + f.T_p, 1.0, 1e-12) << film << sub << n0 << " " << d << " " << deg;
          }
        }
      }
    }
  }
}

TEST(ThinFilm, AbsorbingFilmsLoseEnergyAndThickOnesAreOpaque) {
  for (double d : {5.0, 50.0, 500.0, 20000.0}) {
    for (double deg = 0; deg < 90; deg += 10) {
      const auto f = airy_film(std::cos(radians(deg)), 1.0, C(1.5, 0.05), d, C(1.5, 0), 550.0);
      EXPECT_LT(f.R_s + f.T_s, 1.0);
      EXPECT_GT(f.T_s, 0.0);
      EXPECT_LT(f.R_p + f.T_p, 1.0);
    }
  }
  // 20 µm of gold-like metal: nothing gets through and the reflectance is the bulk metal's.
  const auto thick = airy_film(0.8, 1.0, C(0.47, 2.4), 20000.0, C(1.5, 0), 550.0);
  EXPECT_EQ(thick.T(), 0.0);
  expect_rt_near({thick.R_s, thick.R_p, 0.0, 0.0},
                 {fresnel_interface(0.8, 1.0, C(0.47, 2.4)).R_s,
                  fresnel_interface(0.8, 1.0, C(0.47, 2.4)).R_p, 0.0, 0.0},
                 1e-15, "opaque film");
}

TEST(ThinFilm, TotalInternalReflectionAtTheSubstrateReflectsEverything) {
  // n₀ sinθ₀ = 1.5 sin 60° = 1.30 > 1: evanescent in the substrate, whatever the film.
  for (const C film : {C(1.7, 0), C(1.33, 0), C(1.0, 0), C(1.2, 0)}) {
    for (double d : {0.0, 80.0, 1000.0}) {
      const auto f = airy_film(std::cos(radians(60)), 1.5, film, d, C(1.0, 0), 550.0);
      EXPECT_NEAR(f.R_s, 1.0, 1e-14);
      EXPECT_NEAR(f.R_p, 1.0, 1e-14);
      EXPECT_EQ(f.T_s, 0.0);
      EXPECT_EQ(f.T_p, 0.0);
    }
  }
}

TEST(ThinFilm, GrazingIncidenceReflectsEverythingForAnyFilm) {
  for (const C film : {C(1.33, 0), C(0.47, 2.4), C(1.0, 0), C(2.0, 0.3)}) {
    for (const C sub : {C(1.5, 0), C(1.0, 0), C(0.27, 2.9)}) {
      for (double d : {1.0, 500.0, 20000.0}) {
        const auto f = airy_film(0.0, 1.0, film, d, sub, 600.0);
        if (film == C(1.0, 0) && sub == C(1.0, 0)) {  // no interface at all
          EXPECT_EQ(f.R(), 0.0);
          EXPECT_EQ(f.T(), 1.0);
          continue;
        }
        EXPECT_NEAR(f.R_s, 1.0, 1e-14) << film << sub << d;
        EXPECT_NEAR(f.R_p, 1.0, 1e-14) << film << sub << d;
        EXPECT_EQ(f.T(), 0.0);
        // and continuously so: R → 1 as θ → 90°.
        const auto near = airy_film(1e-7, 1.0, film, d, sub, 600.0);
        EXPECT_GT(near.R(), 1.0 - 1e-4) << film << sub << d;
      }
    }
  }
}

// The film's own critical angle (a film of lower index than the ambient) is where the Airy sum is
// 0/0; it must be continuous across it, in float as well as in double.
TEST(ThinFilm, ContinuousThroughTheFilmCriticalAngle) {
  const double theta_c = std::asin(1.2 / 1.5);
  for (double d : {0.0, 1.0, 150.0, 3000.0}) {
    PolarizedRT<double> previous{};
    PolarizedRT<float> previous_f{};
    for (int i = -200; i <= 200; ++i) {
      const double c = std::cos(theta_c + i * 1e-9);
      const auto f = airy_film(c, 1.5, C(1.2, 0), d, C(1.7, 0), 550.0);
      const auto g = airy_film(float(c), 1.5f, std::complex<float>(1.2f, 0.0f), float(d),
                               std::complex<float>(1.7f, 0.0f), 550.0f);
      for (double v : {f.R_s, f.R_p, f.T_s, f.T_p, double(g.R_s), double(g.R_p), double(g.T_s),
                       double(g.T_p)})
        ASSERT_TRUE(std::isfinite(v)) << d << " " << i;
      EXPECT_NEAR(f.R_s + f.T_s, 1.0, 1e-12);
      EXPECT_NEAR(g.R_s + g.T_s, 1.0f, 1e-5f);
      if (i > -200) {
        // A 1e-9 rad step moves these smooth functions by far less than 1e-6.
        EXPECT_NEAR(f.R_s, previous.R_s, 1e-6) << d << " " << i;
        EXPECT_NEAR(f.R_p, previous.R_p, 1e-6) << d << " " << i;
        EXPECT_NEAR(g.R_s, previous_f.R_s, 1e-4f) << d << " " << i;
        EXPECT_NEAR(g.R_p, previous_f.R_p, 1e-4f) << d << " " << i;
      }
      previous = f;
      previous_f = g;
    }
  }
}

TEST(ThinFilm, FiniteAndBoundedOnAGridOfHardInputs) {
  const std::vector<C> indices = {C(1.0, 0), C(1.33, 0), C(1.5, 0), C(2.4, 0), C(0.47, 2.4),
                                  C(0.27, 2.9), C(1.2, 7.0), C(1.5, 0.05), C(0.2, 0), C(3.0, 1e-6)};
  const std::vector<double> cosines = {1.0, 0.9, std::cos(radians(89.9)), 1e-7, 0.0,
                                       std::cos(std::asin(1 / 1.5)), std::cos(std::asin(1.2 / 1.5))};
  int count = 0;
  for (double n0 : {1.0, 1.5}) {
    for (const C film : indices) {
      for (const C sub : indices) {
        for (double d : {0.0, 1e-3, 100.0, 20000.0}) {
          for (double c : cosines) {
            for (double lambda : {360.0, 830.0}) {
              const auto f = airy_film(c, n0, film, d, sub, lambda);
              const auto g = airy_film(float(c), float(n0), std::complex<float>(film), float(d),
                                       std::complex<float>(sub), float(lambda));
              for (double v : {f.R_s, f.R_p, f.T_s, f.T_p, double(g.R_s), double(g.R_p),
                               double(g.T_s), double(g.T_p)}) {
                ASSERT_TRUE(std::isfinite(v)) << n0 << film << sub << d << " " << c;
                ASSERT_GE(v, 0.0);
                ASSERT_LE(v, 1.0 + 1e-5);
              }
              EXPECT_LE(f.R_s + f.T_s, 1.0 + 1e-12) << n0 << film << sub << d << " " << c;
              EXPECT_LE(f.R_p + f.T_p, 1.0 + 1e-12) << n0 << film << sub << d << " " << c;
              ++count;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(count, 2 * 10 * 10 * 4 * 7 * 2);
}

}  // namespace
}  // namespace spectra
