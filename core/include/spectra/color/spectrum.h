#pragma once
// Spectrum: a spectral quantity given in a scene (reflectance, radiance, ...), evaluated at the
// hero wavelengths of a path. Plugins hold one of these per parameter.
//
// | kind         | from XML                                      | meaning                      |
// |--------------|-----------------------------------------------|------------------------------|
// | uniform      | <float name=... value="0.5"/>, <spectrum value="0.5"/> | same value at every λ |
// | tabulated    | <spectrum value="400:0.1, 500:0.3"/> or filename      | piecewise linear in λ (nm), 0 outside |
// | rgb          | <rgb value="r, g, b"/>                         | Jakob–Hanika upsampling; as an illuminant, times D65 |
// | d65          | <spectrum type="d65"/>                          | CIE D65, unit luminance ×scale |
#include <memory>
#include <string>
#include <vector>

#include "spectra/color/sampled_spectrum.h"
#include "spectra/color/sampled_wavelengths.h"
#include "spectra/math/vector.h"

namespace spectra {

class Spectrum {
 public:
  virtual ~Spectrum() = default;
  virtual SampledSpectrum sample(const SampledWavelengths& w) const = 0;
  virtual float eval(float lambda_nm) const = 0;
  // Upper bound over [360, 830] nm: reflectances must stay ≤ 1.
  virtual float max_value() const = 0;
  virtual std::string to_string() const = 0;
};

std::shared_ptr<Spectrum> make_uniform_spectrum(float value);
// (λ, value) pairs in increasing λ. Throws std::invalid_argument when unsorted or empty.
std::shared_ptr<Spectrum> make_tabulated_spectrum(std::vector<float> wavelengths_nm,
                                                  std::vector<float> values);
std::shared_ptr<Spectrum> make_rgb_reflectance_spectrum(Vec3 rgb);
std::shared_ptr<Spectrum> make_rgb_illuminant_spectrum(Vec3 rgb);
std::shared_ptr<Spectrum> make_d65_spectrum(float scale);
// Product of a spectrum and a constant factor (e.g. an emitter's `scale`).
std::shared_ptr<Spectrum> make_scaled_spectrum(std::shared_ptr<Spectrum> base, float scale);

}  // namespace spectra
