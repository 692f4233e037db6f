// The four-lane Airy film (airy_film_lanes, airy_film.h) against two references:
// - the tmm package (tests/core/tmm_reference_cases.h, computed independently with the transfer
//   matrix method): every one-layer hard case, each at its own tolerance;
// - the scalar complex path, AiryFilm<double> one wavelength at a time: the same physics in
//   another formulation (std::complex values, libm's sin, cos, exp and hypot, Smith's division),
//   on a large randomized set of hard inputs, to 1e-12 (plus, for thick films at grazing
//   angles, what a few ulp of phase rounding move).
// (The lanes' elementary functions are checked in lanes_math_test.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/hard_incidence.h"
#include "core/tmm_reference_cases.h"
#include "spectra/optics/airy_film.h"

namespace {

using namespace spectra;
constexpr double kPi = 3.14159265358979323846;

struct LaneCase {
  double cos_theta, eta_ambient;
  std::complex<double> film;
  double thickness_nm;
  std::complex<double> substrate;
  double wavelength_nm;
};

PolarizedRTLanes evaluate(const LaneCase (&c)[kAiryLanes]) {
  AiryFilmLanesInput in;
  for (int i = 0; i < kAiryLanes; ++i) {
    in.cos_theta_i[i] = c[i].cos_theta;
    in.eta_ambient[i] = c[i].eta_ambient;
    in.film_n[i] = c[i].film.real();
    in.film_k[i] = c[i].film.imag();
    in.thickness_nm[i] = c[i].thickness_nm;
    in.substrate_n[i] = c[i].substrate.real();
    in.substrate_k[i] = c[i].substrate.imag();
    in.wavelength_nm[i] = c[i].wavelength_nm;
  }
  return airy_film_lanes(in);
}

TEST(ThinFilmLanes, MatchesTmmOnEveryOneLayerCase) {
  int checked = 0;
  for (const auto& c : tmm_reference::cases()) {
    if (c.layers.size() != 1) continue;
    const auto& L = c.layers[0];
    // The case in lane 1, unrelated films in the others: lanes must not interact.
    LaneCase lanes[kAiryLanes];
    for (int i = 0; i < kAiryLanes; ++i)
      lanes[i] = {0.3 + 0.2 * i, 1.0, {1.4, 0.0}, 250.0 * i, {1.5, 0.0}, 400.0 + 50 * i};
    lanes[1] = {c.cos_theta_i, c.eta_ambient, {L.n, L.k}, L.thickness_nm, c.substrate,
                c.wavelength_nm};
    const PolarizedRTLanes f = evaluate(lanes);
    EXPECT_NEAR(f.R_s[1], c.R_s, c.tolerance) << c.name;
    EXPECT_NEAR(f.R_p[1], c.R_p, c.tolerance) << c.name;
    EXPECT_NEAR(f.T_s[1], c.T_s, c.tolerance) << c.name;
    EXPECT_NEAR(f.T_p[1], c.T_p, c.tolerance) << c.name;
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

// Draws from the hard cases of ARCHITECTURE.md: normal and grazing incidence (89.9°, 90°,
// cos θ down to 1e-12), exactly the critical angle at the substrate and inside the film
// (frustrated TIR), beyond it, film index equal to the ambient or the substrate, thickness 0
// up to 20 µm, absorbing films (k up to 5), conductor substrates, thin-walled films.
class HardCases {
 public:
  explicit HardCases(uint32_t seed) : rng_(seed) {}

  // lossless: k = 0 in the film and the substrate (the real-arithmetic path of airy_film_lanes
  // when no lane has total internal reflection either).
  LaneCase next(bool lossless = false) {
    LaneCase c;
    c.eta_ambient = pick({1.0, 1.0, 1.33, 1.5, uniform(1.0, 2.5)});
    c.wavelength_nm = uniform(360, 830);
    // Film.
    const int film_kind = int(uniform(0, 6));
    double n = uniform(1.0, 3.0);
    if (film_kind == 1) n = c.eta_ambient;
    if (film_kind == 2) n = uniform(0.2, 1.0);       // below the ambient: TIR inside the film
    if (film_kind == 3) n = uniform(1.0, c.eta_ambient);
    double k = 0;
    const double k_kind = uniform(0, 1);
    if (k_kind > 0.6) k = std::pow(10.0, uniform(-5, -1));
    if (k_kind > 0.85) k = uniform(0.5, 5.0);
    if (lossless) k = 0;
    c.film = {n, k};
    // Substrate.
    const int sub_kind = int(uniform(0, 5));
    if (sub_kind == 0) c.substrate = {uniform(1.0, 2.5), 0.0};
    if (sub_kind == 1) c.substrate = {c.eta_ambient, 0.0};  // thin-walled
    if (sub_kind == 2)  // conductor
      c.substrate = lossless ? std::complex<double>(uniform(1.0, 2.5), 0.0)
                             : std::complex<double>(uniform(0.1, 2.0), uniform(1.0, 8.0));
    if (sub_kind == 3) c.substrate = {uniform(1.0, c.eta_ambient), 0.0};     // TIR possible
    if (sub_kind == 4) c.substrate = {n, k};  // film matching the substrate
    // Thickness.
    c.thickness_nm = pick({0.0, uniform(0, 1500), uniform(0, 1500), uniform(0, 20),
                           uniform(1500, 20000), 20000.0});
    // Angle.
    const int angle_kind = int(uniform(0, 9));
    c.cos_theta = test::hard_cos_theta(rng_, angle_kind, c.eta_ambient, [&] {
      return angle_kind == 4 ? c.film.real() : c.substrate.real();  // the film's or the substrate's
    });
    return c;
  }

 private:
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  double pick(std::initializer_list<double> v) {
    return *(v.begin() + std::uniform_int_distribution<int>(0, int(v.size()) - 1)(rng_));
  }
  std::mt19937 rng_;
};

// How far R_s, R_p, T_s, T_p move when the phase changes by 4 ulp (relative), in long double.
double phase_rounding_effect(const LaneCase& c) {
  using LD = long double;
  const AiryFilm<LD> film(c.cos_theta, c.eta_ambient, std::complex<LD>(c.film.real(), c.film.imag()),
                          std::complex<LD>(c.substrate.real(), c.substrate.imag()));
  const LD d = c.thickness_nm, lambda = c.wavelength_nm;
  const auto a = film(d, lambda), b = film(d * (1 + 4 * LD(DBL_EPSILON)), lambda);
  return double(std::max({std::abs(a.R_s - b.R_s), std::abs(a.R_p - b.R_p), std::abs(a.T_s - b.T_s),
                          std::abs(a.T_p - b.T_p)}));
}

TEST(ThinFilmLanes, MatchesTheScalarComplexPathOnRandomHardCases) {
  HardCases gen(20261213);
  constexpr int kCalls = 100000;
  double worst = 0, max_phase_allowance = 0;
  int real_path_calls = 0;
  const auto propagating = [](const LaneCase& x) {
    const double sin2 = (1 - x.cos_theta) * (1 + x.cos_theta) * x.eta_ambient * x.eta_ambient;
    return x.film.imag() == 0 && x.substrate.imag() == 0 && x.film.real() * x.film.real() > sin2 &&
           x.substrate.real() * x.substrate.real() > sin2;
  };
  for (int call = 0; call < kCalls; ++call) {
    // Every other call has four lossless lanes without total internal reflection (the
    // real-arithmetic path, down to just below the critical angles); the others mix every kind
    // (the complex path).
    LaneCase c[kAiryLanes];
    for (auto& x : c) {
      x = gen.next(call % 2 == 0);
      while (call % 2 == 0 && !propagating(x)) x = gen.next(true);
    }
    bool real_path = true;
    for (const auto& x : c) real_path = real_path && propagating(x);
    real_path_calls += real_path;
    const PolarizedRTLanes f = evaluate(c);
    for (int i = 0; i < kAiryLanes; ++i) {
      const PolarizedRT<double> ref =
          AiryFilm<double>(c[i].cos_theta, c[i].eta_ambient, c[i].film, c[i].substrate)(
              c[i].thickness_nm, c[i].wavelength_nm);
      const double e = std::max({std::abs(f.R_s[i] - ref.R_s), std::abs(f.R_p[i] - ref.R_p),
                                 std::abs(f.T_s[i] - ref.T_s), std::abs(f.T_p[i] - ref.T_p)});
      worst = std::max(worst, std::isfinite(e) ? e : 1.0);
      ASSERT_TRUE(std::isfinite(f.R_s[i]) && std::isfinite(f.R_p[i]) && std::isfinite(f.T_s[i]) &&
                  std::isfinite(f.T_p[i]))
          << "call " << call << " lane " << i;
      // Both round the phase 2δ = 4π d N₁cosθ₁/λ in their own order, each to a few ulp of it; for
      // thick films seen at grazing angles R and T are steep enough in δ for that to exceed
      // 1e-12. The allowance is what a 4-ulp relative change of the phase (of d) moves them, in
      // long double.
      const double tolerance = e <= 1e-12 ? 1e-12 : 1e-12 + phase_rounding_effect(c[i]);
      max_phase_allowance = std::max(max_phase_allowance, tolerance - 1e-12);
      ASSERT_LE(e, tolerance) << "cos " << c[i].cos_theta << " n0 " << c[i].eta_ambient << " film "
                          << c[i].film << " d " << c[i].thickness_nm << " sub " << c[i].substrate
                          << " lambda " << c[i].wavelength_nm << ": R_s " << f.R_s[i] << " vs "
                          << ref.R_s << ", R_p " << f.R_p[i] << " vs " << ref.R_p << ", T_s "
                          << f.T_s[i] << " vs " << ref.T_s << ", T_p " << f.T_p[i] << " vs "
                          << ref.T_p;
    }
  }
  std::printf("%d lanes (%d calls of four lossless, propagating lanes): max |lanes - "
              "AiryFilm<double>| over R_s, R_p, T_s, T_p = %.3g (largest phase-rounding allowance "
              "beyond 1e-12: %.3g)\n",
              kCalls * kAiryLanes, real_path_calls, worst, max_phase_allowance);
  EXPECT_GE(real_path_calls, kCalls / 2);
}

}  // namespace
