#pragma once
// SampledWavelengths: the N hero wavelengths of one path (Wilkie et al. 2014, "Hero Wavelength
// Spectral Sampling"): one sampled wavelength and N-1 stratified rotations of it over
// [360, 830] nm, each with its pdf. The importance pdf is the visible-range density of
// Radziszewski et al. 2009 as used by pbrt-v4 (SampleVisibleWavelengths) and Mitsuba 3:
//   p(λ) = 0.0072 / cosh²(0.0072 (λ − 538 nm)), renormalised over [360, 830] nm.
// Rotations are taken in the CDF domain (u + i/N mod 1), so every wavelength has the same
// marginal density and the set stratifies the spectrum.
#include "spectra/color/sampled_spectrum.h"

namespace spectra {

enum class WavelengthSampling { Visible, Uniform };

class SampledWavelengths {
 public:
  // u in [0,1): one uniform number per path.
  static SampledWavelengths sample(float u, WavelengthSampling mode = WavelengthSampling::Visible);

  // Visible-range importance density over [360, 830] nm (per nm) and its inverse CDF.
  static float visible_pdf(float lambda_nm);
  static float sample_visible(float u);

  float lambda_nm(int i) const { return lambda_[i]; }
  float pdf(int i) const { return pdf_[i]; }
  const SampledSpectrum& pdf() const { return pdf_; }

  // A wavelength-dependent interface splits the path: keep the hero wavelength with its pdf
  // divided by N and drop the others (their pdf becomes 0, their contribution is ignored).
  void terminate_secondary();
  bool secondary_terminated() const { return pdf_[1] == 0.0f; }

 private:
  SampledSpectrum lambda_;
  SampledSpectrum pdf_;
};

}  // namespace spectra
