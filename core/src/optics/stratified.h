#pragma once
// Shared building blocks of the complex Fresnel, Airy and transfer-matrix code (private to
// core/src/optics). The conventions are documented in spectra/optics/complex_fresnel.h and
// spectra/optics/transfer_matrix_stack.h; this file only says why the formulas are written as they are.
#include <algorithm>
#include <cmath>
#include <complex>

#include "spectra/optics/complex_fresnel.h"

namespace spectra::optics_detail {

template <typename F>
using Complex = std::complex<F>;

// Complex arithmetic without the C99 Annex G library calls that std::complex makes (__mulsc3 on
// every product whose naive result is NaN, __divsc3 with its scaling on every quotient, csqrtf):
// they cost more than the optics itself (bench/optics_precision_bench.cpp). No operand here is
// infinite or NaN, so the naive product is exact to rounding; quotients and square roots are
// done with care against overflow below.
template <typename F>
Complex<F> mul(Complex<F> a, Complex<F> b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

// a / b, b ≠ 0. Float operands are divided in double, whose range holds the squares of any float;
// wider types use Smith's algorithm (Smith, CACM 5(8), 1962), which never forms |b|².
template <typename F>
Complex<F> div(Complex<F> a, Complex<F> b) {
  if (std::abs(b.real()) >= std::abs(b.imag())) {
    const F ratio = b.imag() / b.real(), d = b.real() + b.imag() * ratio;
    return {(a.real() + a.imag() * ratio) / d, (a.imag() - a.real() * ratio) / d};
  }
  const F ratio = b.real() / b.imag(), d = b.real() * ratio + b.imag();
  return {(a.real() * ratio + a.imag()) / d, (a.imag() * ratio - a.real()) / d};
}
template <>
inline Complex<float> div(Complex<float> a, Complex<float> b) {
  const double br = b.real(), bi = b.imag(), inv = 1.0 / (br * br + bi * bi);
  return {float((a.real() * br + a.imag() * bi) * inv), float((a.imag() * br - a.real() * bi) * inv)};
}

// Principal square root of z = x + iy with y ≥ 0 (Re ≥ 0, Im ≥ 0). Each branch adds |z| to a
// term of its own sign, so nothing cancels; y = +0 with x < 0 gives +i√−x.
template <typename F, typename Wide>
Complex<F> sqrt_upper_in(Complex<F> z) {
  const Wide x = z.real(), y = z.imag();
  const Wide r = std::hypot(x, y);
  if (r == Wide(0)) return {F(0), F(0)};
  if (x >= Wide(0)) {
    const Wide u = std::sqrt(Wide(0.5) * (r + x));
    return {F(u), F(y / (Wide(2) * u))};
  }
  const Wide v = std::sqrt(Wide(0.5) * (r - x));
  return {F(y / (Wide(2) * v)), F(v)};
}
template <typename F>
Complex<F> sqrt_upper(Complex<F> z) {
  return sqrt_upper_in<F, F>(z);
}
template <>
inline Complex<float> sqrt_upper(Complex<float> z) {
  // In double, √(x² + y²) cannot overflow or underflow for float inputs, so no hypot call.
  const double x = z.real(), y = z.imag(), r = std::sqrt(x * x + y * y);
  if (r == 0) return {0.0f, 0.0f};
  if (x >= 0) {
    const double u = std::sqrt(0.5 * (r + x));
    return {float(u), float(y / (2 * u))};
  }
  const double v = std::sqrt(0.5 * (r - x));
  return {float(y / (2 * v)), float(v)};
}

template <typename F>
constexpr F kTwoPi = F(6.283185307179586476925286766559005768L);

// The cosine as used by every entry point: the sign only says which side the light comes from,
// and the ambient side is the only one.
template <typename F>
F clamp_cos(F cos_theta) {
  return std::min(std::abs(cos_theta), F(1));
}

// N cosθ = √((N − n₀)(N + n₀) + (n₀cosθ₀)²). The factored form is exact for N = n₀ (it gives
// (n₀cosθ₀)², where N² − n₀²(1 − cos²θ₀) would lose cos²θ₀ to rounding at grazing incidence),
// and the imaginary part is built as +|2nk| so that it is never −0: the principal square root
// of a negative real with a −0 imaginary part is −i√x, the growing branch.
template <typename F>
Complex<F> n_cos_theta(Complex<F> ior, F eta_ambient, F n_cos_ambient) {
  const F n = ior.real(), k = ior.imag();
  const F re = (n - eta_ambient) * (n + eta_ambient) - k * k + n_cos_ambient * n_cos_ambient;
  const F im = std::abs(F(2) * n * k);
  return sqrt_upper(Complex<F>(re, im));
}

// e^{iδ} for Im δ ≥ 0: magnitude e^{−Im δ} ≤ 1, so it underflows to 0 for opaque layers instead
// of overflowing as e^{−iδ} would.
template <typename F>
Complex<F> exp_i(Complex<F> delta) {
  // Lossless, propagating layers (the common case) have Im δ = 0 and skip the exponential.
  const F magnitude = delta.imag() == F(0) ? F(1) : std::exp(-delta.imag());
  return {magnitude * std::cos(delta.real()), magnitude * std::sin(delta.real())};
}

// One polarisation of a stack's response in the field of its formulation (E for s, H for p).
template <typename F>
struct Channel {
  Complex<F> r, t;
  F R, T;
};

// 2×2 complex matrix.
template <typename F>
struct Matrix2 {
  Complex<F> m11, m12, m21, m22;
  Matrix2 operator*(const Matrix2& b) const {
    return {mul(m11, b.m11) + mul(m12, b.m21), mul(m11, b.m12) + mul(m12, b.m22),
            mul(m21, b.m11) + mul(m22, b.m21), mul(m21, b.m12) + mul(m22, b.m22)};
  }
};

// Phase data of one layer, shared by s and p (the phase thickness uses N cosθ for both).
template <typename F>
struct LayerPhase {
  Complex<F> e_i_delta;        // e^{iδ}
  Complex<F> e_2i_delta;       // e^{2iδ}
  Complex<F> sin_over_y_s;     // e^{iδ} sin δ / (N cosθ) = k₀d (e^{2iδ} − 1)/(2iδ)
};

// All three from one sincos of Re δ: with z = 2iδ = x + iy (x = −2 Im δ ≤ 0, y = 2 Re δ),
// e^z − 1 = expm1(x) cos y − 2 sin²(y/2) + i e^x sin y, where neither real term can cancel the
// other (both ≤ 0), cos y = 1 − 2 sin²(y/2) and sin y = 2 sin(y/2) cos(y/2).
template <typename F>
LayerPhase<F> layer_phase(Complex<F> y_s, F k0_d) {
  const Complex<F> delta = k0_d * y_s;
  const F s = std::sin(delta.real()), c = std::cos(delta.real());
  const bool lossless = delta.imag() == F(0);
  const F magnitude = lossless ? F(1) : std::exp(-delta.imag());
  const Complex<F> e_i_delta(magnitude * c, magnitude * s);
  const Complex<F> e_2i_delta = mul(e_i_delta, e_i_delta);
  const Complex<F> z(F(-2) * delta.imag(), F(2) * delta.real());
  if (z == Complex<F>(F(0))) return {e_i_delta, e_2i_delta, Complex<F>(k0_d)};
  const F em1_x = lossless ? F(0) : std::expm1(z.real());
  const F two_s2 = F(2) * s * s;
  const Complex<F> em1(em1_x * (F(1) - two_s2) - two_s2, magnitude * magnitude * F(2) * s * c);
  return {e_i_delta, e_2i_delta, k0_d * div(em1, z)};
}

// The characteristic matrix of a layer times e^{iδ}. y is the polarisation's admittance, y_s the
// s one (N cosθ) and y_s_over_y = 1 for s, N² for p: sin δ / y = (y_s / y)·(sin δ / y_s).
template <typename F>
Matrix2<F> layer_matrix(const LayerPhase<F>& phase, Complex<F> y, Complex<F> y_s,
                        Complex<F> y_s_over_y) {
  // −i·w = (Im w, −Re w)
  auto minus_i = [](Complex<F> w) { return Complex<F>(w.imag(), -w.real()); };
  const Complex<F> diagonal = F(0.5) * (F(1) + phase.e_2i_delta);
  return {diagonal, minus_i(mul(y_s_over_y, phase.sin_over_y_s)),
          minus_i(mul(mul(y, y_s), phase.sin_over_y_s)), diagonal};
}

// r, t, R, T from the stack's total (scaled) matrix, a real ambient admittance y0 and the
// substrate's y_sub. phase_product = Π e^{iδ_j} undoes the scaling of t. The only way for
// y0·B + C to vanish is y0 = 0 with C = 0: grazing incidence with every index equal to the
// ambient's, i.e. no interface at all, where every neighbouring angle gives R = 0, T = 1.
template <typename F>
Channel<F> channel_from_matrix(const Matrix2<F>& m, F y0, Complex<F> y_sub,
                               Complex<F> phase_product) {
  const Complex<F> B = m.m11 + mul(m.m12, y_sub);
  const Complex<F> C = m.m21 + mul(m.m22, y_sub);
  const Complex<F> den = y0 * B + C;
  if (den == Complex<F>(F(0))) return {Complex<F>(F(0)), phase_product, F(0), F(1)};
  const Complex<F> r = div(y0 * B - C, den);
  const Complex<F> t_over_2y0 = div(phase_product, den);
  return {r, F(2) * y0 * t_over_2y0, std::norm(r),
          F(4) * y0 * y_sub.real() * std::norm(t_over_2y0)};
}

}  // namespace spectra::optics_detail
