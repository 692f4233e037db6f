#pragma once
// CIE colorimetry: the 1931 2° standard observer (1 nm table, 360–830 nm), illuminant D65, and
// the XYZ → linear sRGB (Rec. 709 primaries, D65 white) matrix of IEC 61966-2-1.
// Tables come from core/data (CIE 018:2019 / CIE 015:2018), compiled into the library.
#include "spectra/color/sampled_spectrum.h"
#include "spectra/color/sampled_wavelengths.h"
#include "spectra/math/vector.h"

namespace spectra::cie {

// ∫ȳ(λ) dλ over the 1 nm table, ≈ 106.857 nm.
double y_integral();

// Colour-matching functions at lambda_nm, linearly interpolated; 0 outside [360, 830] nm.
Vec3 xyz_bar(float lambda_nm);

// D65 relative SPD (100 at 560 nm), linearly interpolated between its 5 nm samples. The CIE
// table we ship ends at 780 nm; beyond it the last value is held (ȳ there is below 1e-4 of its
// peak, so the choice does not change any colour at float precision).
float d65(float lambda_nm);

// D65 scaled to unit luminance: ∫ d65_normalized·ȳ dλ / ∫ȳ dλ = 1. An RGB emitter's spectrum
// is the upsampled RGB times this (Mitsuba 3's srgb_d65 convention).
float d65_normalized(float lambda_nm);

// Monte Carlo estimate of XYZ from radiance at hero wavelengths: the mean over wavelengths of
// L·cmf/pdf, divided by ∫ȳ. Wavelengths with pdf 0 (terminated) are skipped.
Vec3 xyz_from_samples(const SampledSpectrum& radiance, const SampledWavelengths& wavelengths);

// The same estimate for many spectra at one set of wavelengths (the points of a one-pass sweep):
// the colour-matching values are looked up once. xyz(r) equals xyz_from_samples(r, w) exactly.
class XyzFromSamples {
 public:
  explicit XyzFromSamples(const SampledWavelengths& wavelengths);
  Vec3 xyz(const SampledSpectrum& radiance) const;

 private:
  Vec3 bar_[kNumWavelengths];
  float pdf_[kNumWavelengths];
};

Vec3 xyz_to_linear_srgb(Vec3 xyz);
Vec3 linear_srgb_to_xyz(Vec3 rgb);

}  // namespace spectra::cie
