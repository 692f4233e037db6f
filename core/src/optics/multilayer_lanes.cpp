// multilayer_lanes (spectra/optics/transfer_matrix_stack.h): the transfer-matrix stack of transfer_matrix_stack.cpp (Born &
// Wolf, Principles of Optics, 7th ed., §1.6.2-1.6.3, §14.4; Byrnes, arXiv:1603.02720, §3) for
// four hero wavelengths in the four lanes of lanes.h, in double.
//
// Instead of the matrix product Π M_j followed by [B, C] = (Π M_j)[1, Y_sub], the vector is
// carried from the substrate side, v ← M_j v for j = n … 1: the same [B, C] with four complex
// products per layer and polarisation where a matrix product needs eight. Two forms of M_j:
// - lossless and propagating in every lane: Y and δ are real, and the unscaled matrix
//   [[cos δ, −i sin δ/Y], [−i Y sin δ, cos δ]] is applied in real arithmetic (eight real
//   products per polarisation); |e^{iδ}| = 1, so scaling it would change neither r nor |t|, and
//   |sin δ/Y| ≤ k₀d keeps it bounded;
// - otherwise (absorbing, evanescent or exactly at the critical angle in some lane): the matrix
//   of TransferMatrixStack times e^{iδ}, entries (1 + e^{2iδ})/2 and e^{iδ} sin δ/Y =
//   k₀d (e^{2iδ} − 1)/(2iδ) (k₀d where 2iδ = 0, the scalar code's special case), whose |e^{iδ}|²
//   is put back into T: T = 4 y₀ Re(Y_sub) Π|e^{iδ_j}|² / |y₀B + C|².
// The vector may hold lanes of both forms in any order: the scaling of a layer multiplies B and C
// alike, which leaves r unchanged, and only its magnitude enters T.
#include "optics/multilayer_lanes.h"

#include "optics/lanes.h"
#include "optics/stratified.h"

namespace spectra {
namespace {

using lanes::broadcast;
using lanes::C4;
using lanes::D4;
using lanes::M4;
using lanes::select;

// The characteristic vector [B, C] of one polarisation.
struct Vector2 {
  C4 b, c;
};

// −i·w = (Im w, −Re w)
inline C4 minus_i(C4 w) { return {w.im, -w.re}; }

struct StackState {
  Vector2 s, p;
  D4 transmitted_phase;  // Π |e^{iδ_j}|² of the layers applied in scaled form
};

// v ← [[cos δ, −i b], [−i c, cos δ]] v with real b = sin δ / Y and c = Y sin δ.
[[gnu::always_inline]] inline void apply_real(Vector2& v, D4 cos_delta, D4 b, D4 c) {
  const C4 b_new{cos_delta * v.b.re + b * v.c.im, cos_delta * v.b.im - b * v.c.re};
  const C4 c_new{cos_delta * v.c.re + c * v.b.im, cos_delta * v.c.im - c * v.b.re};
  v = {b_new, c_new};
}

// v ← [[diagonal, −i a12], [−i a21, diagonal]] v.
[[gnu::always_inline]] inline void apply_complex(Vector2& v, C4 diagonal, C4 a12, C4 a21) {
  const C4 b_new = diagonal * v.b + minus_i(a12 * v.c);
  const C4 c_new = minus_i(a21 * v.b) + diagonal * v.c;
  v = {b_new, c_new};
}

// A layer with k = 0 and N² − n₀² sin²θ₀ > 0 in every lane (radicand > 0, real): its matrix
// [[cos δ, −i b], [−i c, cos δ]] for s and p.
struct RealLayer {
  D4 cos_delta, b_s, c_s, b_p, c_p;
};

[[gnu::always_inline]] inline RealLayer real_layer(D4 n, D4 radicand, D4 d_over_lambda) {
  const D4 y = lanes::sqrt(radicand);
  D4 sin_delta, cos_delta;
  // δ = 2π (d/λ) N cosθ is 4 (d/λ) N cosθ quarter turns (4× is exact).
  lanes::sincos_quarter_turns_unbounded(4.0 * d_over_lambda * y, sin_delta, cos_delta);
  const D4 n2 = n * n;
  // One division for 1/Y_s = n²·inv and 1/n² = Y_s·inv (Y_p = Y_s / n²).
  const D4 inv = 1.0 / (y * n2);
  const D4 b_s = sin_delta * (n2 * inv), c_s = y * sin_delta;
  return {cos_delta, b_s, c_s, b_s * n2, c_s * (y * inv)};
}

[[gnu::always_inline]] inline void apply_lossless(StackState& st, const RealLayer& l) {
  apply_real(st.s, l.cos_delta, l.b_s, l.c_s);
  apply_real(st.p, l.cos_delta, l.b_p, l.c_p);
}

// Any other layer: the scaled complex matrix of optics_detail::layer_phase and layer_matrix,
// [[diagonal, −i a12], [−i a21, diagonal]] for s and p, and |e^{iδ}|².
struct ComplexLayer {
  C4 diagonal, a12_s, a21_s, a12_p, a21_p;
  D4 magnitude2;
};

[[gnu::always_inline]] inline ComplexLayer complex_layer(C4 ior, C4 radicand, D4 d_over_lambda) {
  const C4 y = lanes::sqrt_upper(radicand);  // N cosθ, Im ≥ 0
  const D4 kd = optics_detail::kTwoPi<double> * d_over_lambda;
  const D4 im_delta = kd * y.im;  // ≥ 0
  D4 s, c;
  lanes::sincos_quarter_turns_unbounded(4.0 * d_over_lambda * y.re, s, c);
  const D4 magnitude = lanes::exp_nonpositive(-im_delta);
  const C4 e_i_delta{magnitude * c, magnitude * s};
  const C4 e_2i_delta = e_i_delta * e_i_delta;
  // z = 2iδ; e^z − 1 = expm1(x) cos y − 2 sin²(y/2) + i e^x sin y (x = Re z ≤ 0, y = Im z), where
  // neither real term cancels the other, as in layer_phase.
  const C4 z{-2.0 * im_delta, 2.0 * (kd * y.re)};
  const M4 z_zero = (z.re == 0.0) & (z.im == 0.0);
  const D4 two_s2 = 2.0 * s * s;
  const C4 em1{lanes::expm1_nonpositive(z.re) * (1.0 - two_s2) - two_s2,
               (magnitude * magnitude) * (2.0 * s * c)};
  const C4 ratio = lanes::div(em1, {select(z_zero, broadcast(1.0), z.re), z.im});
  const C4 sin_over_y{select(z_zero, kd, kd * ratio.re),
                      select(z_zero, broadcast(0.0), kd * ratio.im)};
  const C4 n2 = ior * ior, y2 = y * y;
  // s: sin δ/Y = sin_over_y, Y sin δ = Y²·sin_over_y; p (Y_p = Y/N²): N²·sin_over_y and
  // (Y²/N²)·sin_over_y.
  return {broadcast(0.5) * (broadcast(1.0) + e_2i_delta),
          sin_over_y,
          y2 * sin_over_y,
          n2 * sin_over_y,
          lanes::div(y2, n2) * sin_over_y,
          magnitude * magnitude};
}

[[gnu::always_inline]] inline void apply_layer(StackState& st, const ComplexLayer& l) {
  apply_complex(st.s, l.diagonal, l.a12_s, l.a21_s);
  apply_complex(st.p, l.diagonal, l.a12_p, l.a21_p);
  st.transmitted_phase = st.transmitted_phase * l.magnitude2;
}
[[gnu::always_inline]] inline void apply_layer(StackState& st, const RealLayer& l) {
  apply_lossless(st, l);
}

// One layer as it comes: its index, thickness in wavelengths and radicand, and which form it takes.
struct LayerInput {
  C4 ior, radicand;
  D4 d_over_lambda;
  bool general;  // absorbing or not propagating in some lane
};

template <bool General>
[[gnu::always_inline]] inline auto layer_form(const LayerInput& in) {
  if constexpr (General)
    return complex_layer(in.ior, in.radicand, in.d_over_lambda);
  else
    return real_layer(in.ior.re, in.radicand.re, in.d_over_lambda);
}

// Two consecutive layers, a then b (from the substrate side), computed side by side so that
// their chains overlap, then applied in order. Everything is inlined in the loop below: out of
// line, the state would live in memory (by reference) or be copied per call (by value).
template <bool GeneralA, bool GeneralB>
[[gnu::always_inline]] inline void apply_pair(StackState& st, const LayerInput& a,
                                              const LayerInput& b) {
  const auto form_a = layer_form<GeneralA>(a);
  const auto form_b = layer_form<GeneralB>(b);
  apply_layer(st, form_a);
  apply_layer(st, form_b);
}

// R and T of one polarisation from [B, C], as optics_detail::channel_from_matrix: y₀B + C = 0
// only at grazing incidence with every index equal to the ambient's (no interface: R = 0, T = 1).
[[gnu::always_inline]] inline void channel(const Vector2& v, D4 y0, D4 re_y_sub,
                                           D4 transmitted_phase, double* R, double* T) {
  const C4 den = y0 * v.b + v.c, num = y0 * v.b - v.c;
  const M4 zero = (den.re == 0.0) & (den.im == 0.0);
  const D4 inv = 1.0 / select(zero, broadcast(1.0), lanes::norm(den));
  lanes::store(R, select(zero, broadcast(0.0), lanes::norm(num) * inv));
  lanes::store(T, select(zero, broadcast(1.0), 4.0 * y0 * re_y_sub * transmitted_phase * inv));
}

PolarizedRTLanes evaluate(D4 cos_theta_i, D4 eta_ambient, const MultilayerLanesLayer* layers,
                          std::size_t count, D4 substrate_n, D4 substrate_k, D4 wavelength_nm) {
  const D4 c0 = lanes::clamp_cos(cos_theta_i);
  const D4 n_cos0 = eta_ambient * c0;
  const C4 substrate{substrate_n, substrate_k};
  const C4 y_sub_s = lanes::sqrt_upper(lanes::n_cos_theta_squared(substrate, eta_ambient, n_cos0));
  const C4 y_sub_p = lanes::div(y_sub_s, substrate * substrate);
  const D4 zero = broadcast(0.0), one = broadcast(1.0);
  StackState st{{{one, zero}, y_sub_s}, {{one, zero}, y_sub_p}, one};
  const D4 inv_lambda = 1.0 / wavelength_nm;
  // Each layer's chain (radicand → √ → phase → sincos → matrix) is long, and the processor's
  // window holds about one layer: layers are computed two at a time, side by side (apply_pair).
  const auto input = [&](std::size_t at) {
    const MultilayerLanesLayer& l = layers[at];
    LayerInput in;
    in.ior = {lanes::load(l.n), lanes::load(l.k)};
    in.d_over_lambda = lanes::load(l.thickness_nm) * inv_lambda;
    in.radicand = lanes::n_cos_theta_squared(in.ior, eta_ambient, n_cos0);
    in.general = lanes::any((in.ior.im != 0.0) | (in.radicand.re <= 0.0));
    return in;
  };
  std::size_t j = count;
  for (; j >= 2; j -= 2) {
    const LayerInput a = input(j - 1), b = input(j - 2);
    if (a.general)
      b.general ? apply_pair<true, true>(st, a, b) : apply_pair<true, false>(st, a, b);
    else
      b.general ? apply_pair<false, true>(st, a, b) : apply_pair<false, false>(st, a, b);
  }
  if (j == 1) {
    const LayerInput a = input(0);
    if (a.general)
      apply_layer(st, layer_form<true>(a));
    else
      apply_layer(st, layer_form<false>(a));
  }
  PolarizedRTLanes out;
  channel(st.s, n_cos0, y_sub_s.re, st.transmitted_phase, out.R_s, out.T_s);
  channel(st.p, c0 / eta_ambient, y_sub_p.re, st.transmitted_phase, out.R_p, out.T_p);
  return out;
}

}  // namespace

PolarizedRTLanes multilayer_lanes(D4 cos_theta_i, D4 eta_ambient,
                                  const MultilayerLanesLayer* layers, std::size_t count,
                                  D4 substrate_n, D4 substrate_k, D4 wavelength_nm) {
  return evaluate(cos_theta_i, eta_ambient, layers, count, substrate_n, substrate_k, wavelength_nm);
}

PolarizedRTLanes multilayer_lanes(const MultilayerLanesInput& in,
                                  const MultilayerLanesLayer* layers, std::size_t count) {
  using lanes::load;
  return evaluate(load(in.cos_theta_i), load(in.eta_ambient), layers, count, load(in.substrate_n),
                  load(in.substrate_k), load(in.wavelength_nm));
}

}  // namespace spectra
