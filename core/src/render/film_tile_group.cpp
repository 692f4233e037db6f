#include "spectra/render/film_tile_group.h"

#include <stdexcept>
#include <utility>

namespace spectra {

FilmTileGroup::FilmTileGroup(std::vector<FilmTile> tiles) : tiles_(std::move(tiles)) {
  if (tiles_.empty()) throw std::invalid_argument("FilmTileGroup: no tiles");
  const FilmTile& first = tiles_[0];
  for (const FilmTile& t : tiles_) {
    const bool same = t.settings_->width == first.settings_->width &&
                      t.settings_->height == first.settings_->height && t.bins_ == first.bins_ &&
                      t.settings_->filter.type == first.settings_->filter.type &&
                      t.support_radius_ == first.support_radius_ && t.x0_ == first.x0_ && t.y0_ == first.y0_ &&
                      t.x1_ == first.x1_ && t.y1_ == first.y1_;
    if (!same) throw std::invalid_argument("FilmTileGroup: the tiles differ in bounds or settings");
  }
  xyzw_.assign(first.xyzw_.size() * tiles_.size(), 0.0);
  sample_.resize(4 * tiles_.size());
}

void FilmTileGroup::add_sample(Vec2 film_pos, const SampledSpectrum* radiance,
                               const SampledWavelengths& wavelengths) {
  FilmTile& first = tiles_[0];
  const FilmTile::Footprint at = first.footprint(film_pos, wavelengths);
  const cie::XyzFromSamples to_xyz(wavelengths);
  const size_t n = tiles_.size();
  // Spectral values per tile are only needed with bins, which a sweep rarely asks for: they go
  // straight to each tile.
  thread_local std::vector<float> values;
  if (first.bins_ > 0) values.assign(n * kNumWavelengths, 0.0f);
  float no_bins[kNumWavelengths] = {};
  // The sample's X, Y, Z and weight factor per point, zero for a point whose sample is invalid:
  // adding 0 leaves its sums as they are, bit for bit, and keeps the loop below branch-free.
  double* x = &sample_[0];
  double* y = x + n;
  double* z = y + n;
  double* one = z + n;
  for (size_t k = 0; k < n; ++k) {
    Vec3 xyz;
    const bool valid = tiles_[k].sample_value(radiance[k], to_xyz, wavelengths, at, &xyz,
                                              first.bins_ > 0 ? &values[k * kNumWavelengths] : no_bins);
    x[k] = valid ? double(xyz.x) : 0.0;
    y[k] = valid ? double(xyz.y) : 0.0;
    z[k] = valid ? double(xyz.z) : 0.0;
    one[k] = valid ? 1.0 : 0.0;
  }
  if (!at.reaches) return;
  FilmTile::for_each_pixel(at, first.single_pixel_box_, [&](int px, int py, double weight) {
    const size_t pixel = first.pixel_index(px, py);
    double* sums = &xyzw_[4 * n * pixel];  // X[n], Y[n], Z[n], W[n]
    for (size_t c = 0; c < 4 * n; ++c) sums[c] += weight * sample_[c];
    if (first.bins_ > 0)
      for (size_t k = 0; k < n; ++k)
        if (one[k] != 0.0) tiles_[k].splat_bins(pixel, weight, at.bin, &values[k * kNumWavelengths]);
  });
}

std::vector<FilmTile> FilmTileGroup::release() && {
  const size_t n = tiles_.size();
  const size_t pixels = tiles_[0].xyzw_.size() / 4;
  for (size_t pixel = 0; pixel < pixels; ++pixel)
    for (size_t k = 0; k < n; ++k)
      for (size_t c = 0; c < 4; ++c) tiles_[k].xyzw_[4 * pixel + c] += xyzw_[4 * n * pixel + c * n + k];
  return std::move(tiles_);
}

}  // namespace spectra
