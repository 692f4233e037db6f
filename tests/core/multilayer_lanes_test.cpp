// The four-lane transfer-matrix stack (multilayer_lanes, transfer_matrix_stack.h) against independent
// references:
// - the tmm package (tests/core/tmm_reference_cases.h, computed with tmm's own transfer matrix
//   code): every case, each at its own tolerance, in one lane while the others hold other stacks;
// - the scalar stack, TransferMatrixStack<double> and multilayer<long double>, one lane at a time
//   (std::complex values, libm's sin, cos, exp and expm1, the matrix product from the ambient
//   side), on a large randomized set of hard stacks, to 1e-12 plus what a few ulp of rounding of
//   the phases (and, against long double, of the angle) move there;
// - the Airy sum (airy_film_lanes, AiryFilm<double>: another algorithm) for one layer;
// - the bare Fresnel interface for no layer, and energy conservation of lossless stacks.
// (lanes::expm1_nonpositive, which the absorbing layers use, is checked in lanes_math_test.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/hard_incidence.h"
#include "core/tmm_reference_cases.h"
#include "optics/lanes.h"
#include "spectra/optics/complex_fresnel.h"
#include "spectra/optics/transfer_matrix_stack.h"
#include "spectra/optics/airy_film.h"

namespace {

using namespace spectra;
using C = std::complex<double>;
using LD = long double;
constexpr double kPi = 3.14159265358979323846;
constexpr int kLanes = kAiryLanes;

// One lane's stack, listed from the ambient side.
struct LaneStack {
  double cos_theta, eta_ambient;
  std::vector<OpticalLayer<double>> layers;
  C substrate;
  double wavelength_nm;
};

// The four lanes (same layer count) in multilayer_lanes' layer-major layout.
PolarizedRTLanes evaluate(const LaneStack (&c)[kLanes]) {
  MultilayerLanesInput in;
  const std::size_t count = c[0].layers.size();
  std::vector<MultilayerLanesLayer> layers(count);
  for (int i = 0; i < kLanes; ++i) {
    in.cos_theta_i[i] = c[i].cos_theta;
    in.eta_ambient[i] = c[i].eta_ambient;
    in.substrate_n[i] = c[i].substrate.real();
    in.substrate_k[i] = c[i].substrate.imag();
    in.wavelength_nm[i] = c[i].wavelength_nm;
    for (std::size_t j = 0; j < count; ++j) {
      layers[j].n[i] = c[i].layers[j].ior.real();
      layers[j].k[i] = c[i].layers[j].ior.imag();
      layers[j].thickness_nm[i] = c[i].layers[j].thickness_nm;
    }
  }
  return multilayer_lanes(in, layers.data(), count);
}

PolarizedRT<double> lane(const PolarizedRTLanes& f, int i) {
  return {f.R_s[i], f.R_p[i], f.T_s[i], f.T_p[i]};
}

template <typename A, typename B>
double max_difference(const A& a, const B& b) {
  return double(std::max({std::abs(LD(a.R_s) - LD(b.R_s)), std::abs(LD(a.R_p) - LD(b.R_p)),
                          std::abs(LD(a.T_s) - LD(b.T_s)), std::abs(LD(a.T_p) - LD(b.T_p))}));
}

PolarizedRT<LD> long_double(const LaneStack& c, std::size_t perturbed_layer = SIZE_MAX,
                            LD thickness_factor = 1, LD cos_factor = 1) {
  std::vector<OpticalLayer<LD>> layers;
  for (std::size_t j = 0; j < c.layers.size(); ++j) {
    const auto& l = c.layers[j];
    const LD d = LD(l.thickness_nm) * (j == perturbed_layer ? thickness_factor : LD(1));
    layers.push_back({std::complex<LD>(l.ior.real(), l.ior.imag()), d});
  }
  const LD cos_theta = std::min(LD(1), LD(c.cos_theta) * cos_factor);
  return multilayer(cos_theta, LD(c.eta_ambient), layers.data(), layers.size(),
                    std::complex<LD>(c.substrate.real(), c.substrate.imag()), LD(c.wavelength_nm));
}

// How far R_s, R_p, T_s, T_p move, in long double, under the roundings that two correct codes
// make differently:
// - each layer's phase δ_j = 2π d_j N_jcosθ_j/λ changed by 4 ulp (relative, through its
//   thickness), summed over the layers: both codes round it in their own order to a few ulp, and
//   for thick stacks at grazing angles R and T are steep enough in δ for that to exceed 1e-12
//   (airy_film_lanes_test makes the same allowance for one layer);
// - cos θ₀ changed by 8 ulp either way, which moves every radicand
//   (N − n₀)(N + n₀) + (n₀cosθ₀)² by 16 ulp of (n₀cosθ₀)², a few times its rounding error at a
//   critical angle (where the two terms are equal and opposite): there the radicand is 0 up to
//   that rounding, which the scalar double code makes differently (its products contracted into
//   fused multiply-adds in other places) and long double not at all, and R and T depend on its
//   square root, so they differ by ~√ε (airy_film.h: "√ε, any code").
double rounding_allowance(const LaneStack& c) {
  const auto ref = long_double(c);
  double sum = 0;
  for (std::size_t j = 0; j < c.layers.size(); ++j)
    sum += max_difference(long_double(c, j, 1 + 4 * LD(DBL_EPSILON)), ref);
  return sum + std::max(max_difference(long_double(c, SIZE_MAX, 1, 1 + 8 * LD(DBL_EPSILON)), ref),
                        max_difference(long_double(c, SIZE_MAX, 1, 1 - 8 * LD(DBL_EPSILON)), ref));
}

// Hard stacks (ARCHITECTURE.md): 1-20 layers, each lane with its own indices in every layer
// (dispersive), layers matching the ambient, below it (total internal reflection inside,
// frustrated when thin), absorbing ones up to k = 5, thickness 0 up to 20 µm, dielectric,
// conductor and thin-walled substrates, normal and grazing incidence (89.9°, 90°, cos θ down to
// 1e-12) and exactly (to rounding) the critical angle of a layer or of the substrate.
class HardStacks {
 public:
  explicit HardStacks(uint32_t seed) : rng_(seed) {}

  // Each lane's stack; lossless: every layer has k = 0 and propagates (N² > n₀² sin²θ₀) in every
  // lane, the real-arithmetic path of multilayer_lanes (the substrate may still absorb).
  void next(std::size_t count, bool lossless, LaneStack (&out)[kLanes]) {
    for (auto& c : out) {
      do c = one(count, lossless);
      while (lossless && !propagating(c));
    }
  }

  static bool propagating(const LaneStack& c) {
    const double sin2 = (1 - c.cos_theta) * (1 + c.cos_theta) * c.eta_ambient * c.eta_ambient;
    for (const auto& l : c.layers)
      if (l.ior.imag() != 0 || !(l.ior.real() * l.ior.real() > sin2)) return false;
    return true;
  }

  std::size_t count() { return pick_int(0, 8) == 0 ? pick_int(1, 3) : pick_int(1, 20); }

 private:
  LaneStack one(std::size_t count, bool lossless) {
    LaneStack c;
    c.eta_ambient = pick({1.0, 1.0, 1.33, 1.5, uniform(1.0, 2.5)});
    c.wavelength_nm = uniform(360, 830);
    const double thick_weight = uniform(0, 1);  // stacks of mostly thin or of mostly thick layers
    for (std::size_t j = 0; j < count; ++j) {
      const int kind = pick_int(0, 5);
      double n = uniform(1.0, 3.0);
      if (kind == 1) n = c.eta_ambient;
      if (kind == 2) n = uniform(0.2, 1.0);
      if (kind == 3) n = uniform(1.0, c.eta_ambient);
      double k = 0;
      const double k_kind = uniform(0, 1);
      if (k_kind > 0.7) k = std::pow(10.0, uniform(-6, -1));
      if (k_kind > 0.9) k = uniform(0.5, 5.0);
      if (lossless) k = 0;
      double d = pick({0.0, uniform(0, 300), uniform(0, 1500), uniform(0, 20)});
      if (uniform(0, 1) < 0.3 * thick_weight) d = pick({uniform(1500, 20000), 20000.0});
      c.layers.push_back({C(n, k), d});
    }
    const int sub_kind = pick_int(0, 4);
    if (sub_kind == 0) c.substrate = {uniform(1.0, 2.5), 0.0};
    if (sub_kind == 1) c.substrate = {c.eta_ambient, 0.0};  // thin-walled
    if (sub_kind == 2) c.substrate = {uniform(0.1, 2.0), uniform(1.0, 8.0)};  // conductor
    if (sub_kind == 3) c.substrate = {uniform(1.0, c.eta_ambient), 0.0};      // TIR possible
    if (sub_kind == 4) c.substrate = count ? c.layers.back().ior : C(1.5, 0.0);
    const int angle_kind = pick_int(0, 8);
    c.cos_theta = test::hard_cos_theta(rng_, angle_kind, c.eta_ambient, [&] {
      // The critical angle of one layer or of the substrate.
      return angle_kind == 4 && count ? c.layers[pick_int(0, int(count) - 1)].ior.real() : c.substrate.real();
    });
    return c;
  }

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int pick_int(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  double pick(std::initializer_list<double> v) {
    return *(v.begin() + pick_int(0, int(v.size()) - 1));
  }
  std::mt19937 rng_;
};

TEST(MultilayerLanes, MatchesTmmOnEveryCase) {
  HardStacks others(3);
  int checked = 0;
  for (const auto& c : tmm_reference::cases()) {
    LaneStack lanes[kLanes];
    others.next(c.layers.size(), false, lanes);
    lanes[1] = {c.cos_theta_i, c.eta_ambient, {}, c.substrate, c.wavelength_nm};
    for (const auto& l : c.layers) lanes[1].layers.push_back({C(l.n, l.k), l.thickness_nm});
    const PolarizedRTLanes f = evaluate(lanes);
    EXPECT_NEAR(f.R_s[1], c.R_s, c.tolerance) << c.name;
    EXPECT_NEAR(f.R_p[1], c.R_p, c.tolerance) << c.name;
    EXPECT_NEAR(f.T_s[1], c.T_s, c.tolerance) << c.name;
    EXPECT_NEAR(f.T_p[1], c.T_p, c.tolerance) << c.name;
    ++checked;
  }
  EXPECT_EQ(checked, int(tmm_reference::cases().size()));
}

TEST(MultilayerLanes, MatchesTheScalarStackOnRandomHardStacks) {
  HardStacks gen(20261213);
  constexpr int kCalls = 12000;
  double worst_double = 0, worst_ld = 0, max_allowance = 0, worst_energy = 0;
  int lossless_calls = 0, allowance_used = 0;
  std::vector<double> errors_ld;
  for (int call = 0; call < kCalls; ++call) {
    const bool lossless = call % 2 == 0;
    LaneStack c[kLanes];
    gen.next(gen.count(), lossless, c);
    lossless_calls += lossless;
    const PolarizedRTLanes f = evaluate(c);
    for (int i = 0; i < kLanes; ++i) {
      const PolarizedRT<double> got = lane(f, i);
      ASSERT_TRUE(std::isfinite(got.R_s) && std::isfinite(got.R_p) && std::isfinite(got.T_s) &&
                  std::isfinite(got.T_p))
          << "call " << call << " lane " << i;
      const auto& s = c[i];
      const TransferMatrixStack<double> scalar(s.cos_theta, s.eta_ambient, s.layers.data(),
                                               s.layers.size(), s.substrate);
      const PolarizedRT<double> ref_double = scalar(s.wavelength_nm);
      const PolarizedRT<LD> ref_ld = long_double(s);
      const double e_double = max_difference(got, ref_double), e_ld = max_difference(got, ref_ld);
      worst_double = std::max(worst_double, e_double);
      worst_ld = std::max(worst_ld, e_ld);
      errors_ld.push_back(e_ld);
      // The allowances are computed only where 1e-12 alone is exceeded (they cost a long double
      // evaluation per layer).
      const double tol_double = e_double <= 1e-12 ? 1e-12 : 1e-12 + rounding_allowance(s);
      const double tol_ld = e_ld <= 1e-12 ? 1e-12 : 1e-12 + rounding_allowance(s);
      allowance_used += e_double > 1e-12 || e_ld > 1e-12;
      max_allowance = std::max({max_allowance, tol_double - 1e-12, tol_ld - 1e-12});
      const auto describe = [&] {
        std::string d = "call " + std::to_string(call) + " lane " + std::to_string(i) + ": cos " +
                        std::to_string(s.cos_theta) + " n0 " + std::to_string(s.eta_ambient) +
                        " lambda " + std::to_string(s.wavelength_nm) + " layers";
        for (const auto& l : s.layers)
          d += " (" + std::to_string(l.ior.real()) + "," + std::to_string(l.ior.imag()) + "):" +
               std::to_string(l.thickness_nm);
        return d + " sub (" + std::to_string(s.substrate.real()) + "," +
               std::to_string(s.substrate.imag()) + ")";
      };
      ASSERT_LE(e_double, tol_double) << describe() << " vs double";
      ASSERT_LE(e_ld, tol_ld) << describe() << " vs long double";
      // A stack without absorption anywhere conserves energy (R + T = 1 for s and p).
      bool lossless_lane = s.substrate.imag() == 0;
      for (const auto& l : s.layers) lossless_lane = lossless_lane && l.ior.imag() == 0;
      if (lossless_lane) {
        const double e = std::max(std::abs(got.R_s + got.T_s - 1), std::abs(got.R_p + got.T_p - 1));
        worst_energy = std::max(worst_energy, e);
        ASSERT_LE(e, 1e-12) << describe();
      }
    }
  }
  std::sort(errors_ld.begin(), errors_ld.end());
  const auto quantile = [&](double q) {
    return errors_ld[std::size_t(q * double(errors_ld.size() - 1))];
  };
  std::printf("%d lanes (%d calls of four lossless, propagating stacks), 0-20 layers: max |lanes - "
              "TransferMatrixStack<double>| = %.3g; |lanes - multilayer<long double>| median %.3g, "
              "p99 %.3g, max %.3g over R_s, R_p, T_s, T_p; %d lanes beyond 1e-12 within the "
              "rounding allowance (largest %.3g); lossless lanes max |R + T - 1| = %.3g\n",
              kCalls * kLanes, lossless_calls, worst_double, quantile(0.5), quantile(0.99),
              worst_ld, allowance_used, max_allowance, worst_energy);
}

TEST(MultilayerLanes, OneLayerMatchesTheAiryFilm) {
  HardStacks gen(77);
  double worst = 0;
  for (int call = 0; call < 20000; ++call) {
    LaneStack c[kLanes];
    gen.next(1, call % 2 == 0, c);
    const PolarizedRTLanes f = evaluate(c);
    AiryFilmLanesInput in;
    for (int i = 0; i < kLanes; ++i) {
      in.cos_theta_i[i] = c[i].cos_theta;
      in.eta_ambient[i] = c[i].eta_ambient;
      in.film_n[i] = c[i].layers[0].ior.real();
      in.film_k[i] = c[i].layers[0].ior.imag();
      in.thickness_nm[i] = c[i].layers[0].thickness_nm;
      in.substrate_n[i] = c[i].substrate.real();
      in.substrate_k[i] = c[i].substrate.imag();
      in.wavelength_nm[i] = c[i].wavelength_nm;
    }
    const PolarizedRTLanes airy = airy_film_lanes(in);
    for (int i = 0; i < kLanes; ++i) {
      const auto& s = c[i];
      const PolarizedRT<double> scalar = AiryFilm<double>(s.cos_theta, s.eta_ambient,
                                                          s.layers[0].ior, s.substrate)(
          s.layers[0].thickness_nm, s.wavelength_nm);
      const double e = std::max(max_difference(lane(f, i), lane(airy, i)),
                                max_difference(lane(f, i), scalar));
      worst = std::max(worst, e);
      const double tolerance = e <= 1e-12 ? 1e-12 : 1e-12 + rounding_allowance(s);
      ASSERT_LE(e, tolerance) << "call " << call << " lane " << i << " film " << s.layers[0].ior
                              << " d " << s.layers[0].thickness_nm << " cos " << s.cos_theta;
    }
  }
  std::printf("one layer: max |multilayer_lanes - Airy (lanes and AiryFilm<double>)| = %.3g\n",
              worst);
}

TEST(MultilayerLanes, NoLayersIsTheBareInterface) {
  for (const C sub : {C(1.5, 0), C(0.27, 2.9), C(1.0, 0), C(1.1, 0)}) {
    for (double deg = 0; deg <= 90; deg += 2.5) {
      LaneStack c[kLanes];
      for (int i = 0; i < kLanes; ++i)
        c[i] = {std::cos((deg + i * 0.7) * kPi / 180), 1.2 + 0.1 * i, {}, sub, 400.0 + 100 * i};
      const PolarizedRTLanes f = evaluate(c);
      for (int i = 0; i < kLanes; ++i) {
        const auto bare = fresnel_interface(c[i].cos_theta, c[i].eta_ambient, sub);
        EXPECT_LE(max_difference(lane(f, i), bare), 1e-14) << deg << " lane " << i << sub;
      }
    }
  }
}

// A layer index beyond 1e12 puts the phase past the exact range of sincos_quarter_turns (2^50
// quarter turns): those lanes take libm. The phase itself is then only known to ~1e-4 rad, so
// only what holds at any phase is checked: finite, and R + T = 1 without absorption.
TEST(MultilayerLanes, HugeIndexLayersStayFiniteAndConserveEnergy) {
  LaneStack c[kLanes];
  for (int i = 0; i < kLanes; ++i)
    c[i] = {0.3 + 0.2 * i, 1.0, {{C(1.5, 0), 100.0}, {C(i % 2 ? 3e14 : 2.0, 0), 800.0 + i}},
            C(1.5, 0), 420.0 + 90 * i};
  const PolarizedRTLanes f = evaluate(c);
  for (int i = 0; i < kLanes; ++i) {
    EXPECT_TRUE(std::isfinite(f.R_s[i]) && std::isfinite(f.T_p[i]));
    EXPECT_NEAR(f.R_s[i] + f.T_s[i], 1.0, 1e-9) << i;
    EXPECT_NEAR(f.R_p[i] + f.T_p[i], 1.0, 1e-9) << i;
  }
}

}  // namespace
