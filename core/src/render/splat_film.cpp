#include "spectra/render/splat_film.h"

#include <cmath>

#include "spectra/color/cie.h"

namespace spectra {

double filter_integral(const PixelFilter& f) {
  double one_d = 0;
  switch (f.type) {
    case FilterType::Box: one_d = 2.0 * f.radius; break;
    case FilterType::Tent: one_d = f.radius; break;
    case FilterType::Gaussian: {
      // ∫ (exp(−x²/2σ²) − exp(−r²/2σ²)) over (−r, r), r = 4σ (Mitsuba's gaussian rfilter).
      const double s = f.stddev, r = 4 * s;
      one_d = s * std::sqrt(2 * M_PI) * std::erf(r / (s * std::sqrt(2.0))) - 2 * r * std::exp(-r * r / (2 * s * s));
    }
  }
  return one_d * one_d;
}

SplatFilm::SplatFilm(const FilmSettings& settings) : settings_(settings) {
  const Film validated(settings);  // the same limits as a camera film
  inv_filter_integral_ = 1.0 / filter_integral(settings.filter);
  const size_t pixels = size_t(settings.width) * size_t(settings.height);
  xyz_.assign(3 * pixels, 0.0);
  if (settings.spectral_bins > 0) spectral_.assign(pixels * size_t(settings.spectral_bins), 0.0f);
}

void SplatFilm::add_to_pixel(int x, int y, double weight, const PreparedSplat& s) {
  const size_t pixel = size_t(y) * size_t(settings_.width) + size_t(x);
  double* p = &xyz_[3 * pixel];
  p[0] += weight * s.xyz.x;
  p[1] += weight * s.xyz.y;
  p[2] += weight * s.xyz.z;
  if (spectral_.empty()) return;
  float* bins = &spectral_[pixel * size_t(settings_.spectral_bins)];
  for (int i = 0; i < kNumWavelengths; ++i)
    if (s.bin[i] >= 0) bins[s.bin[i]] += float(weight) * s.value[i];
}

PreparedSplat SplatFilm::prepare(const Splat& splat) const {
  PreparedSplat out;
  out.film_pos = splat.film_pos;
  out.xyz = cie::xyz_from_samples(splat.value, splat.w);
  out.valid = splat.value.is_finite() && is_finite(out.xyz);
  for (int i = 0; i < kNumWavelengths; ++i) out.bin[i] = -1, out.value[i] = 0;
  // Spectral bins as Film's (film.cpp): the mean over wavelengths of 1{λ_i ∈ bin} V_i / pdf_i,
  // divided by the bin width.
  const int bins = settings_.spectral_bins;
  if (bins > 0 && out.valid) {
    const float inv_bin_width_nm = float(bins) / (kLambdaMaxNm - kLambdaMinNm);
    for (int i = 0; i < kNumWavelengths; ++i) {
      const float pdf = splat.w.pdf(i), lambda = splat.w.lambda_nm(i);
      if (!(pdf > 0) || lambda < kLambdaMinNm || lambda > kLambdaMaxNm) continue;
      out.bin[i] = int16_t(std::min(int((lambda - kLambdaMinNm) * inv_bin_width_nm), bins - 1));
      out.value[i] = splat.value[i] / pdf * (inv_bin_width_nm / kNumWavelengths);
      out.valid &= std::isfinite(out.value[i]);
    }
  }
  return out;
}

void SplatFilm::add(const PreparedSplat& s) {
  if (!s.valid) {
    ++invalid_samples_;
    return;
  }
  const PixelFilter& f = settings_.filter;
  const Vec2 pos = s.film_pos;
  if (f.type == FilterType::Box && f.radius == 0.5f) {
    const int x = int(std::floor(pos.x)), y = int(std::floor(pos.y));
    if (x >= 0 && x < settings_.width && y >= 0 && y < settings_.height) add_to_pixel(x, y, inv_filter_integral_, s);
    return;
  }
  // Pixel centres c = i + ½ within the support.
  const float r = f.support_radius();
  const int x0 = std::max(0, int(std::floor(pos.x - 0.5f - r)) + 1);
  const int x1 = std::min(settings_.width - 1, int(std::floor(pos.x - 0.5f + r)));
  const int y0 = std::max(0, int(std::floor(pos.y - 0.5f - r)) + 1);
  const int y1 = std::min(settings_.height - 1, int(std::floor(pos.y - 0.5f + r)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const float h = f.eval(float(x) + 0.5f - pos.x, float(y) + 0.5f - pos.y);
      if (h != 0.0f) add_to_pixel(x, y, h * inv_filter_integral_, s);
    }
}

RgbImage SplatFilm::develop(double scale) const {
  return develop_xyz(settings_.width, settings_.height, [&](size_t i) -> std::optional<Vec3> {
    const double* p = &xyz_[3 * i];
    return Vec3(float(p[0] * scale), float(p[1] * scale), float(p[2] * scale));
  });
}

std::vector<float> SplatFilm::develop_spectral(double scale) const {
  std::vector<float> out(spectral_.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = float(spectral_[i] * scale);
  return out;
}

}  // namespace spectra
