#include "spectra/color/spectrum.h"

#include <algorithm>
#include <array>
#include <sstream>
#include <stdexcept>

#include "spectra/color/cie.h"
#include "spectra/color/rgb_to_spectrum.h"

namespace spectra {

namespace {

class UniformSpectrum final : public Spectrum {
 public:
  explicit UniformSpectrum(float v) : v_(v) {}
  SampledSpectrum sample(const SampledWavelengths&) const override { return SampledSpectrum(v_); }
  float eval(float) const override { return v_; }
  float max_value() const override { return v_; }
  std::string to_string() const override { return "uniform(" + std::to_string(v_) + ")"; }

 private:
  float v_;
};

class TabulatedSpectrum final : public Spectrum {
 public:
  TabulatedSpectrum(std::vector<float> l, std::vector<float> v) : lambda_(std::move(l)), v_(std::move(v)) {
    if (lambda_.empty() || lambda_.size() != v_.size())
      throw std::invalid_argument("tabulated spectrum needs as many wavelengths as values");
    for (size_t i = 1; i < lambda_.size(); ++i)
      if (!(lambda_[i] > lambda_[i - 1]))
        throw std::invalid_argument("tabulated spectrum wavelengths must increase");
  }
  SampledSpectrum sample(const SampledWavelengths& w) const override {
    SampledSpectrum s;
    for (int i = 0; i < kNumWavelengths; ++i) s[i] = eval(w.lambda_nm(i));
    return s;
  }
  float eval(float lambda) const override {
    if (lambda_.size() == 1) return lambda == lambda_[0] ? v_[0] : 0.0f;
    if (lambda < lambda_.front() || lambda > lambda_.back()) return 0.0f;
    const size_t i = std::min<size_t>(
        std::upper_bound(lambda_.begin(), lambda_.end(), lambda) - lambda_.begin(), lambda_.size() - 1);
    const float t = (lambda - lambda_[i - 1]) / (lambda_[i] - lambda_[i - 1]);
    return v_[i - 1] * (1 - t) + v_[i] * t;
  }
  float max_value() const override { return *std::max_element(v_.begin(), v_.end()); }
  std::string to_string() const override {
    return "tabulated(" + std::to_string(lambda_.size()) + " samples)";
  }

 private:
  std::vector<float> lambda_, v_;
};

class RgbReflectance final : public Spectrum {
 public:
  explicit RgbReflectance(Vec3 rgb) : rgb_(rgb), s_(rgb) {}
  SampledSpectrum sample(const SampledWavelengths& w) const override { return s_.sample(w); }
  float eval(float lambda) const override { return s_.poly(lambda); }
  float max_value() const override { return s_.poly.max_value(); }
  std::string to_string() const override {
    std::ostringstream os;
    os << "rgb_reflectance(" << rgb_.x << ", " << rgb_.y << ", " << rgb_.z << ")";
    return os.str();
  }

 private:
  Vec3 rgb_;
  RgbReflectanceSpectrum s_;
};

// An illuminant is evaluated at every emitter hit and every light sample, and sigmoid·D65 is
// the costliest spectrum there is, so it is tabulated at 1 nm. D65's own table has 5 nm knots,
// which the 1 nm grid contains, so only the smooth sigmoid is interpolated (error < 1e-6).
class RgbIlluminant final : public Spectrum {
 public:
  explicit RgbIlluminant(Vec3 rgb) : rgb_(rgb), s_(rgb) {
    for (int i = 0; i < kTableSize; ++i) table_[i] = eval(kLambdaMinNm + float(i));
  }
  SampledSpectrum sample(const SampledWavelengths& w) const override {
    SampledSpectrum s;
    for (int i = 0; i < kNumWavelengths; ++i) {
      const float t = std::clamp(w.lambda_nm(i) - kLambdaMinNm, 0.0f, float(kTableSize - 1));
      const int j = std::min(int(t), kTableSize - 2);
      const float f = t - float(j);
      s[i] = table_[j] * (1.0f - f) + table_[j + 1] * f;
    }
    return s;
  }
  float eval(float lambda) const override {
    return s_.scale * s_.poly(lambda) * cie::d65_normalized(lambda);
  }
  // The table holds eval at every nm, which is what a 1 nm search would look at.
  float max_value() const override { return *std::max_element(table_.begin(), table_.end()); }
  std::string to_string() const override {
    std::ostringstream os;
    os << "rgb_illuminant(" << rgb_.x << ", " << rgb_.y << ", " << rgb_.z << ")";
    return os.str();
  }

 private:
  static constexpr int kTableSize = int(kLambdaMaxNm - kLambdaMinNm) + 1;
  Vec3 rgb_;
  RgbIlluminantSpectrum s_;
  std::array<float, kTableSize> table_;
};

class D65Spectrum final : public Spectrum {
 public:
  explicit D65Spectrum(float scale) : scale_(scale) {}
  SampledSpectrum sample(const SampledWavelengths& w) const override {
    SampledSpectrum s;
    for (int i = 0; i < kNumWavelengths; ++i) s[i] = eval(w.lambda_nm(i));
    return s;
  }
  float eval(float lambda) const override { return scale_ * cie::d65_normalized(lambda); }
  float max_value() const override {
    float m = 0;
    for (float l = kLambdaMinNm; l <= kLambdaMaxNm; l += 1.0f) m = std::max(m, eval(l));
    return m;
  }
  std::string to_string() const override { return "d65(scale=" + std::to_string(scale_) + ")"; }

 private:
  float scale_;
};

class ScaledSpectrum final : public Spectrum {
 public:
  ScaledSpectrum(std::shared_ptr<Spectrum> b, float s) : base_(std::move(b)), scale_(s) {}
  SampledSpectrum sample(const SampledWavelengths& w) const override { return base_->sample(w) * scale_; }
  float eval(float lambda) const override { return base_->eval(lambda) * scale_; }
  float max_value() const override { return base_->max_value() * scale_; }
  std::string to_string() const override {
    return std::to_string(scale_) + " * " + base_->to_string();
  }

 private:
  std::shared_ptr<Spectrum> base_;
  float scale_;
};

}  // namespace

std::shared_ptr<Spectrum> make_uniform_spectrum(float v) { return std::make_shared<UniformSpectrum>(v); }
std::shared_ptr<Spectrum> make_tabulated_spectrum(std::vector<float> l, std::vector<float> v) {
  return std::make_shared<TabulatedSpectrum>(std::move(l), std::move(v));
}
std::shared_ptr<Spectrum> make_rgb_reflectance_spectrum(Vec3 rgb) { return std::make_shared<RgbReflectance>(rgb); }
std::shared_ptr<Spectrum> make_rgb_illuminant_spectrum(Vec3 rgb) { return std::make_shared<RgbIlluminant>(rgb); }
std::shared_ptr<Spectrum> make_d65_spectrum(float scale) { return std::make_shared<D65Spectrum>(scale); }
std::shared_ptr<Spectrum> make_scaled_spectrum(std::shared_ptr<Spectrum> b, float s) {
  return std::make_shared<ScaledSpectrum>(std::move(b), s);
}

}  // namespace spectra
