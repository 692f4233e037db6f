#pragma once
// The tiles of one image region for every point of a one-pass sweep: each sample carries one
// radiance per point, and all of them land on the same pixels with the same filter weights.
// The group keeps the points' sums of a pixel side by side (pixel-major, then channel, then
// point), so one sample's splat is one vector loop over a contiguous block instead of a block in
// each point's tile, and hands
// each tile its sums at release(). Each tile then holds what FilmTile::add_sample of its own
// radiances would have given it.
#include <vector>

#include "spectra/render/film.h"

namespace spectra {

class FilmTileGroup {
 public:
  // `tiles`: at least one, all with the same bounds and settings and no samples yet (their sums
  // are added to the group's at release). std::invalid_argument otherwise.
  explicit FilmTileGroup(std::vector<FilmTile> tiles);
  int count() const { return int(tiles_.size()); }
  // radiance[k] goes to tile k.
  void add_sample(Vec2 film_pos, const SampledSpectrum* radiance, const SampledWavelengths& wavelengths);
  // The tiles with the group's sums, ready for Film::merge.
  std::vector<FilmTile> release() &&;

 private:
  std::vector<FilmTile> tiles_;
  std::vector<double> xyzw_;    // per stored pixel: X, Y and Z of every tile, then the weights
  std::vector<double> sample_;  // the current sample's, in the same layout; scratch
};

}  // namespace spectra
