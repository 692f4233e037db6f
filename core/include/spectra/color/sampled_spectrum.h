#pragma once
// SampledSpectrum: values of a spectral quantity at the N hero wavelengths a path carries.
// A plain fixed array with element-wise math, so per-wavelength work has no virtual calls.
#include <array>
#include <cmath>

namespace spectra {

constexpr int kNumWavelengths = 4;
constexpr float kLambdaMinNm = 360.0f;
constexpr float kLambdaMaxNm = 830.0f;

class SampledSpectrum {
 public:
  SampledSpectrum() { v_.fill(0.0f); }
  explicit SampledSpectrum(float c) { v_.fill(c); }
  explicit SampledSpectrum(const std::array<float, kNumWavelengths>& v) : v_(v) {}

  float operator[](int i) const { return v_[i]; }
  float& operator[](int i) { return v_[i]; }

#define SPECTRA_ELEMENTWISE(op)                                                   \
  SampledSpectrum operator op(const SampledSpectrum& o) const {                   \
    SampledSpectrum r;                                                            \
    for (int i = 0; i < kNumWavelengths; ++i) r.v_[i] = v_[i] op o.v_[i];         \
    return r;                                                                     \
  }                                                                               \
  SampledSpectrum& operator op##=(const SampledSpectrum& o) {                     \
    for (int i = 0; i < kNumWavelengths; ++i) v_[i] op## = o.v_[i];               \
    return *this;                                                                 \
  }                                                                               \
  SampledSpectrum operator op(float s) const {                                    \
    SampledSpectrum r;                                                            \
    for (int i = 0; i < kNumWavelengths; ++i) r.v_[i] = v_[i] op s;               \
    return r;                                                                     \
  }                                                                               \
  SampledSpectrum& operator op##=(float s) {                                      \
    for (int i = 0; i < kNumWavelengths; ++i) v_[i] op## = s;                     \
    return *this;                                                                 \
  }
  SPECTRA_ELEMENTWISE(+)
  SPECTRA_ELEMENTWISE(-)
  SPECTRA_ELEMENTWISE(*)
#undef SPECTRA_ELEMENTWISE

  // Division where a zero denominator gives zero: used for throughput / pdf ratios.
  SampledSpectrum safe_div(const SampledSpectrum& o) const {
    SampledSpectrum r;
    for (int i = 0; i < kNumWavelengths; ++i) r.v_[i] = o.v_[i] != 0 ? v_[i] / o.v_[i] : 0.0f;
    return r;
  }

  bool is_black() const {
    for (float x : v_)
      if (x != 0.0f) return false;
    return true;
  }
  bool is_finite() const {
    for (float x : v_)
      if (!std::isfinite(x)) return false;
    return true;
  }
  float max_value() const {
    float m = v_[0];
    for (float x : v_) m = x > m ? x : m;
    return m;
  }
  float average() const {
    float s = 0;
    for (float x : v_) s += x;
    return s / kNumWavelengths;
  }

 private:
  std::array<float, kNumWavelengths> v_;
};

inline SampledSpectrum operator*(float s, const SampledSpectrum& v) { return v * s; }

}  // namespace spectra
