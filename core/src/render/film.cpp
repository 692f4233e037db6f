#include "spectra/render/film.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

#include "spectra/color/cie.h"

namespace spectra {

namespace {

constexpr float kMaxFilterRadius = float(kMaxFilterRadiusPx);

void validate_settings(const FilmSettings& s) {
  if (s.width <= 0 || s.height <= 0)
    throw std::invalid_argument("film: width and height must be positive (got width " +
                                std::to_string(s.width) + ", height " + std::to_string(s.height) +
                                ")");
  if (s.width > kMaxFilmSide || s.height > kMaxFilmSide)
    throw std::invalid_argument("film: width " + std::to_string(s.width) + " × height " +
                                std::to_string(s.height) + " exceeds the limit of " +
                                std::to_string(kMaxFilmSide) + " pixels per side");
  if (int64_t(s.width) * s.height > kMaxFilmPixels)
    throw std::invalid_argument("film: width " + std::to_string(s.width) + " × height " +
                                std::to_string(s.height) + " = " +
                                std::to_string(int64_t(s.width) * s.height) +
                                " pixels exceeds the limit of 2^28 = " +
                                std::to_string(kMaxFilmPixels) + " pixels");
  if (s.spectral_bins < 0 || s.spectral_bins > kMaxSpectralBins)
    throw std::invalid_argument("film: spectral_bins " + std::to_string(s.spectral_bins) +
                                " must be in [0, " + std::to_string(kMaxSpectralBins) + "]");
  const PixelFilter& f = s.filter;
  if (f.type == FilterType::Box || f.type == FilterType::Tent) {
    if (!(f.radius >= 0.5f && f.radius <= kMaxFilterRadius))
      throw std::invalid_argument(std::string("film: ") + (f.type == FilterType::Box ? "box" : "tent") +
                                  " filter radius " + std::to_string(f.radius) +
                                  " must be in [0.5, 16] pixels (a smaller one leaves gaps)");
  } else {
    if (!(f.stddev > 0.0f && 4 * f.stddev <= kMaxFilterRadius))
      throw std::invalid_argument("film: gaussian filter stddev " + std::to_string(f.stddev) +
                                  " must be in (0, 4] pixels");
  }
}

// Mitsuba 3's gaussian rfilter: the Gaussian minus its value at the radius, so it reaches
// zero continuously there.
float gaussian_1d(float d, float alpha, float bias, float radius) {
  if (!(std::fabs(d) < radius)) return 0.0f;
  return std::max(0.0f, std::exp(alpha * d * d) - bias);
}

float tent_1d(float d, float radius) { return std::max(0.0f, 1.0f - std::fabs(d) / radius); }

}  // namespace

float PixelFilter::eval(float dx, float dy) const {
  if (type == FilterType::Box)
    return (dx > -radius && dx <= radius && dy > -radius && dy <= radius) ? 1.0f : 0.0f;
  if (type == FilterType::Tent) return tent_1d(dx, radius) * tent_1d(dy, radius);
  const float r = 4 * stddev;
  const float alpha = -1.0f / (2 * stddev * stddev);
  const float bias = std::exp(alpha * r * r);
  return gaussian_1d(dx, alpha, bias, r) * gaussian_1d(dy, alpha, bias, r);
}

FilmTile::FilmTile(const FilmSettings& settings, int x0, int y0, int x1, int y1)
    : settings_(&settings) {
  validate_settings(settings);
  if (!(0 <= x0 && x0 < x1 && x1 <= settings.width && 0 <= y0 && y0 < y1 &&
        y1 <= settings.height))
    throw std::invalid_argument("film tile: bounds [" + std::to_string(x0) + ", " +
                                std::to_string(x1) + ") × [" + std::to_string(y0) + ", " +
                                std::to_string(y1) + ") are empty or outside the " +
                                std::to_string(settings.width) + "×" +
                                std::to_string(settings.height) + " image");
  core_x0_ = x0, core_y0_ = y0, core_x1_ = x1, core_y1_ = y1;
  const PixelFilter& f = settings.filter;
  support_radius_ = f.support_radius();
  single_pixel_box_ = f.type == FilterType::Box && f.radius == 0.5f;
  gaussian_ = f.type == FilterType::Gaussian;
  tent_ = f.type == FilterType::Tent;
  if (gaussian_) {
    gauss_alpha_ = -1.0f / (2 * f.stddev * f.stddev);
    gauss_bias_ = std::exp(gauss_alpha_ * support_radius_ * support_radius_);
  }
  // A sample inside pixel i reaches centres down to i - margin and up to i + margin.
  const int margin = int(std::ceil(support_radius_ - 0.5f));
  x0_ = std::max(0, x0 - margin);
  y0_ = std::max(0, y0 - margin);
  x1_ = std::min(settings.width, x1 + margin);
  y1_ = std::min(settings.height, y1 + margin);
  const size_t pixels = size_t(x1_ - x0_) * size_t(y1_ - y0_);
  xyzw_.assign(4 * pixels, 0.0);
  bins_ = settings.spectral_bins;
  if (bins_ > 0) {
    spectral_.assign(pixels * size_t(bins_), 0.0f);
    inv_bin_width_nm_ = float(bins_) / (kLambdaMaxNm - kLambdaMinNm);
  }
}

float FilmTile::filter_1d(float d) const {
  if (tent_) return tent_1d(d, support_radius_);
  if (!gaussian_)
    return (d > -support_radius_ && d <= support_radius_) ? 1.0f : 0.0f;
  return gaussian_1d(d, gauss_alpha_, gauss_bias_, support_radius_);
}

void FilmTile::splat_bins(size_t pixel, double weight, const int* bin, const float* value) {
  float* s = &spectral_[pixel * size_t(bins_)];
  for (int i = 0; i < kNumWavelengths; ++i)
    if (bin[i] >= 0) s[bin[i]] += float(weight) * value[i];
}

FilmTile::Footprint FilmTile::footprint(Vec2 film_pos, const SampledWavelengths& wavelengths) const {
  Footprint at;
  // Spectral bins. Each hero wavelength λ_i has marginal density pdf_i, so
  //   E[ 1{λ_i ∈ bin} L(λ_i) / pdf_i ] = ∫_bin L dλ   for every i,
  // and the mean over the N wavelengths, (1/N) Σ_i 1{λ_i ∈ bin} L_i / pdf_i, estimates the same
  // integral (after terminate_secondary the hero's pdf already carries the 1/N). Dividing by the
  // bin width turns the integral into the mean spectral radiance over the bin, in
  // W·m⁻²·sr⁻¹·nm⁻¹, which is what a spectral EXR channel at the bin centre should hold.
  if (bins_ > 0) {
    for (int i = 0; i < kNumWavelengths; ++i) {
      const float pdf = wavelengths.pdf(i);
      const float lambda = wavelengths.lambda_nm(i);
      at.bin[i] = pdf > 0.0f && lambda >= kLambdaMinNm && lambda <= kLambdaMaxNm
                      ? std::min(int((lambda - kLambdaMinNm) * inv_bin_width_nm_), bins_ - 1)
                      : -1;
    }
  }

  // The pixels the filter reaches, and their weights (the filter is separable). None when the
  // sample lies beyond every stored pixel centre.
  const float r = support_radius_;
  at.reaches = film_pos.x >= float(x0_) - r && film_pos.x <= float(x1_) + r && film_pos.y >= float(y0_) - r &&
               film_pos.y <= float(y1_) + r;  // false for NaN
  if (at.reaches && single_pixel_box_) {
    // The hot path: the pixel containing the sample, weight 1.
    at.ix0 = at.ix1 = int(std::floor(film_pos.x));
    at.iy0 = at.iy1 = int(std::floor(film_pos.y));
    at.reaches = at.ix0 >= x0_ && at.ix0 < x1_ && at.iy0 >= y0_ && at.iy0 < y1_;
    at.wx[0] = at.wy[0] = 1.0f;
  } else if (at.reaches) {
    // Pixel centres c = i + 0.5 with -r < c - pos <= r.
    at.ix0 = std::max(x0_, int(std::floor(film_pos.x - 0.5f - r)) + 1);
    at.ix1 = std::min(x1_ - 1, int(std::floor(film_pos.x - 0.5f + r)));
    at.iy0 = std::max(y0_, int(std::floor(film_pos.y - 0.5f - r)) + 1);
    at.iy1 = std::min(y1_ - 1, int(std::floor(film_pos.y - 0.5f + r)));
    at.reaches = at.ix0 <= at.ix1 && at.iy0 <= at.iy1;
    if (at.reaches) {
      for (int x = at.ix0; x <= at.ix1; ++x) at.wx[x - at.ix0] = filter_1d(float(x) + 0.5f - film_pos.x);
      for (int y = at.iy0; y <= at.iy1; ++y) at.wy[y - at.iy0] = filter_1d(float(y) + 0.5f - film_pos.y);
    }
  }
  return at;
}

bool FilmTile::sample_value(const SampledSpectrum& radiance, const cie::XyzFromSamples& to_xyz,
                            const SampledWavelengths& wavelengths, const Footprint& at, Vec3* xyz, float* value) {
  bool finite = radiance.is_finite();
  if (finite) {
    *xyz = to_xyz.xyz(radiance);
    finite = is_finite(*xyz);  // finite radiance over a tiny pdf can still overflow
  }
  if (finite && bins_ > 0)
    for (int i = 0; i < kNumWavelengths; ++i) {
      value[i] = at.bin[i] < 0 ? 0.0f : radiance[i] / wavelengths.pdf(i) * (inv_bin_width_nm_ / kNumWavelengths);
      finite &= std::isfinite(value[i]);
    }
  if (!finite) ++invalid_samples_;
  return finite;
}

void FilmTile::add_sample(Vec2 film_pos, const SampledSpectrum& radiance,
                          const SampledWavelengths& wavelengths) {
  const Footprint at = footprint(film_pos, wavelengths);
  Vec3 xyz;
  float value[kNumWavelengths] = {};
  if (!sample_value(radiance, cie::XyzFromSamples(wavelengths), wavelengths, at, &xyz, value) || !at.reaches)
    return;
  for_each_pixel(at, single_pixel_box_, [&](int x, int y, double weight) {
    const size_t pixel = pixel_index(x, y);
    double* p = &xyzw_[4 * pixel];
    p[0] += weight * xyz.x;
    p[1] += weight * xyz.y;
    p[2] += weight * xyz.z;
    p[3] += weight;
    if (bins_ > 0) splat_bins(pixel, weight, at.bin, value);
  });
}

Film::Film(const FilmSettings& settings) : settings_(settings) { validate_settings(settings_); }

FilmTile Film::make_tile(int x0, int y0, int x1, int y1) {
  FilmTile tile(settings_, x0, y0, x1, y1);
  tile.tile_index_ = next_tile_.fetch_add(1);
  return tile;
}

namespace {

// Adds a tile's sums (pixels [tx0, tx1) × [ty0, ty1)) into whole-image buffers.
void fold(int tx0, int ty0, int tx1, int ty1, int image_width, int bins,
          const std::vector<double>& tile_xyzw, const std::vector<float>& tile_spectral,
          std::vector<double>& xyzw, std::vector<float>* spectral) {
  const int tw = tx1 - tx0;
  for (int y = ty0; y < ty1; ++y) {
    for (int x = tx0; x < tx1; ++x) {
      const size_t src = size_t(y - ty0) * size_t(tw) + size_t(x - tx0);
      const size_t dst = size_t(y) * size_t(image_width) + size_t(x);
      for (int c = 0; c < 4; ++c) xyzw[4 * dst + c] += tile_xyzw[4 * src + c];
      if (spectral)
        for (int b = 0; b < bins; ++b)
          (*spectral)[dst * size_t(bins) + b] += tile_spectral[src * size_t(bins) + b];
    }
  }
}

}  // namespace

void Film::merge(FilmTile&& tile) {
  if (tile.settings_ != &settings_ || tile.tile_index_ < 0 ||
      tile.tile_index_ >= next_tile_.load())
    throw std::invalid_argument("Film::merge: the tile was not made by this film's make_tile");
  const int index = tile.tile_index_;
  auto owned = std::make_unique<FilmTile>(std::move(tile));
  tile.tile_index_ = -1;  // a moved-from tile cannot be merged again

  std::lock_guard<std::mutex> lock(mutex_);
  if (size_t(index) < merged_.size() && merged_[index])
    throw std::invalid_argument("Film::merge: tile " + std::to_string(index) +
                                " was merged twice");
  if (merged_.size() <= size_t(index)) merged_.resize(size_t(index) + 1, false);
  merged_[index] = true;
  invalid_samples_ += owned->invalid_samples_;
  tiles_.push_back(std::move(owned));
}

void Film::fold_tiles(Sums& sums, int bins) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<const FilmTile*> order;
  order.reserve(tiles_.size());
  for (const auto& t : tiles_) order.push_back(t.get());
  auto key = [](const FilmTile* t) {
    return std::make_tuple(t->core_y0_, t->core_x0_, t->core_y1_, t->core_x1_, t->tile_index_);
  };
  std::sort(order.begin(), order.end(),
            [&](const FilmTile* a, const FilmTile* b) { return key(a) < key(b); });
  for (const FilmTile* t : order)
    fold(t->x0_, t->y0_, t->x1_, t->y1_, settings_.width, bins, t->xyzw_, t->spectral_, sums.xyzw,
         bins > 0 ? &sums.spectral : nullptr);
}

Film::Sums Film::reduce(bool with_spectral) const {
  Sums sums;
  const size_t pixels = size_t(settings_.width) * size_t(settings_.height);
  sums.xyzw.assign(4 * pixels, 0.0);
  const int bins = with_spectral ? settings_.spectral_bins : 0;
  if (bins > 0) sums.spectral.assign(pixels * size_t(bins), 0.0f);
  fold_tiles(sums, bins);
  if (shared_) shared_->fold_tiles(sums, bins);
  return sums;
}

void Film::add_shared(const Film& shared) {
  if (shared.settings_.width != settings_.width || shared.settings_.height != settings_.height ||
      shared.settings_.spectral_bins != settings_.spectral_bins)
    throw std::invalid_argument("Film::add_shared: the films differ in size or spectral bins");
  shared_ = &shared;
}

RgbImage develop_xyz(int width, int height, const std::function<std::optional<Vec3>(size_t pixel)>& xyz_of) {
  RgbImage image;
  image.width = width;
  image.height = height;
  const size_t pixels = size_t(width) * size_t(height);
  image.pixels.assign(3 * pixels, 0.0f);
  for (size_t i = 0; i < pixels; ++i) {
    const std::optional<Vec3> xyz = xyz_of(i);
    if (!xyz) continue;
    const Vec3 rgb = cie::xyz_to_linear_srgb(*xyz);
    image.pixels[3 * i + 0] = rgb.x;
    image.pixels[3 * i + 1] = rgb.y;
    image.pixels[3 * i + 2] = rgb.z;
  }
  return image;
}

RgbImage Film::develop() const {
  const Sums sums = reduce(false);
  return develop_xyz(settings_.width, settings_.height, [&](size_t i) -> std::optional<Vec3> {
    const double* p = &sums.xyzw[4 * i];
    if (!(p[3] > 0.0)) return std::nullopt;  // no sample reached this pixel
    return Vec3(float(p[0] / p[3]), float(p[1] / p[3]), float(p[2] / p[3]));
  });
}

std::vector<float> Film::develop_spectral() const {
  const int bins = settings_.spectral_bins;
  if (bins == 0) return {};
  Sums sums = reduce(true);
  const size_t pixels = size_t(settings_.width) * size_t(settings_.height);
  for (size_t i = 0; i < pixels; ++i) {
    const double weight = sums.xyzw[4 * i + 3];
    float* s = &sums.spectral[i * size_t(bins)];
    for (int b = 0; b < bins; ++b) s[b] = weight > 0.0 ? float(double(s[b]) / weight) : 0.0f;
  }
  return std::move(sums.spectral);
}

int64_t Film::invalid_samples() const {
  int64_t n = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    n = invalid_samples_;
  }
  return shared_ ? n + shared_->invalid_samples() : n;
}

}  // namespace spectra
