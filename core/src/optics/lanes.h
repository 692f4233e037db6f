#pragma once
// Four doubles processed together: one lane per hero wavelength of a path (private to
// core/src: the optics and the thinfilm BSDF's glue). The type is a GCC/Clang vector extension,
// so each operator is one AVX2 instruction with -march=native, two SSE2 instructions without
// AVX, and plain scalar code elsewhere; intrinsics only where the extension has no operator (sqrt, the sign-bit mask).
//
// The elementary functions are written here rather than taken from libm, because libm has no
// vector sincos or exp that GCC calls without -ffast-math:
// - sincos: Cody & Waite argument reduction (W. J. Cody, W. Waite, Software Manual for the
//   Elementary Functions, 1980, ch. 8) by π/2 split into three parts, then the Taylor series of
//   sin and cos on [−π/4, π/4] to degree 17 and 16 (remainders below 5e-17), with the quadrant
//   selecting and negating them;
// - exp for x ≤ 0: x = m ln2 + r, |r| ≤ ln2/2 (ln2 in two parts, Cody & Waite ch. 6), the
//   Taylor series of e^r to degree 13 (remainder below 5e-18), and 2^m built in the exponent
//   bits.
// Both agree with glibc to a few ulp (thin_film_lanes_test checks the Airy film built on them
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

// Arguments up to this magnitude are reduced exactly enough (the quadrant count stays below
// 2^20, so its products with the first two parts of π/2, 33 bits each, are exact). Beyond it
// the caller uses the scalar std::sin and std::cos.
constexpr double kSincosMaxArgument = 1.0e6;

// sin x and cos x for |x| ≤ kSincosMaxArgument.
inline void sincos(D4 x, D4& sin_x, D4& cos_x) {
  M4 quadrant;
  const D4 k = round_to_integer(x * 0x1.45f306dc9c883p-1, quadrant);  // x · 2/π
  // π/2 = kPiOver2A + kPiOver2B + kPiOver2C to 1e-37.
  constexpr double kPiOver2A = 0x1.921fb544p+0, kPiOver2B = 0x1.0b4611a6p-34,
                   kPiOver2C = 0x1.3198a2e037073p-69;
  const D4 r = ((x - k * kPiOver2A) - k * kPiOver2B) - k * kPiOver2C;
  const D4 z = r * r, z2 = z * z, z4 = z2 * z2;
  // Taylor coefficients (−1)^j / (2j+1)! and (−1)^j / (2j)!, summed in Estrin's scheme (pairs,
  // then pairs of pairs): the chain of dependent multiply-adds is 4 long instead of 8.
  const D4 s_high = (1.0 / 362880 - z * (1.0 / 39916800)) +
                    z2 * (1.0 / 6227020800 - z * (1.0 / 1307674368000)) +
                    z4 * (1.0 / 355687428096000);
  const D4 s_low = (-1.0 / 6 + z * (1.0 / 120)) + z2 * (-1.0 / 5040);
  const D4 s = r + (r * z) * (s_low + (z2 * z) * s_high);
  const D4 c_high = (1.0 / 40320 - z * (1.0 / 3628800)) +
                    z2 * (1.0 / 479001600 - z * (1.0 / 87178291200)) + z4 * (1.0 / 20922789888000);
  const D4 c_low = (-1.0 / 2 + z * (1.0 / 24)) + z2 * (-1.0 / 720);
  const D4 c = 1.0 + z * (c_low + (z2 * z) * c_high);
  // Quadrant q = k mod 4: sin x = s, c, −s, −c and cos x = c, −s, −c, s for q = 0, 1, 2, 3.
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
  // Taylor coefficients 1/n!, n = 0…13, in Estrin's scheme (as sincos).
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

}  // namespace spectra::lanes
