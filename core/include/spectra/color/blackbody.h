#pragma once
// Blackbody spectrum: Planck's law for the spectral radiance of a black body,
//
//   B(λ, T) = 2hc² / λ⁵ · 1 / (exp(hc / (λ k_B T)) − 1)      [W·m⁻²·sr⁻¹·nm⁻¹, λ in nm, T in K]
//
// with the exact SI (2019) values of h, c and k_B (CODATA 2018). It is evaluated in the log
// domain, ln B = ln(2hc²/λ⁵) − x − ln(1 − e^(−x)) with x = hc/(λ k_B T), so that no intermediate
// overflows (exp(x) for x ≈ 40000 at 1 K) and nothing is NaN for any positive λ and T. The result
// is exactly 0 only where B itself is below the smallest double (≈ 4.9e-324): over 360–830 nm
// that happens below about 20 K; at 100 K and 360 nm B ≈ 5e-167, tiny but finite.
//
// Scene plugin `blackbody` (Mitsuba 3's `spectrum` plugin of that name, extended):
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <shape type="rectangle">
//     <emitter type="area">
//       <spectrum type="blackbody" name="radiance">
//         <float name="temperature" value="3500"/>
//         <string name="normalize" value="luminance"/>
//       </spectrum>
//     </emitter>
//   </shape>
//
// Sources: M. Planck, Ann. Phys. 4 (1901) 553; constants from the SI Brochure, 9th ed. (BIPM
// 2019); Mitsuba 3 src/spectra/blackbody.cpp for the raw convention (W·m⁻²·sr⁻¹·nm⁻¹, the 1e-9
// converting per-metre to per-nanometre densities, zero outside [360, 830] nm).
#include <memory>

#include "spectra/color/spectrum.h"

namespace spectra {

// Exact SI defining constants (SI Brochure, 9th edition, 2019).
inline constexpr double kPlanckConstant_Js = 6.62607015e-34;
inline constexpr double kSpeedOfLight_m_per_s = 299792458.0;
inline constexpr double kBoltzmannConstant_J_per_K = 1.380649e-23;

// ln B(λ, T) with B in W·m⁻²·sr⁻¹·nm⁻¹. Finite for every finite λ > 0 and T > 0 (it can be very
// negative). Throws std::invalid_argument when λ or T is not finite and positive.
double log_planck_radiance(double lambda_nm, double temperature_K);

// B(λ, T) in W·m⁻²·sr⁻¹·nm⁻¹, for any λ > 0 (not only the visible range). Never overflows for
// T ≤ 1e7 K and λ ≥ 1 nm; exactly 0 where B underflows double. Throws like log_planck_radiance.
double planck_radiance(double lambda_nm, double temperature_K);

// The wavelength of the maximum of B(·, T): λ = b / T with Wien's displacement constant
// b = hc / (k_B x₅), x₅ the root of x = 5 (1 − e^(−x)) (≈ 4.965114).
double wien_peak_wavelength_nm(double temperature_K);

enum class BlackbodyNormalization {
  Raw,        // Planck radiance, W·m⁻²·sr⁻¹·nm⁻¹ (Mitsuba 3)
  PeakOne,    // divided by its maximum over [360, 830] nm
  Luminance,  // divided so that CIE 1931 Y = ∫B·ȳ dλ / ∫ȳ dλ = 1
};

// The spectrum scale · B(λ, T) / N, N given by the normalisation; eval is 0 outside
// [360, 830] nm as in Mitsuba 3. Values that underflow float are exactly 0 (raw radiance at
// 360 nm below ~330 K, at 830 nm below ~150 K; the normalised forms are computed in the log
// domain and stay finite at every temperature). Throws std::invalid_argument naming
// `temperature` when the temperature is not finite or outside [1, 1e7] K, and naming `scale`
// when the scale is not finite, is negative, or would push the spectrum beyond float range.
std::shared_ptr<Spectrum> make_blackbody_spectrum(double temperature_K,
                                                  BlackbodyNormalization normalization,
                                                  double scale = 1.0);

}  // namespace spectra
