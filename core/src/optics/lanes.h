#pragma once
// Four doubles processed together: one lane per hero wavelength of a path (private to
// core/src: the optics and the thinfilm BSDF's glue). The type is a GCC/Clang vector extension,
// so each operator is one AVX2 instruction with -march=native, two SSE2 instructions without
// AVX, and plain scalar code elsewhere; intrinsics only where the extension has no operator (sqrt, the sign-bit mask).
//
// The elementary functions are written here rather than taken from libm, because libm has no
// vector sincos or exp that GCC calls without -ffast-math:
// - sincos of an angle given in quarter turns (reduced exactly, by subtracting an integer), with
//   fdlibm's minimax polynomials of sin and cos on [−π/4, π/4] (degree 13 and 14) and the
//   quadrant selecting and negating them;
// - exp for x ≤ 0: x = m ln2 + r, |r| ≤ ln2/2 (ln2 in two parts: W. J. Cody, W. Waite, Software
//   Manual for the Elementary Functions, 1980, ch. 6), the
//   Taylor series of e^r to degree 13 (remainder below 5e-18), and 2^m built in the exponent
//   bits.
// Both agree with glibc to a few ulp (airy_film_lanes_test checks the Airy film built on them
// against the scalar path to 1e-12).
#include <cmath>
#include <cstdint>
#include <cstring>

#ifdef __AVX__
#include <immintrin.h>
#endif

namespace spectra::lanes {

constexpr int kLanes = 4;
using D4 = double __attribute__((vector_size(32)));
// Comparison results: all bits set (−1) in a true lane, 0 in a false one.
using M4 = std::int64_t __attribute__((vector_size(32)));

inline D4 broadcast(double x) { return D4{x, x, x, x}; }
inline D4 load(const double* p) {
  D4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, D4 v) { std::memcpy(p, &v, sizeof v); }

// mask ? a : b, lane by lane.
inline D4 select(M4 mask, D4 a, D4 b) { return mask ? a : b; }
inline bool any(M4 mask) {
#ifdef __AVX__
  return _mm256_movemask_pd(reinterpret_cast<__m256d>(mask)) != 0;  // the four sign bits
#else
  return (mask[0] | mask[1] | mask[2] | mask[3]) != 0;
#endif
}

inline D4 abs(D4 x) {
  return reinterpret_cast<D4>(reinterpret_cast<M4>(x) & std::int64_t(0x7fffffffffffffffLL));
}

inline D4 sqrt(D4 x) {
#ifdef __AVX__
  return _mm256_sqrt_pd(x);
#else
  return D4{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
}

// 1.5·2^52: adding it rounds |x| < 2^51 to the nearest integer, which then sits in the low
// mantissa bits (as a two's-complement offset from the constant's own bit pattern).
constexpr double kRoundingShift = 6755399441055744.0;

// Nearest integer n to x, as a double, and n as an integer in every lane.
inline D4 round_to_integer(D4 x, M4& n) {
  const D4 shifted = x + kRoundingShift;
  n = reinterpret_cast<M4>(shifted) - reinterpret_cast<M4>(broadcast(kRoundingShift));
  return shifted - kRoundingShift;
}

// Arguments up to this magnitude (in quarter turns) are reduced exactly: the rounding shift
// above needs |q| < 2^51. Beyond it the caller uses the scalar functions.
constexpr double kSincosMaxQuarterTurns = 0x1p50;

// sin(πq/2) and cos(πq/2) for |q| ≤ kSincosMaxQuarterTurns: the angle in quarter turns, which
// the optics compute directly (the film phase 2δ = 4π d N cosθ / λ is 8 d N cosθ / λ quarter
// turns). The reduction is then exact: f = q − k with k the nearest integer, |f| ≤ 1/2, so the
// only rounding is that of q itself, and quadrant boundaries (q = 0, 1, 2, 3) give 0 and ±1
// exactly.
inline void sincos_quarter_turns(D4 q, D4& sin_x, D4& cos_x) {
  M4 quadrant;
  const D4 f = q - round_to_integer(q, quadrant);
  // The minimax polynomials of fdlibm's __kernel_sin and __kernel_cos (Sun Microsystems, 1993,
  // as in glibc and musl), within 2^-58 on [−π/4, π/4]: sin r = r + r³(S1 + S2 r² + … + S6 r¹⁰),
  // cos r = 1 − r²/2 + r⁴(C1 + C2 r² + … + C6 r¹⁰), here in f = r/(π/2) with each coefficient
  // scaled by its power of π/2 (in double at compile time: a relative rounding of ~1e-16 on
  // terms at most 0.08, far below the result's ulp).
  constexpr double h = 1.57079632679489661923, h2 = h * h;  // π/2
  constexpr double S1 = -1.66666666666666324348e-01 * h2 * h,
                   S2 = 8.33333333332248946124e-03 * h2 * h2 * h,
                   S3 = -1.98412698298579493134e-04 * h2 * h2 * h2 * h,
                   S4 = 2.75573137070700676789e-06 * h2 * h2 * h2 * h2 * h,
                   S5 = -2.50507602534068634195e-08 * h2 * h2 * h2 * h2 * h2 * h,
                   S6 = 1.58969099521155010221e-10 * h2 * h2 * h2 * h2 * h2 * h2 * h;
  constexpr double C0 = -0.5 * h2, C1 = 4.16666666666666019037e-02 * h2 * h2,
                   C2 = -1.38888888888741095749e-03 * h2 * h2 * h2,
                   C3 = 2.48015872894767294178e-05 * h2 * h2 * h2 * h2,
                   C4 = -2.75573143513906633035e-07 * h2 * h2 * h2 * h2 * h2,
                   C5 = 2.08757232129817482790e-09 * h2 * h2 * h2 * h2 * h2 * h2,
                   C6 = -1.13596475577881948265e-11 * h2 * h2 * h2 * h2 * h2 * h2 * h2;
  // Estrin's scheme (pairs, then pairs of pairs): 3 dependent multiply-adds instead of 6.
  const D4 z = f * f, z2 = z * z;
  const D4 s_poly = (S1 + z * S2) + z2 * ((S3 + z * S4) + z2 * (S5 + z * S6));
  const D4 c_poly = (C1 + z * C2) + z2 * ((C3 + z * C4) + z2 * (C5 + z * C6));
  const D4 s = f * h + (f * z) * s_poly;
  const D4 c = 1.0 + z * (C0 + z * c_poly);
  // Quadrant k mod 4: sin = s, c, −s, −c and cos = c, −s, −c, s for k = 0, 1, 2, 3.
  const M4 odd = (quadrant & 1) != 0;
  const M4 sin_negative = (quadrant & 2) != 0;
  const M4 cos_negative = ((quadrant + 1) & 2) != 0;
  const D4 sin_abs = select(odd, c, s), cos_abs = select(odd, s, c);
  sin_x = select(sin_negative, -sin_abs, sin_abs);
  cos_x = select(cos_negative, -cos_abs, cos_abs);
}

// e^x for x ≤ 0; 0 below −708, where e^x is subnormal (< 3.3e-308).
inline D4 exp_nonpositive(D4 x) {
  const M4 underflow = x < -708.0;
  const D4 xc = select(underflow, broadcast(-708.0), x);
  M4 m;
  const D4 md = round_to_integer(xc * 0x1.71547652b82fep+0, m);  // x / ln2
  // ln2 = kLn2A + kLn2B to 1e-27; m·kLn2A is exact (|m| ≤ 1022).
  constexpr double kLn2A = 0x1.62e42ffp-1, kLn2B = -0x1.718432a1b0e26p-35;
  const D4 r = (xc - md * kLn2A) - md * kLn2B;
  // Taylor coefficients 1/n!, n = 0…13, in Estrin's scheme (pairs, then pairs of pairs).
  const D4 r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const D4 p01 = 1.0 + r, p23 = 1.0 / 2 + r * (1.0 / 6), p45 = 1.0 / 24 + r * (1.0 / 120),
           p67 = 1.0 / 720 + r * (1.0 / 5040), p89 = 1.0 / 40320 + r * (1.0 / 362880),
           p1011 = 1.0 / 3628800 + r * (1.0 / 39916800),
           p1213 = 1.0 / 479001600 + r * (1.0 / 6227020800);
  const D4 p = (p01 + r2 * p23) + r4 * (p45 + r2 * p67) + r8 * ((p89 + r2 * p1011) + r4 * p1213);
  // 2^m from its exponent bits; m ≥ −1022 here, so the biased exponent is positive.
  const D4 two_m = reinterpret_cast<D4>((m + std::int64_t(1023)) << 52);
  return select(underflow, broadcast(0.0), p * two_m);
}

// e^x − 1 for x ≤ 0, to a few ulp of the result also where it is small: the Taylor series of
// expm1 to degree 13 for |x| < ln2/2 (remainder below 2e-17 relative), where exp(x) − 1 would
// lose the leading digits to cancellation; exp_nonpositive(x) − 1 beyond, where the result is
// at least 0.29 in magnitude and the subtraction costs at most 2 ulp. The multilayer's layer
// phase needs it for (e^{2iδ} − 1)/(2iδ) of nearly transparent absorbing layers.
inline D4 expm1_nonpositive(D4 x) {
  const D4 x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
  const D4 p12 = 1.0 / 2 + x * (1.0 / 6), p34 = 1.0 / 24 + x * (1.0 / 120),
           p56 = 1.0 / 720 + x * (1.0 / 5040), p78 = 1.0 / 40320 + x * (1.0 / 362880),
           p910 = 1.0 / 3628800 + x * (1.0 / 39916800),
           p1112 = 1.0 / 479001600 + x * (1.0 / 6227020800);
  // x + x²(1/2! + x/3! + … + x¹¹/13!), the bracket in Estrin's scheme.
  const D4 bracket = (p12 + x2 * p34) + x4 * (p56 + x2 * p78) + x8 * (p910 + x2 * p1112);
  const D4 series = x + x2 * bracket;
  return select(x > -0.34657359027997264, series, exp_nonpositive(x) - 1.0);
}

// sincos_quarter_turns for any finite q: the lanes beyond kSincosMaxQuarterTurns (a layer index
// above ~1e12) take libm's sin and cos of the angle reduced exactly by fmod first. Inlined:
// passed by reference through memory, the four-wide results would cost a round trip.
[[gnu::always_inline]] inline void sincos_quarter_turns_unbounded(D4 q, D4& sin_x, D4& cos_x) {
  sincos_quarter_turns(q, sin_x, cos_x);
  if (!any(abs(q) > kSincosMaxQuarterTurns)) return;
  for (int i = 0; i < kLanes; ++i)
    if (std::abs(q[i]) > kSincosMaxQuarterTurns) {
      const double angle = std::fmod(q[i], 4.0) * 1.57079632679489661923;
      sin_x[i] = std::sin(angle);
      cos_x[i] = std::cos(angle);
    }
}

// Complex numbers, four at once, as separate real and imaginary parts.
struct C4 {
  D4 re, im;
};
inline C4 operator+(C4 a, C4 b) { return {a.re + b.re, a.im + b.im}; }
inline C4 operator-(C4 a, C4 b) { return {a.re - b.re, a.im - b.im}; }
inline C4 operator+(D4 a, C4 b) { return {a + b.re, b.im}; }
inline C4 operator-(D4 a, C4 b) { return {a - b.re, -b.im}; }
inline C4 operator*(D4 a, C4 b) { return {a * b.re, a * b.im}; }
inline C4 operator*(C4 a, C4 b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
inline D4 norm(C4 a) { return a.re * a.re + a.im * a.im; }
// a / b for b ≠ 0, as a·conj(b)/|b|²: |b|² neither overflows nor underflows for the indices of
// optics (|b| between 1e-100 and 1e100).
inline C4 div(C4 a, C4 b) {
  const D4 inv = 1.0 / norm(b);
  return {(a.re * b.re + a.im * b.im) * inv, (a.im * b.re - a.re * b.im) * inv};
}

// Principal square root of x + iy with y ≥ 0 (Re ≥ 0, Im ≥ 0), as optics_detail::sqrt_upper:
// t = √((|z| + |x|)/2) adds two terms of one sign, so nothing cancels, and the other part is
// y / 2t. z = 0 gives 0.
inline C4 sqrt_upper(C4 z) {
  const D4 r = sqrt(z.re * z.re + z.im * z.im);
  const D4 t = sqrt(0.5 * (r + abs(z.re)));
  const M4 zero = t == 0.0;
  const D4 other = select(zero, broadcast(0.0), z.im / (2.0 * select(zero, broadcast(1.0), t)));
  const M4 right = z.re >= 0.0;
  return {select(right, t, other), select(right, other, t)};
}

// The optics' own two steps, as optics_detail::clamp_cos and the radicand of
// optics_detail::n_cos_theta (stratified.h) do them for one wavelength:
// |cos θ| clamped to 1;
inline D4 clamp_cos(D4 cos_theta) {
  const D4 cos_abs = abs(cos_theta);
  return select(cos_abs < 1.0, cos_abs, broadcast(1.0));
}
// (N cosθ)² = N² − n₀² sin²θ₀ for N = n + ik, with the same expression, so that it rounds as the
// scalar code does where it vanishes (a critical angle, where R and T depend on its square root
// as √ε).
inline C4 n_cos_theta_squared(C4 ior, D4 eta_ambient, D4 n_cos_ambient) {
  const D4 n = ior.re, k = ior.im;
  const D4 re = (n - eta_ambient) * (n + eta_ambient) - k * k + n_cos_ambient * n_cos_ambient;
  return {re, abs(2.0 * n * k)};
}

}  // namespace spectra::lanes
