// The constant texture (a spectrum or float parameter given without a texture), luminance and
// the uv transform.
#include <sstream>

#include "spectra/color/cie.h"
#include "spectra/textures/texture.h"

namespace spectra {

namespace {

class ConstantTexture final : public Texture {
 public:
  ConstantTexture(std::shared_ptr<Spectrum> s, float scalar) : spectrum_(std::move(s)), scalar_(scalar) {
    // Bounds of the scalar view as well as of the spectrum, on the 1 nm grid the other
    // spectrum checks use.
    min_ = max_ = scalar_;
    for (float l = kLambdaMinNm; l <= kLambdaMaxNm; l += 1.0f) {
      const float v = spectrum_->eval(l);
      min_ = std::min(min_, v);
      max_ = std::max(max_, v);
    }
    max_ = std::max(max_, spectrum_->max_value());
  }
  SampledSpectrum eval(const SurfaceInteraction&, const SampledWavelengths& w) const override {
    return spectrum_->sample(w);
  }
  float eval_float(const SurfaceInteraction&) const override { return scalar_; }
  float min_value() const override { return min_; }
  float max_value() const override { return max_; }
  std::string to_string() const override { return spectrum_->to_string(); }

 private:
  std::shared_ptr<Spectrum> spectrum_;
  float scalar_;
  float min_ = 0, max_ = 0;
};

}  // namespace

float luminance_under_d65(const Spectrum& s) {
  double num = 0, den = 0;
  for (int l = int(kLambdaMinNm); l <= int(kLambdaMaxNm); ++l) {
    const double weight = double(cie::d65(float(l))) * cie::xyz_bar(float(l)).y;
    num += weight * s.eval(float(l));
    den += weight;
  }
  return float(num / den);
}

std::shared_ptr<const Texture> make_constant_texture(std::shared_ptr<Spectrum> spectrum, float scalar) {
  return std::make_shared<ConstantTexture>(std::move(spectrum), scalar);
}

std::shared_ptr<const Texture> make_constant_texture(std::shared_ptr<Spectrum> spectrum) {
  const float y = luminance_under_d65(*spectrum);
  return std::make_shared<ConstantTexture>(std::move(spectrum), y);
}

UvTransform UvTransform::from_transform(const Transform& t) {
  const Transform::Matrix& m = t.matrix();
  UvTransform r;
  r.a = float(m[0][0]), r.b = float(m[0][1]), r.c = float(m[0][3]);
  r.d = float(m[1][0]), r.e = float(m[1][1]), r.f = float(m[1][3]);
  return r;
}

}  // namespace spectra
