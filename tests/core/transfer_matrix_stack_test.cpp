// The transfer-matrix stack against independent references: tmm (tools/tmm_reference.py) on
// every hard case and on Bragg mirrors and metal sandwiches, the Airy film of airy_film.cpp (a
// different algorithm: the summed series, not a matrix product) to 1e-12, the quarter-wave Bragg
// mirror closed form, energy conservation, reciprocity of transmission, and layer splitting.
#include "spectra/optics/transfer_matrix_stack.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "core/tmm_reference_cases.h"
#include "spectra/optics/complex_fresnel.h"
#include "spectra/optics/airy_film.h"

namespace spectra {
namespace {

using C = std::complex<double>;
using Layer = OpticalLayer<double>;
constexpr double kPi = 3.14159265358979323846;
double radians(double degrees) { return degrees * kPi / 180.0; }

PolarizedRT<double> stack(double cos_theta, double n0, const std::vector<Layer>& layers, C sub,
                          double lambda) {
  return multilayer(cos_theta, n0, layers.data(), layers.size(), sub, lambda);
}

TEST(Multilayer, MatchesTmmOnEveryCase) {
  int checked = 0;
  for (const auto& c : tmm_reference::cases()) {
    std::vector<Layer> layers;
    for (const auto& l : c.layers) layers.push_back({C(l.n, l.k), l.thickness_nm});
    const auto p = stack(c.cos_theta_i, c.eta_ambient, layers, c.substrate, c.wavelength_nm);
    const auto a = multilayer_amplitudes(c.cos_theta_i, c.eta_ambient, layers.data(),
                                         layers.size(), c.substrate, c.wavelength_nm);
    const double tol = c.tolerance;
    // The prepared stack, as a BSDF uses it for its hero wavelengths.
    const TransferMatrixStack<double> prepared(c.cos_theta_i, c.eta_ambient, layers.data(),
                                               layers.size(), c.substrate);
    const auto q = prepared(c.wavelength_nm);
    EXPECT_NEAR(q.R_s, c.R_s, tol) << c.name;
    EXPECT_NEAR(q.R_p, c.R_p, tol) << c.name;
    EXPECT_NEAR(q.T_s, c.T_s, tol) << c.name;
    EXPECT_NEAR(q.T_p, c.T_p, tol) << c.name;
    EXPECT_LT(std::abs(prepared.amplitudes(c.wavelength_nm).r_p - c.r_p), tol) << c.name;
    EXPECT_NEAR(p.R_s, c.R_s, tol) << c.name;
    EXPECT_NEAR(p.R_p, c.R_p, tol) << c.name;
    EXPECT_NEAR(p.T_s, c.T_s, tol) << c.name;
    EXPECT_NEAR(p.T_p, c.T_p, tol) << c.name;
    EXPECT_LT(std::abs(a.r_s - c.r_s), tol) << c.name;
    EXPECT_LT(std::abs(a.r_p - c.r_p), tol) << c.name;
    EXPECT_LT(std::abs(a.t_s - c.t_s), tol) << c.name;
    EXPECT_LT(std::abs(a.t_p - c.t_p), tol) << c.name;
    ++checked;
  }
  EXPECT_EQ(checked, int(tmm_reference::cases().size()));
}

TEST(Multilayer, OneLayerAgreesWithTheAiryFilmTo1e12) {
  const std::vector<C> films = {C(1.33, 0), C(2.4, 0), C(1.0, 0), C(0.47, 2.4), C(1.5, 0.05),
                                C(1.2, 0)};
  const std::vector<C> substrates = {C(1.5, 0), C(1.0, 0), C(0.27, 2.9), C(1.7, 0)};
  double worst = 0;
  int count = 0;
  for (double n0 : {1.0, 1.5}) {
    for (const C film : films) {
      for (const C sub : substrates) {
        for (double d : {0.0, 7.0, 250.0, 1333.0, 20000.0}) {
          for (double deg = 0; deg <= 90; deg += 4.5) {
            const double c = std::cos(radians(deg));
            const Layer layer{film, d};
            const auto m = multilayer(c, n0, &layer, 1, sub, 555.0);
            const auto a = airy_film(c, n0, film, d, sub, 555.0);
            for (double diff : {m.R_s - a.R_s, m.R_p - a.R_p, m.T_s - a.T_s, m.T_p - a.T_p}) {
              worst = std::max(worst, std::abs(diff));
              EXPECT_LE(std::abs(diff), 1e-12) << n0 << film << sub << d << " " << deg;
            }
            const auto ma = multilayer_amplitudes(c, n0, &layer, 1, sub, 555.0);
            const auto aa = airy_film_amplitudes(c, n0, film, d, sub, 555.0);
            EXPECT_LE(std::abs(ma.r_s - aa.r_s), 1e-12);
            EXPECT_LE(std::abs(ma.r_p - aa.r_p), 1e-12);
            EXPECT_LE(std::abs(ma.t_s - aa.t_s), 1e-12);
            EXPECT_LE(std::abs(ma.t_p - aa.t_p), 1e-12);
            ++count;
          }
        }
      }
    }
  }
  std::printf("one layer, matrix vs Airy: %d cases, worst |difference| %.3g\n", count, worst);
}

TEST(Multilayer, NoLayersIsTheBareInterface) {
  for (const C sub : {C(1.5, 0), C(0.27, 2.9), C(1.0, 0)}) {
    for (double deg = 0; deg <= 90; deg += 10) {
      const double c = std::cos(radians(deg));
      const auto m = multilayer(c, 1.2, nullptr, 0, sub, 500.0);
      const auto f = fresnel_interface(c, 1.2, sub);
      EXPECT_NEAR(m.R_s, f.R_s, 1e-15);
      EXPECT_NEAR(m.R_p, f.R_p, 1e-15);
      EXPECT_NEAR(m.T_s, f.T_s, 1e-15);
      EXPECT_NEAR(m.T_p, f.T_p, 1e-15);
    }
  }
}

// (HL)^N quarter-wave stack on a substrate at its design wavelength, normal incidence: each
// quarter-wave layer maps the admittance Y below it to n²/Y, so the stack presents
// Y = (n_H/n_L)^{2N} n_s and R = ((n₀ − Y)/(n₀ + Y))² (Macleod, Thin-Film Optical Filters, §5).
TEST(Multilayer, QuarterWaveBraggMirrorMatchesTheClosedForm) {
  const double nH = 2.4, nL = 1.46, ns = 1.52, n0 = 1.0, design = 550.0;
  for (int pairs = 1; pairs <= 12; ++pairs) {
    std::vector<Layer> layers;
    for (int i = 0; i < pairs; ++i) {
      layers.push_back({C(nH, 0), design / (4 * nH)});
      layers.push_back({C(nL, 0), design / (4 * nL)});
    }
    const double Y = std::pow(nH / nL, 2 * pairs) * ns;
    const double expected = std::pow((n0 - Y) / (n0 + Y), 2);
    const auto m = stack(1.0, n0, layers, C(ns, 0), design);
    EXPECT_NEAR(m.R(), expected, 1e-13) << pairs;
    EXPECT_NEAR(m.R() + m.T(), 1.0, 1e-13) << pairs;
    // Away from the design wavelength the mirror reflects less (it is a stop band).
    const TransferMatrixStack<double> prepared(1.0, n0, layers.data(), layers.size(), C(ns, 0));
    EXPECT_NEAR(prepared(design).R(), expected, 1e-13);
    if (pairs >= 4) EXPECT_LT(prepared(design * 1.6).R(), 0.5 * expected) << pairs;
  }
}

std::vector<Layer> random_stack(std::mt19937& rng, bool absorbing) {
  std::uniform_real_distribution<double> n(1.0, 2.6), d(0.0, 400.0), k(0.0, 0.5);
  std::vector<Layer> layers(1 + rng() % 9);
  for (auto& l : layers) l = {C(n(rng), absorbing ? k(rng) : 0.0), d(rng)};
  return layers;
}

TEST(Multilayer, LosslessStacksConserveEnergyAndAbsorbingOnesLose) {
  std::mt19937 rng(5);
  for (int i = 0; i < 400; ++i) {
    const auto layers = random_stack(rng, i % 2 == 1);
    const double deg = (i % 18) * 5.0;  // 0..85°: at 90° nothing enters, so nothing is absorbed
    const auto m = stack(std::cos(radians(deg)), 1.0, layers, C(1.5, 0), 400.0 + i);
    if (i % 2 == 0) {
      EXPECT_NEAR(m.R_s + m.T_s, 1.0, 1e-12) << i;
      EXPECT_NEAR(m.R_p + m.T_p, 1.0, 1e-12) << i;
    } else {
      EXPECT_LT(m.R_s + m.T_s, 1.0) << i;
      EXPECT_LT(m.R_p + m.T_p, 1.0) << i;
    }
    for (double v : {m.R_s, m.R_p, m.T_s, m.T_p}) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0 + 1e-12);
    }
  }
}

// Transmission through a lossless stack is the same from both sides (Stokes reciprocity), at
// the angles related by Snell's law n₀ sinθ₀ = n_s sinθ_s.
TEST(Multilayer, TransmissionIsReciprocal) {
  std::mt19937 rng(7);
  const double n0 = 1.0, ns = 1.5;
  for (int i = 0; i < 100; ++i) {
    auto layers = random_stack(rng, false);
    const double theta0 = radians(i * 0.85);
    const double theta_s = std::asin(n0 * std::sin(theta0) / ns);
    const auto forward = stack(std::cos(theta0), n0, layers, C(ns, 0), 600.0);
    std::vector<Layer> reversed(layers.rbegin(), layers.rend());
    const auto backward = stack(std::cos(theta_s), ns, reversed, C(n0, 0), 600.0);
    EXPECT_NEAR(forward.T_s, backward.T_s, 1e-12) << i;
    EXPECT_NEAR(forward.T_p, backward.T_p, 1e-12) << i;
  }
}

TEST(Multilayer, SplittingALayerChangesNothing) {
  for (const C n : {C(1.38, 0), C(0.13, 3.5), C(1.0, 0)}) {
    for (double deg : {0.0, 45.0, 70.0, 89.9}) {
      const double c = std::cos(radians(deg));
      const std::vector<Layer> one = {{C(2.0, 0), 90.0}, {n, 300.0}};
      const std::vector<Layer> split = {{C(2.0, 0), 90.0}, {n, 100.0}, {n, 120.0}, {n, 80.0}};
      const auto a = stack(c, 1.5, one, C(1.52, 0), 480.0);
      const auto b = stack(c, 1.5, split, C(1.52, 0), 480.0);
      EXPECT_NEAR(a.R_s, b.R_s, 1e-13) << n << deg;
      EXPECT_NEAR(a.R_p, b.R_p, 1e-13) << n << deg;
      EXPECT_NEAR(a.T_s, b.T_s, 1e-13) << n << deg;
      EXPECT_NEAR(a.T_p, b.T_p, 1e-13) << n << deg;
    }
  }
}

TEST(Multilayer, FiniteOnHardStacksInFloatAndDouble) {
  const std::vector<std::vector<Layer>> stacks = {
      {{C(0.2, 3.0), 20000.0}, {C(1.5, 0), 20000.0}},                  // opaque metal, thick
      {{C(1.0, 0), 5000.0}, {C(1.0, 0), 0.0}, {C(1.2, 0), 3000.0}},    // deep evanescent gaps
      {{C(1.5, 0), 0.0}, {C(0.47, 2.4), 0.0}},                         // all zero thickness
      {{C(1.2, 0), 150.0}, {C(1.2, 0), 150.0}, {C(1.33, 0), 10.0}},     // film critical angles
  };
  for (const auto& layers : stacks) {
    std::vector<OpticalLayer<float>> layers_f;
    for (const auto& l : layers) layers_f.push_back({std::complex<float>(l.ior), float(l.thickness_nm)});
    for (double c : {1.0, 0.5, std::cos(radians(89.9)), 0.0, std::cos(std::asin(1.2 / 1.5)),
                     std::cos(std::asin(1.0 / 1.5))}) {
      for (const C sub : {C(1.5, 0), C(1.0, 0), C(0.27, 2.9)}) {
        const auto m = stack(c, 1.5, layers, sub, 400.0);
        const auto f = multilayer(float(c), 1.5f, layers_f.data(), layers_f.size(),
                                  std::complex<float>(sub), 400.0f);
        for (double v : {m.R_s, m.R_p, m.T_s, m.T_p, double(f.R_s), double(f.R_p), double(f.T_s),
                         double(f.T_p)}) {
          ASSERT_TRUE(std::isfinite(v)) << c << sub;
          ASSERT_GE(v, 0.0);
          ASSERT_LE(v, 1.0 + 1e-5);
        }
      }
    }
  }
}

}  // namespace
}  // namespace spectra
