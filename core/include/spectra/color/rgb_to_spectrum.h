#pragma once
// RGB → spectrum upsampling of Jakob & Hanika 2019, "A Low-Dimensional Function Space for
// Efficient Spectral Upsampling": a reflectance is s(λ) = sigmoid(c0 λ² + c1 λ + c2) with
// λ in nm and sigmoid(x) = ½ + x / (2√(1 + x²)), so it always lies in [0, 1]. The coefficients
// for an sRGB colour come from a table fitted by our own optimizer (tools/rgb2spec_opt, run by
// CMake at build time) and are interpolated trilinearly.
#include <array>

#include "spectra/color/sampled_spectrum.h"
#include "spectra/color/sampled_wavelengths.h"
#include "spectra/math/vector.h"

namespace spectra {

struct SigmoidPolynomial {
  float c0 = 0, c1 = 0, c2 = 0;
  float operator()(float lambda_nm) const;
  SampledSpectrum sample(const SampledWavelengths& w) const;
  float max_value() const;  // over [360, 830] nm
};

class RgbToSpectrumTable {
 public:
  // The table for linear sRGB (Rec. 709 primaries, D65 white).
  static const RgbToSpectrumTable& srgb();
  // rgb components must lie in [0, 1]; values outside are clamped.
  SigmoidPolynomial fetch(Vec3 rgb) const;

 private:
  RgbToSpectrumTable() = default;
};

// The spectra an `rgb` parameter means in each role:
// a reflectance: the upsampled spectrum, in [0, 1] (components above 1 are clamped);
struct RgbReflectanceSpectrum {
  explicit RgbReflectanceSpectrum(Vec3 rgb);
  SampledSpectrum sample(const SampledWavelengths& w) const { return poly.sample(w); }
  SigmoidPolynomial poly;
};
// an emitter (unbounded): scale·upsample(rgb/scale)·D65 with scale = 2·max(rgb), which is
// Mitsuba 3's srgb_d65 convention, so (1,1,1) is an equal-luminance D65 white of Y = 1.
struct RgbIlluminantSpectrum {
  explicit RgbIlluminantSpectrum(Vec3 rgb);
  SampledSpectrum sample(const SampledWavelengths& w) const;
  SigmoidPolynomial poly;
  float scale = 0;
};

}  // namespace spectra
