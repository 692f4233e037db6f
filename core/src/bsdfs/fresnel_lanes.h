#pragma once
// The glue between a coating's FresnelTerm (one SampledSpectrum per quantity) and the four-lane
// optics it calls (core/src/optics/lanes.h: airy_film.cpp's airy_film_lanes, multilayer_lanes):
// spectra widened to four doubles, and the lanes' R_s, R_p, T_s, T_p back to the unpolarised R
// and T the BSDFs use. Private to core/src/bsdfs (thinfilm.cpp, multilayer.cpp).
#include <array>
#include <cstring>

#include "optics/lanes.h"
#include "spectra/optics/fresnel_term.h"
#include "spectra/color/sampled_wavelengths.h"
#include "spectra/optics/airy_film.h"

namespace spectra::fresnel_lanes {

using F4 = float __attribute__((vector_size(16)));
static_assert(sizeof(SampledSpectrum) == sizeof(F4), "SampledSpectrum is four packed floats");

// Four floats to four doubles (one vcvtps2pd with AVX): exact, as float to double always is.
inline lanes::D4 widen(const SampledSpectrum& s) {
#ifdef __AVX__
  // The intrinsic keeps it one instruction; GCC's generic lowering of the conversion below
  // splits it in two halves for Zen 1.
  return lanes::D4(_mm256_cvtps_pd(_mm_loadu_ps(reinterpret_cast<const float*>(&s))));
#else
  F4 v;
  std::memcpy(&v, &s, sizeof v);
  return __builtin_convertvector(v, lanes::D4);
#endif
}

// The hero wavelengths in nm, widened.
inline lanes::D4 wavelengths_nm(const SampledWavelengths& w) {
  SampledSpectrum s;
  for (int i = 0; i < kNumWavelengths; ++i) s[i] = w.lambda_nm(i);
  return widen(s);
}

// The unpolarised means R = (R_s + R_p)/2 and T = (T_s + T_p)/2 in float, clamped to R in [0, 1]
// and T in [0, 1 − R], all four lanes at once. Each select is std::clamp's
// (v < lo ? lo : hi < v ? hi : v), so that a NaN passes unchanged as it would through std::clamp.
inline FresnelRT unpolarised(const PolarizedRTLanes& f) {
  using lanes::load;
  F4 R = __builtin_convertvector(0.5 * (load(f.R_s) + load(f.R_p)), F4);
  F4 T = __builtin_convertvector(0.5 * (load(f.T_s) + load(f.T_p)), F4);
  const F4 zero = {0.0f, 0.0f, 0.0f, 0.0f}, one = {1.0f, 1.0f, 1.0f, 1.0f};
#ifdef __AVX__
  // maxps(a, b) is a > b ? a : b and minps(a, b) is a < b ? a : b, operand for operand the
  // selects below, in one instruction each (GCC makes a compare and a blend of some of them).
  R = F4(_mm_min_ps(one, _mm_max_ps(zero, R)));
  T = F4(_mm_min_ps(one - R, _mm_max_ps(zero, T)));
#else
  R = R < zero ? zero : R;
  R = one < R ? one : R;
  const F4 T_max = one - R;
  T = T < zero ? zero : T;
  T = T_max < T ? T_max : T;
#endif
  FresnelRT out;
  out.R = SampledSpectrum(std::array<float, kNumWavelengths>{R[0], R[1], R[2], R[3]});
  out.T = SampledSpectrum(std::array<float, kNumWavelengths>{T[0], T[1], T[2], T[3]});
  return out;
}

}  // namespace spectra::fresnel_lanes
