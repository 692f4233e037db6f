#include "spectra/color/sampled_wavelengths.h"

#include <algorithm>
#include <cmath>

namespace spectra {

namespace {
constexpr double kA = 0.0072;       // 1/nm
constexpr double kCenterNm = 538.0;  // nm
// Unnormalised CDF of 0.0072/cosh²(0.0072(λ−538)) is tanh(0.0072(λ−538)).
double tanh_at(double lambda_nm) { return std::tanh(kA * (lambda_nm - kCenterNm)); }
const double kTanhMin = tanh_at(kLambdaMinNm);
const double kTanhMax = tanh_at(kLambdaMaxNm);
}  // namespace

float SampledWavelengths::visible_pdf(float lambda_nm) {
  if (lambda_nm < kLambdaMinNm || lambda_nm > kLambdaMaxNm) return 0.0f;
  const double c = std::cosh(kA * (lambda_nm - kCenterNm));
  return float(kA / (c * c) / (kTanhMax - kTanhMin));
}

float SampledWavelengths::sample_visible(float u) {
  const double t = kTanhMin + double(u) * (kTanhMax - kTanhMin);
  const double lambda = kCenterNm + std::atanh(t) / kA;
  return float(std::clamp(lambda, double(kLambdaMinNm), double(kLambdaMaxNm)));
}

SampledWavelengths SampledWavelengths::sample(float u, WavelengthSampling mode) {
  SampledWavelengths w;
  for (int i = 0; i < kNumWavelengths; ++i) {
    float ui = u + float(i) / kNumWavelengths;
    if (ui >= 1.0f) ui -= 1.0f;
    if (mode == WavelengthSampling::Visible) {
      // With t = tanh(a(λ − 538)), the density a/cosh² is a(1 − t²): one log per wavelength
      // instead of atanh and cosh, which matters at four wavelengths per camera sample.
      // t stays within [−0.86, 0.97], where float keeps λ to ~1e-4 nm.
      const float t = float(kTanhMin) + ui * float(kTanhMax - kTanhMin);
      const float lambda = float(kCenterNm) + 0.5f * std::log((1.0f + t) / (1.0f - t)) / float(kA);
      w.lambda_[i] = std::clamp(lambda, kLambdaMinNm, kLambdaMaxNm);
      w.pdf_[i] = float(kA / (kTanhMax - kTanhMin)) * (1.0f - t * t);
    } else {
      w.lambda_[i] = kLambdaMinNm + ui * (kLambdaMaxNm - kLambdaMinNm);
      w.pdf_[i] = 1.0f / (kLambdaMaxNm - kLambdaMinNm);
    }
  }
  return w;
}

void SampledWavelengths::terminate_secondary() {
  if (secondary_terminated()) return;
  for (int i = 1; i < kNumWavelengths; ++i) pdf_[i] = 0.0f;
  pdf_[0] /= kNumWavelengths;
}

}  // namespace spectra
