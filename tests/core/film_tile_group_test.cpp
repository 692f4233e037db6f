// FilmTileGroup: each point's tile must hold exactly what FilmTile::add_sample of that point's
// radiances gives a tile of its own (the group only reorders where the sums are kept), for every
// filter, with spectral bins, with samples near and beyond the tile's edges, and with NaN and Inf
// radiances that must be dropped and counted per point.
#include "spectra/render/film_tile_group.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace spectra {
namespace {

FilmSettings settings_with(PixelFilter filter, int bins) {
  FilmSettings s;
  s.width = 24;
  s.height = 16;
  s.filter = filter;
  s.spectral_bins = bins;
  return s;
}

// Developed images and spectra as bytes, so that the comparison is bit for bit.
std::string bytes_of(const Film& film) {
  const RgbImage image = film.develop();
  std::string out(reinterpret_cast<const char*>(image.pixels.data()), image.pixels.size() * sizeof(float));
  const std::vector<float> spectral = film.develop_spectral();
  out.append(reinterpret_cast<const char*>(spectral.data()), spectral.size() * sizeof(float));
  return out;
}

void check_group_matches_separate_tiles(const PixelFilter& filter, int bins) {
  constexpr int kPoints = 5;
  const FilmSettings settings = settings_with(filter, bins);
  std::deque<Film> grouped, separate;
  for (int k = 0; k < kPoints; ++k) grouped.emplace_back(settings), separate.emplace_back(settings);

  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  // Two tiles side by side, so that the margins overlap and the reduction order matters.
  for (int tx : {0, 12}) {
    std::vector<FilmTile> tiles, own;
    for (int k = 0; k < kPoints; ++k) {
      tiles.push_back(grouped[size_t(k)].make_tile(tx, 0, tx + 12, 16));
      own.push_back(separate[size_t(k)].make_tile(tx, 0, tx + 12, 16));
    }
    FilmTileGroup group(std::move(tiles));
    for (int s = 0; s < 3000; ++s) {
      // Positions over the tile and a little beyond it, where only the filter's margin reaches.
      const Vec2 pos(float(tx) - 3 + 18 * u(rng), -3 + 22 * u(rng));
      const SampledWavelengths w = SampledWavelengths::sample(u(rng));
      SampledSpectrum L[kPoints];
      for (int k = 0; k < kPoints; ++k)
        for (int i = 0; i < kNumWavelengths; ++i) L[k][i] = u(rng) * float(k + 1);
      if (s % 97 == 3) L[1][2] = nan;  // one point's bad sample must not touch the others
      if (s % 89 == 5) L[3][0] = inf;
      group.add_sample(pos, L, w);
      for (int k = 0; k < kPoints; ++k) own[size_t(k)].add_sample(pos, L[k], w);
    }
    std::vector<FilmTile> released = std::move(group).release();
    for (int k = 0; k < kPoints; ++k) {
      grouped[size_t(k)].merge(std::move(released[size_t(k)]));
      separate[size_t(k)].merge(std::move(own[size_t(k)]));
    }
  }
  for (int k = 0; k < kPoints; ++k) {
    EXPECT_EQ(grouped[size_t(k)].invalid_samples(), separate[size_t(k)].invalid_samples()) << "point " << k;
    EXPECT_TRUE(bytes_of(grouped[size_t(k)]) == bytes_of(separate[size_t(k)])) << "point " << k;
  }
  // The bad samples were counted where they were: points 1 and 3 only.
  EXPECT_GT(grouped[1].invalid_samples(), 0);
  EXPECT_GT(grouped[3].invalid_samples(), 0);
  EXPECT_EQ(grouped[0].invalid_samples(), 0);
}

TEST(FilmTileGroup, EachTileGetsWhatItsOwnAddSampleGives) {
  check_group_matches_separate_tiles(PixelFilter::box(), 0);
  check_group_matches_separate_tiles(PixelFilter::box(1.5f), 0);
  check_group_matches_separate_tiles(PixelFilter::tent(), 0);
  check_group_matches_separate_tiles(PixelFilter::gaussian(), 12);
}

TEST(FilmTileGroup, RefusesTilesOfDifferentBounds) {
  Film film(settings_with(PixelFilter::box(), 0));
  std::vector<FilmTile> tiles;
  tiles.push_back(film.make_tile(0, 0, 8, 8));
  tiles.push_back(film.make_tile(8, 0, 16, 8));
  EXPECT_THROW(FilmTileGroup(std::move(tiles)), std::invalid_argument);
  EXPECT_THROW(FilmTileGroup(std::vector<FilmTile>{}), std::invalid_argument);
}

}  // namespace
}  // namespace spectra
