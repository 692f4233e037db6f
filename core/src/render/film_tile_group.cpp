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
  xyz_.resize(tiles_.size());
  valid_.resize(tiles_.size());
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
  for (size_t k = 0; k < n; ++k)
    valid_[k] = tiles_[k].sample_value(radiance[k], to_xyz, wavelengths, at, &xyz_[k],
                                       first.bins_ > 0 ? &values[k * kNumWavelengths] : no_bins);
  if (!at.reaches) return;
  FilmTile::for_each_pixel(at, first.single_pixel_box_, [&](int x, int y, double weight) {
    const size_t pixel = first.pixel_index(x, y);
    double* p = &xyzw_[4 * n * pixel];
    for (size_t k = 0; k < n; ++k, p += 4) {
      if (!valid_[k]) continue;
      p[0] += weight * xyz_[k].x;
      p[1] += weight * xyz_[k].y;
      p[2] += weight * xyz_[k].z;
      p[3] += weight;
      if (first.bins_ > 0) tiles_[k].splat_bins(pixel, weight, at.bin, &values[k * kNumWavelengths]);
    }
  });
}

std::vector<FilmTile> FilmTileGroup::release() && {
  const size_t n = tiles_.size();
  const size_t pixels = tiles_[0].xyzw_.size() / 4;
  for (size_t pixel = 0; pixel < pixels; ++pixel)
    for (size_t k = 0; k < n; ++k)
      for (int c = 0; c < 4; ++c) tiles_[k].xyzw_[4 * pixel + c] += xyzw_[4 * (n * pixel + k) + c];
  return std::move(tiles_);
}

}  // namespace spectra
