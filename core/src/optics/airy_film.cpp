#include "spectra/optics/airy_film.h"

#include "optics/airy_film_lanes.h"
#include "optics/lanes.h"
#include "optics/stratified.h"

namespace spectra {
namespace {

using optics_detail::Channel;
using optics_detail::Complex;

// Below this fraction of its scale the Airy denominator is a near 0/0 whose relative rounding
// error, ε/tolerance, would exceed ~2e-13 in double and ~2e-6 in float (airy_film.h).
template <typename F>
constexpr F kAiryTolerance = F(1e-3);
template <>
constexpr float kAiryTolerance<float> = 3e-2f;

// The characteristic-matrix form of the same film, for the near 0/0 points of the Airy sum.
template <typename F>
Channel<F> matrix_form(F y0, Complex<F> y1, Complex<F> y2, Complex<F> y_s_over_y,
                       Complex<F> film_n_cos, F k0_d) {
  const optics_detail::LayerPhase<F> phase = optics_detail::layer_phase(film_n_cos, k0_d);
  const auto m = optics_detail::layer_matrix(phase, y1, film_n_cos, y_s_over_y);
  return optics_detail::channel_from_matrix(m, y0, y2, phase.e_i_delta);
}

template <typename F>
F k0_d(F thickness_nm, F wavelength_nm) {
  return optics_detail::kTwoPi<F> * thickness_nm / wavelength_nm;
}

template <typename F>
PolarizedRT<F> powers(F cos_theta_i, F eta_ambient, Complex<F> film_ior, F thickness_nm,
                      Complex<F> substrate_ior, F wavelength_nm) {
  return AiryFilm<F>(cos_theta_i, eta_ambient, film_ior, substrate_ior)(thickness_nm,
                                                                         wavelength_nm);
}

template <typename F>
PolarizedAmplitudes<F> amplitudes(F cos_theta_i, F eta_ambient, Complex<F> film_ior,
                                  F thickness_nm, Complex<F> substrate_ior, F wavelength_nm) {
  return AiryFilm<F>(cos_theta_i, eta_ambient, film_ior, substrate_ior)
      .amplitudes(thickness_nm, wavelength_nm);
}

}  // namespace

template <typename F>
typename AiryFilm<F>::Channel AiryFilm<F>::prepare(F y0, Complex y1, Complex y2,
                                                   Complex y_s_over_y) {
  using optics_detail::mul;
  const Complex a = y0 + y1, a_minus = y0 - y1, b = y1 + y2, b_minus = y1 - y2;
  const F tolerance2 = kAiryTolerance<F> * kAiryTolerance<F>;
  return {mul(a, b),
          mul(a_minus, b_minus),
          mul(a_minus, b),
          mul(b_minus, a),
          F(16) * y0 * y2.real() * std::norm(y1),
          tolerance2 * std::norm(a) * std::norm(b),
          y0,
          y1,
          y2,
          y_s_over_y};
}

template <typename F>
AiryFilm<F>::AiryFilm(F cos_theta_i, F eta_ambient, Complex film_ior, Complex substrate_ior) {
  using optics_detail::div;
  using optics_detail::mul;
  const F c0 = optics_detail::clamp_cos(cos_theta_i);
  const F n_cos0 = eta_ambient * c0;
  const Complex film_n2 = mul(film_ior, film_ior);
  film_n_cos_ = optics_detail::n_cos_theta(film_ior, eta_ambient, n_cos0);
  const Complex substrate_n_cos = optics_detail::n_cos_theta(substrate_ior, eta_ambient, n_cos0);
  s_ = prepare(n_cos0, film_n_cos_, substrate_n_cos, Complex(F(1)));
  p_ = prepare(c0 / eta_ambient, div(film_n_cos_, film_n2),
               div(substrate_n_cos, mul(substrate_ior, substrate_ior)), film_n2);
  t_p_to_electric_ = div(Complex(eta_ambient), substrate_ior);
}

template <typename F>
PolarizedRT<F> AiryFilm<F>::operator()(F thickness_nm, F wavelength_nm) const {
  using optics_detail::mul;
  const F kd = k0_d(thickness_nm, wavelength_nm);
  const Complex e_i_delta = optics_detail::exp_i(kd * film_n_cos_);
  const Complex e_2i_delta = mul(e_i_delta, e_i_delta);
  const F transmitted_phase = std::norm(e_i_delta);
  F R[2], T[2];
  const Channel* channels[2] = {&s_, &p_};
  for (int i = 0; i < 2; ++i) {
    const Channel& c = *channels[i];
    const Complex den = c.P + mul(c.Q, e_2i_delta);
    const F den2 = std::norm(den);
    if (den2 <= c.near_singular) {
      const auto m = matrix_form<F>(c.y0, c.y1, c.y2, c.y_s_over_y, film_n_cos_, kd);
      R[i] = m.R, T[i] = m.T;
      continue;
    }
    const F inv = F(1) / den2;
    R[i] = std::norm(c.U + mul(c.V, e_2i_delta)) * inv;
    T[i] = c.T_numerator * transmitted_phase * inv;
  }
  return {R[0], R[1], T[0], T[1]};
}

template <typename F>
PolarizedAmplitudes<F> AiryFilm<F>::amplitudes(F thickness_nm, F wavelength_nm) const {
  using optics_detail::div;
  using optics_detail::mul;
  const F kd = k0_d(thickness_nm, wavelength_nm);
  const Complex e_i_delta = optics_detail::exp_i(kd * film_n_cos_);
  const Complex e_2i_delta = mul(e_i_delta, e_i_delta);
  Complex r[2], t[2];
  const Channel* channels[2] = {&s_, &p_};
  for (int i = 0; i < 2; ++i) {
    const Channel& c = *channels[i];
    const Complex den = c.P + mul(c.Q, e_2i_delta);
    if (std::norm(den) <= c.near_singular) {
      const auto m = matrix_form<F>(c.y0, c.y1, c.y2, c.y_s_over_y, film_n_cos_, kd);
      r[i] = m.r, t[i] = m.t;
      continue;
    }
    r[i] = div(c.U + mul(c.V, e_2i_delta), den);
    t[i] = F(4) * c.y0 * mul(c.y1, div(e_i_delta, den));  // t₀₁t₁₂e^{iδ}/(1 + r₀₁r₁₂e^{2iδ})
  }
  return {r[0], r[1], t[0], mul(t[1], t_p_to_electric_)};
}

// ---- four lanes ---------------------------------------------------------------------------
// The algebra of AiryFilm<double> (the cleared Airy sum), in four lanes and with fewer
// divisions and square roots, which dominate its cost:
// - the p channel is evaluated with its admittances y₀ = cosθ₀/n₀, y₁ = N₁cosθ₁/N₁²,
//   y₂ = N₂cosθ₂/N₂² all multiplied by s = n₀N₁²N₂², which removes their three divisions:
//   r = (U + V e^{2iδ})/(P + Q e^{2iδ}) is a ratio of two forms of degree 2 in (y₀, y₁, y₂), so
//   any complex s leaves it unchanged, and T = 16 y₀ Re(y₂)|y₁|² |e^{iδ}|²/|den|² becomes
//   16 cosθ₀ n₀³ Re(N₂cosθ₂ conj N₂²) |N₁cosθ₁|² |N₁²|² |N₂²|² |e^{iδ}|²/|s² den|²
//   (for a real s > 0 simply 16 y₀ y₂ y₁²/|den|² of the scaled admittances);
// - R and T of both polarisations share one division, and N cosθ of the film and the substrate
//   another;
// - when no lane absorbs (k = 0 in the film and the substrate) and the wave propagates in both
//   (N² − n₀² sin²θ₀ > 0, no total internal reflection), every admittance is real and
//   |e^{iδ}| = 1: the sum is evaluated in real arithmetic, N cosθ is one square root, and only
//   sin 2δ and cos 2δ are needed. Otherwise every lane takes the complex path, itself four-wide.
namespace {

using lanes::C4;
using lanes::D4;
using lanes::M4;

// The lanes switch to the matrix form for a band ten times wider than AiryFilm<double> does
// (airy_film.h): within it the cleared sum loses up to ε/tolerance ≈ 2e-13 to cancellation, and
// the rare lanes there (near the film's critical angle, or thin films near grazing incidence)
// are better served by the scalar matrix form, exact to rounding.
constexpr double kLanesTolerance = 10 * kAiryTolerance<double>;
constexpr double kLanesTolerance2 = kLanesTolerance * kLanesTolerance;

// t = √((|z| + |x|)/2) of lanes::sqrt_upper. A medium without absorption in any lane has
// |z| = |x|, and t = √|x| exactly as the general formula would give it.
D4 half_sum_root(C4 z) {
  const D4 abs_x = lanes::abs(z.re);
  if (!lanes::any(z.im != 0.0)) return lanes::sqrt(abs_x);
  return lanes::sqrt(0.5 * (lanes::sqrt(z.re * z.re + z.im * z.im) + abs_x));
}

// The principal roots (lanes::sqrt_upper) of z1 and z2, with one division for both.
void sqrt_upper_pair(C4 z1, C4 z2, C4& root1, C4& root2) {
  using lanes::broadcast;
  using lanes::select;
  const D4 t1 = half_sum_root(z1), t2 = half_sum_root(z2);
  D4 other1 = broadcast(0.0), other2 = broadcast(0.0);  // y / 2t, and 0 where y = 0
  if (lanes::any((z1.im != 0.0) | (z2.im != 0.0))) {
    const M4 zero1 = t1 == 0.0, zero2 = t2 == 0.0;
    const D4 t1_safe = select(zero1, broadcast(1.0), t1), t2_safe = select(zero2, broadcast(1.0), t2);
    const D4 half_inv = 0.5 / (t1_safe * t2_safe);
    other1 = select(zero1, broadcast(0.0), z1.im * (t2_safe * half_inv));
    other2 = select(zero2, broadcast(0.0), z2.im * (t1_safe * half_inv));
  }
  const M4 right1 = z1.re >= 0.0, right2 = z2.re >= 0.0;
  root1 = {select(right1, t1, other1), select(right1, other1, t1)};
  root2 = {select(right2, t2, other2), select(right2, other2, t2)};
}

// The parts of every lane that both paths share.
struct LaneSetup {
  D4 c0, eta0, n_cos0;
  D4 d_over_lambda, kd;  // the film thickness in wavelengths, and k₀d = 2π d/λ
  C4 film_n2, substrate_n2;
  C4 film_radicand, substrate_radicand;  // (N cosθ)²
};

// The lanes whose cleared sum is a near 0/0 (singular_s, singular_p) get the characteristic-
// matrix form of the scalar code, from the unscaled admittances.
void matrix_form_lanes(const LaneSetup& L, C4 film_n_cos, C4 substrate_n_cos, M4 singular_s,
                       M4 singular_p, PolarizedRTLanes& out) {
  using optics_detail::div;
  for (int i = 0; i < kAiryLanes; ++i) {
    const std::complex<double> y1(film_n_cos.re[i], film_n_cos.im[i]);
    const std::complex<double> y2(substrate_n_cos.re[i], substrate_n_cos.im[i]);
    if (singular_s[i]) {
      const auto m = matrix_form<double>(L.n_cos0[i], y1, y2, 1.0, y1, L.kd[i]);
      out.R_s[i] = m.R, out.T_s[i] = m.T;
    }
    if (singular_p[i]) {
      const std::complex<double> film_n2(L.film_n2.re[i], L.film_n2.im[i]);
      const std::complex<double> substrate_n2(L.substrate_n2.re[i], L.substrate_n2.im[i]);
      const auto m = matrix_form<double>(L.c0[i] / L.eta0[i], div(y1, film_n2), div(y2, substrate_n2),
                                         film_n2, y1, L.kd[i]);
      out.R_p[i] = m.R, out.T_p[i] = m.T;
    }
  }
}

// R = |U + V e|²/|den|², T = T_numerator |e^{iδ}|²/|den|² for both polarisations (den = P + Q e,
// e = e^{2iδ}), from num2 = |U + V e|² and den2 = |den|², with one division. Near 0/0 lanes
// (den2 ≤ near_singular) are left to matrix_form_lanes; their den2 is replaced by 1 so that
// nothing divides by 0.
void powers_lanes(const D4 (&num2)[2], const D4 (&den2)[2], const D4 (&T_numerator)[2],
                  const D4 (&near_singular)[2], D4 transmitted_phase, PolarizedRTLanes& out,
                  M4& singular_s, M4& singular_p) {
  using lanes::broadcast;
  using lanes::select;
  singular_s = den2[0] <= near_singular[0];
  singular_p = den2[1] <= near_singular[1];
  const D4 safe_s = select(singular_s, broadcast(1.0), den2[0]);
  const D4 safe_p = select(singular_p, broadcast(1.0), den2[1]);
  const D4 inv_both = 1.0 / (safe_s * safe_p);
  const D4 inv_s = safe_p * inv_both, inv_p = safe_s * inv_both;
  lanes::store(out.R_s, num2[0] * inv_s);
  lanes::store(out.T_s, T_numerator[0] * transmitted_phase * inv_s);
  lanes::store(out.R_p, num2[1] * inv_p);
  lanes::store(out.T_p, T_numerator[1] * transmitted_phase * inv_p);
}

// ---- lossless, propagating: real admittances
struct RealChannelLanes {
  D4 P, Q, U, V, T_numerator, near_singular;
};

RealChannelLanes prepare_real(D4 y0, D4 y1, D4 y2) {
  const D4 a = y0 + y1, a_minus = y0 - y1, b = y1 + y2, b_minus = y1 - y2;
  const D4 P = a * b;
  return {P, a_minus * b_minus, a_minus * b, b_minus * a, 16.0 * y0 * y2 * (y1 * y1),
          kLanesTolerance2 * (P * P)};
}

// What the lossless film's thicknesses share: N cosθ in the film and substrate and the cleared
// Fresnel products of both polarisations.
struct LosslessFilm {
  D4 film_n_cos, substrate_n_cos;
  RealChannelLanes ch[2];
};

[[gnu::always_inline]] inline LosslessFilm prepare_lossless(const LaneSetup& L) {
  LosslessFilm F;
  F.film_n_cos = lanes::sqrt(L.film_radicand.re);
  F.substrate_n_cos = lanes::sqrt(L.substrate_radicand.re);
  // p, with every admittance times the real s = n₀ n₁² n₂² > 0.
  const D4 n1_2 = L.film_n2.re, n2_2 = L.substrate_n2.re;
  F.ch[0] = prepare_real(L.n_cos0, F.film_n_cos, F.substrate_n_cos);
  F.ch[1] = prepare_real(L.c0 * (n1_2 * n2_2), L.eta0 * (F.film_n_cos * n2_2), L.eta0 * (F.substrate_n_cos * n1_2));
  return F;
}

// The film at the thickness in L (d_over_lambda, kd): the phase and the Airy sum, into `out`
// (written in place: a returned copy of the four-wide stores, read back wider, stalls the
// store-to-load forwarding of the batch's loop).
[[gnu::always_inline]] inline void lossless_lanes(const LaneSetup& L, const LosslessFilm& F, PolarizedRTLanes& out) {
  // 2δ = 4π (d/λ) N₁cosθ₁ is 8 (d/λ) N₁cosθ₁ quarter turns (8× is exact).
  D4 sin_2delta, cos_2delta;
  lanes::sincos_quarter_turns_unbounded(8.0 * L.d_over_lambda * F.film_n_cos, sin_2delta, cos_2delta);
  // |x + y e^{2iδ}|² with real x, y: (x + y cos 2δ)² + (y sin 2δ)², not expanded, whose
  // rounding would grow with the square of the cancellation in a near 0/0 denominator.
  D4 num2[2], den2[2], T_numerator[2], near_singular[2];
  for (int c = 0; c < 2; ++c) {
    const D4 den_re = F.ch[c].P + F.ch[c].Q * cos_2delta, den_im = F.ch[c].Q * sin_2delta;
    const D4 num_re = F.ch[c].U + F.ch[c].V * cos_2delta, num_im = F.ch[c].V * sin_2delta;
    den2[c] = den_re * den_re + den_im * den_im;
    num2[c] = num_re * num_re + num_im * num_im;
    T_numerator[c] = F.ch[c].T_numerator;
    near_singular[c] = F.ch[c].near_singular;
  }
  M4 singular_s, singular_p;
  powers_lanes(num2, den2, T_numerator, near_singular, lanes::broadcast(1.0), out, singular_s,
               singular_p);
  if (lanes::any(singular_s | singular_p)) {
    const D4 zero = lanes::broadcast(0.0);
    matrix_form_lanes(L, {F.film_n_cos, zero}, {F.substrate_n_cos, zero}, singular_s, singular_p, out);
  }
}

// ---- general: complex admittances
struct ComplexChannelLanes {
  C4 P, Q, U, V;
  D4 T_numerator, near_singular;
};

ComplexChannelLanes prepare_complex(C4 y0, C4 y1, C4 y2, D4 T_numerator) {
  const C4 a = y0 + y1, a_minus = y0 - y1, b = y1 + y2, b_minus = y1 - y2;
  return {a * b, a_minus * b_minus, a_minus * b, b_minus * a, T_numerator,
          kLanesTolerance2 * lanes::norm(a) * lanes::norm(b)};
}

// What the general film's thicknesses share (as LosslessFilm).
struct ComplexFilm {
  C4 film_n_cos, substrate_n_cos;
  ComplexChannelLanes ch[2];
};

[[gnu::always_inline]] inline ComplexFilm prepare_complex_film(const LaneSetup& L) {
  ComplexFilm F;
  sqrt_upper_pair(L.film_radicand, L.substrate_radicand, F.film_n_cos, F.substrate_n_cos);
  const D4 film_n_cos2 = lanes::norm(F.film_n_cos);
  const D4 zero = lanes::broadcast(0.0);
  // p, with every admittance times s = n₀N₁²N₂² (above).
  const D4 Re_y2_conj_n2 =
      F.substrate_n_cos.re * L.substrate_n2.re + F.substrate_n_cos.im * L.substrate_n2.im;
  F.ch[0] = prepare_complex({L.n_cos0, zero}, F.film_n_cos, F.substrate_n_cos,
                            16.0 * L.n_cos0 * F.substrate_n_cos.re * film_n_cos2);
  F.ch[1] = prepare_complex(L.c0 * (L.film_n2 * L.substrate_n2), L.eta0 * (F.film_n_cos * L.substrate_n2),
                            L.eta0 * (F.substrate_n_cos * L.film_n2),
                            16.0 * L.c0 * (L.eta0 * L.eta0 * L.eta0) * Re_y2_conj_n2 * film_n_cos2 *
                                lanes::norm(L.film_n2) * lanes::norm(L.substrate_n2));
  return F;
}

[[gnu::always_inline]] inline void complex_lanes(const LaneSetup& L, const ComplexFilm& F, PolarizedRTLanes& out) {
  // e^{iδ}, δ = k₀d N₁cosθ₁ (Im δ ≥ 0, so |e^{iδ}| ≤ 1).
  const C4 delta = L.kd * F.film_n_cos;
  D4 sin_delta, cos_delta;
  lanes::sincos_quarter_turns_unbounded(4.0 * L.d_over_lambda * F.film_n_cos.re, sin_delta, cos_delta);
  const D4 magnitude =
      lanes::any(delta.im != 0.0) ? lanes::exp_nonpositive(-delta.im) : lanes::broadcast(1.0);
  const C4 e_i_delta{magnitude * cos_delta, magnitude * sin_delta};
  const C4 e_2i_delta = e_i_delta * e_i_delta;
  D4 num2[2], den2[2], T_numerator[2], near_singular[2];
  for (int c = 0; c < 2; ++c) {
    den2[c] = lanes::norm(F.ch[c].P + F.ch[c].Q * e_2i_delta);
    num2[c] = lanes::norm(F.ch[c].U + F.ch[c].V * e_2i_delta);
    T_numerator[c] = F.ch[c].T_numerator;
    near_singular[c] = F.ch[c].near_singular;
  }
  M4 singular_s, singular_p;
  powers_lanes(num2, den2, T_numerator, near_singular, lanes::norm(e_i_delta), out, singular_s,
               singular_p);
  if (lanes::any(singular_s | singular_p))
    matrix_form_lanes(L, F.film_n_cos, F.substrate_n_cos, singular_s, singular_p, out);
}

[[gnu::noinline]] PolarizedRTLanes complex_lanes(const LaneSetup& L) {
  PolarizedRTLanes out;
  complex_lanes(L, prepare_complex_film(L), out);
  return out;
}

}  // namespace

namespace {

// Everything of LaneSetup but the thickness; true when some lane needs complex admittances.
[[gnu::always_inline]] inline bool setup_lanes(D4 cos_theta_i, D4 eta_ambient, D4 film_n, D4 film_k,
                                               D4 substrate_n, D4 substrate_k, LaneSetup& L) {
  L.c0 = lanes::clamp_cos(cos_theta_i);
  L.eta0 = eta_ambient;
  L.n_cos0 = L.eta0 * L.c0;
  const C4 film{film_n, film_k};
  const C4 substrate{substrate_n, substrate_k};
  L.film_n2 = film * film;
  L.substrate_n2 = substrate * substrate;
  L.film_radicand = lanes::n_cos_theta_squared(film, L.eta0, L.n_cos0);
  L.substrate_radicand = lanes::n_cos_theta_squared(substrate, L.eta0, L.n_cos0);
  const M4 complex = (L.film_radicand.im != 0.0) | (L.substrate_radicand.im != 0.0) |
                     (L.film_radicand.re <= 0.0) | (L.substrate_radicand.re <= 0.0);
  return lanes::any(complex);
}

[[gnu::always_inline]] inline void set_thickness(D4 thickness_nm, D4 wavelength_nm, LaneSetup& L) {
  L.d_over_lambda = thickness_nm / wavelength_nm;
  L.kd = optics_detail::kTwoPi<double> * L.d_over_lambda;
}

// The body of both entry points, inlined into each (the struct one is used by the tests and
// benches, the register one by the renderer).
[[gnu::always_inline]] inline PolarizedRTLanes evaluate_lanes(D4 cos_theta_i, D4 eta_ambient, D4 film_n,
                                                              D4 film_k, D4 thickness_nm, D4 substrate_n,
                                                              D4 substrate_k, D4 wavelength_nm) {
  LaneSetup L;
  set_thickness(thickness_nm, wavelength_nm, L);
  const bool complex = setup_lanes(cos_theta_i, eta_ambient, film_n, film_k, substrate_n, substrate_k, L);
  if (complex) return complex_lanes(L);
  PolarizedRTLanes out;
  lossless_lanes(L, prepare_lossless(L), out);
  return out;
}

}  // namespace

void airy_film_lanes_thicknesses(D4 cos_theta_i, D4 eta_ambient, D4 film_n, D4 film_k, D4 substrate_n,
                                 D4 substrate_k, D4 wavelength_nm, const double* thickness_nm, int count,
                                 PolarizedRTLanes* out) {
  LaneSetup L;
  if (setup_lanes(cos_theta_i, eta_ambient, film_n, film_k, substrate_n, substrate_k, L)) {
    const ComplexFilm F = prepare_complex_film(L);
    for (int j = 0; j < count; ++j) {
      set_thickness(lanes::broadcast(thickness_nm[j]), wavelength_nm, L);
      complex_lanes(L, F, out[j]);
    }
    return;
  }
  const LosslessFilm F = prepare_lossless(L);
  for (int j = 0; j < count; ++j) {
    set_thickness(lanes::broadcast(thickness_nm[j]), wavelength_nm, L);
    lossless_lanes(L, F, out[j]);
  }
}

PolarizedRTLanes airy_film_lanes(D4 cos_theta_i, D4 eta_ambient, D4 film_n, D4 film_k, D4 thickness_nm,
                                 D4 substrate_n, D4 substrate_k, D4 wavelength_nm) {
  return evaluate_lanes(cos_theta_i, eta_ambient, film_n, film_k, thickness_nm, substrate_n, substrate_k,
                        wavelength_nm);
}

PolarizedRTLanes airy_film_lanes(const AiryFilmLanesInput& in) {
  using lanes::load;
  return evaluate_lanes(load(in.cos_theta_i), load(in.eta_ambient), load(in.film_n), load(in.film_k),
                         load(in.thickness_nm), load(in.substrate_n), load(in.substrate_k),
                         load(in.wavelength_nm));
}

template class AiryFilm<float>;
template class AiryFilm<double>;
template class AiryFilm<long double>;

PolarizedRT<float> airy_film(float cos_theta_i, float eta_ambient, std::complex<float> film_ior,
                             float thickness_nm, std::complex<float> substrate_ior,
                             float wavelength_nm) {
  return powers(cos_theta_i, eta_ambient, film_ior, thickness_nm, substrate_ior, wavelength_nm);
}
PolarizedRT<double> airy_film(double cos_theta_i, double eta_ambient,
                              std::complex<double> film_ior, double thickness_nm,
                              std::complex<double> substrate_ior, double wavelength_nm) {
  return powers(cos_theta_i, eta_ambient, film_ior, thickness_nm, substrate_ior, wavelength_nm);
}
PolarizedRT<long double> airy_film(long double cos_theta_i, long double eta_ambient,
                                   std::complex<long double> film_ior, long double thickness_nm,
                                   std::complex<long double> substrate_ior,
                                   long double wavelength_nm) {
  return powers(cos_theta_i, eta_ambient, film_ior, thickness_nm, substrate_ior, wavelength_nm);
}

PolarizedAmplitudes<float> airy_film_amplitudes(float cos_theta_i, float eta_ambient,
                                                std::complex<float> film_ior, float thickness_nm,
                                                std::complex<float> substrate_ior,
                                                float wavelength_nm) {
  return amplitudes(cos_theta_i, eta_ambient, film_ior, thickness_nm, substrate_ior,
                    wavelength_nm);
}
PolarizedAmplitudes<double> airy_film_amplitudes(double cos_theta_i, double eta_ambient,
                                                 std::complex<double> film_ior,
                                                 double thickness_nm,
                                                 std::complex<double> substrate_ior,
                                                 double wavelength_nm) {
  return amplitudes(cos_theta_i, eta_ambient, film_ior, thickness_nm, substrate_ior,
                    wavelength_nm);
}
PolarizedAmplitudes<long double> airy_film_amplitudes(
    long double cos_theta_i, long double eta_ambient, std::complex<long double> film_ior,
    long double thickness_nm, std::complex<long double> substrate_ior, long double wavelength_nm) {
  return amplitudes(cos_theta_i, eta_ambient, film_ior, thickness_nm, substrate_ior,
                    wavelength_nm);
}

PolarizedRT<float> airy_film_thin_walled(float cos_theta_i, float eta_ambient,
                                         std::complex<float> film_ior, float thickness_nm,
                                         float wavelength_nm) {
  return powers(cos_theta_i, eta_ambient, film_ior, thickness_nm,
                std::complex<float>(eta_ambient), wavelength_nm);
}
PolarizedRT<double> airy_film_thin_walled(double cos_theta_i, double eta_ambient,
                                          std::complex<double> film_ior, double thickness_nm,
                                          double wavelength_nm) {
  return powers(cos_theta_i, eta_ambient, film_ior, thickness_nm,
                std::complex<double>(eta_ambient), wavelength_nm);
}
PolarizedRT<long double> airy_film_thin_walled(long double cos_theta_i, long double eta_ambient,
                                               std::complex<long double> film_ior,
                                               long double thickness_nm,
                                               long double wavelength_nm) {
  return powers(cos_theta_i, eta_ambient, film_ior, thickness_nm,
                std::complex<long double>(eta_ambient), wavelength_nm);
}

}  // namespace spectra
