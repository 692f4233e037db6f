#pragma once
// Film: accumulates CIE XYZ per pixel from hero-wavelength radiance samples through a
// reconstruction filter, and optionally spectral radiance in N bins. Rendering threads each fill
// their own FilmTile; make_tile() and merge() may be called from any thread in any order and the
// developed image is bit-identical whatever that order: tiles are reduced in the order of their
// bounds, not of their arrival, which keeps images independent of the thread count.
//
// Samples whose radiance is NaN or infinite never reach a pixel: they are dropped and counted.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "spectra/color/cie.h"
#include "spectra/render/image.h"
#include "spectra/color/sampled_spectrum.h"
#include "spectra/color/sampled_wavelengths.h"
#include "spectra/math/vector.h"

namespace spectra {

enum class FilterType { Box, Tent, Gaussian };

// Reconstruction filter, following Mitsuba 3's `box`, `tent` and `gaussian` rfilters:
//   box:      1 for -radius < dx,dy <= radius (radius in [0.5, 16] pixels, default 0.5).
//   tent:     f(x) f(y) with f(x) = max(0, 1 - |x|/radius) (radius in [0.5, 16], default 1).
//   gaussian: f(x) f(y) with f(x) = max(0, exp(-x²/(2σ²)) - exp(-r²/(2σ²))), r = 4σ; the
//             `radius` field is ignored and the support is always 4·stddev (σ in (0, 4] px).
// dx, dy are the offset from the sample to the pixel centre, in pixels.
struct PixelFilter {
  FilterType type = FilterType::Box;
  float radius = 0.5f;   // pixels; box: 0.5 (Mitsuba's default)
  float stddev = 0.5f;   // gaussian only (Mitsuba's default 0.5, radius 4·stddev)
  float eval(float dx, float dy) const;

  static PixelFilter box(float radius = 0.5f) { return {FilterType::Box, radius, 0.5f}; }
  static PixelFilter tent(float radius = 1.0f) { return {FilterType::Tent, radius, 0.5f}; }
  static PixelFilter gaussian(float stddev = 0.5f) {
    return {FilterType::Gaussian, 4 * stddev, stddev};
  }
  // Pixels whose centre is within this distance of a sample receive it.
  float support_radius() const { return type == FilterType::Gaussian ? 4 * stddev : radius; }
};

// Limits enforced by Film and FilmTile (std::invalid_argument otherwise).
constexpr int kMaxFilmSide = 16384;             // pixels per side
constexpr int64_t kMaxFilmPixels = 1ll << 28;   // width·height
constexpr int kMaxSpectralBins = 470;           // 1 nm bins over [360, 830] nm
constexpr int kMaxFilterRadiusPx = 16;          // keeps a sample's footprint bounded

struct FilmSettings {
  int width = 768, height = 576;
  PixelFilter filter;
  int spectral_bins = 0;  // 0: no spectral output; else equal bins over [360, 830] nm
};

class FilmTile {
 public:
  // Pixels [x0, x1) × [y0, y1) of the image; the tile stores a margin of the filter radius
  // (ceil(radius - 0.5) pixels, clipped to the image). `settings` must outlive the tile.
  // Throws std::invalid_argument for invalid settings or bounds outside the image.
  FilmTile(const FilmSettings& settings, int x0, int y0, int x1, int y1);
  // film_pos in continuous pixel coordinates (pixel (i,j) spans [i,i+1)×[j,j+1)).
  void add_sample(Vec2 film_pos, const SampledSpectrum& radiance,
                  const SampledWavelengths& wavelengths);
  int64_t invalid_samples() const { return invalid_samples_; }

 private:
  friend class Film;
  friend class FilmTileGroup;
  const FilmSettings* settings_;
  int x0_, y0_, x1_, y1_;  // pixel bounds including the margin
  int core_x0_, core_y0_, core_x1_, core_y1_;  // the bounds asked for, without the margin
  int tile_index_ = -1;    // assigned by the film in make_tile
  // Sums in double (as pbrt-v4's RGBFilm does) so that thousands of samples per pixel add up
  // without float round-off; the spectral bins stay float to bound memory.
  std::vector<double> xyzw_;      // X, Y, Z, weight per pixel
  std::vector<float> spectral_;   // bins per pixel (weighted radiance)
  int64_t invalid_samples_ = 0;
  // Cached from the settings for the per-sample path.
  float support_radius_ = 0.5f;
  bool single_pixel_box_ = true;   // box of radius 0.5: a sample reaches exactly one pixel
  bool gaussian_ = false;
  bool tent_ = false;
  float gauss_alpha_ = 0, gauss_bias_ = 0;
  int bins_ = 0;
  float inv_bin_width_nm_ = 0;

  float filter_1d(float d) const;

  // Where a sample lands, which depends only on its position, its wavelengths and the tile's
  // bounds and settings: its spectral bins (-1: none) and the pixels its filter reaches, with
  // one separable weight per column and row.
  struct Footprint {
    int bin[kNumWavelengths] = {-1, -1, -1, -1};
    bool reaches = false;  // false also for a NaN position
    int ix0 = 0, ix1 = -1, iy0 = 0, iy1 = -1;
    float wx[2 * kMaxFilterRadiusPx + 2] = {}, wy[2 * kMaxFilterRadiusPx + 2] = {};
  };
  Footprint footprint(Vec2 film_pos, const SampledWavelengths& wavelengths) const;
  // The sample's XYZ and, with spectral bins, its value per hero wavelength (`value`, zero
  // outside the bins). False, counted as invalid, when anything is not finite: one bad path must
  // not poison a pixel, so the whole sample is dropped, weight included.
  bool sample_value(const SampledSpectrum& radiance, const cie::XyzFromSamples& to_xyz,
                    const SampledWavelengths& wavelengths, const Footprint& at, Vec3* xyz, float* value);
  // Calls splat(px, py, weight) for every pixel the footprint reaches.
  template <class Splat>
  static void for_each_pixel(const Footprint& at, bool single_pixel, Splat&& splat) {
    if (single_pixel) return splat(at.ix0, at.iy0, 1.0);
    for (int y = at.iy0; y <= at.iy1; ++y) {
      if (at.wy[y - at.iy0] == 0.0f) continue;
      for (int x = at.ix0; x <= at.ix1; ++x) {
        const float w = at.wx[x - at.ix0] * at.wy[y - at.iy0];
        if (w != 0.0f) splat(x, y, double(w));
      }
    }
  }
  size_t pixel_index(int px, int py) const { return size_t(py - y0_) * size_t(x1_ - x0_) + size_t(px - x0_); }
  void splat_bins(size_t pixel, double weight, const int* bin, const float* value);
};

class Film {
 public:
  explicit Film(const FilmSettings& settings);
  const FilmSettings& settings() const { return settings_; }

  // Thread-safe. Tiles are numbered in the order they are made. develop() sums tiles in the
  // order of their bounds (top-left corner row-major, then bottom-right), and only tiles with
  // identical bounds fall back to that number, so a renderer whose tiles partition the image is
  // deterministic however its threads interleave make_tile and merge.
  FilmTile make_tile(int x0, int y0, int x1, int y1);
  // Thread-safe. Throws std::invalid_argument for a tile not made by this film's make_tile or
  // merged twice.
  void merge(FilmTile&& tile);

  // From now on develop(), develop_spectral() and invalid_samples() include what `shared` (same
  // size and bins; it must outlive this film) received: the samples that every film of a
  // one-pass sweep shares, splatted once. Throws std::invalid_argument for a film of another size.
  void add_shared(const Film& shared);

  // Linear sRGB (Rec. 709, D65 white) of the weighted XYZ mean per pixel.
  RgbImage develop() const;
  // Spectral radiance per bin: the mean over each bin of the radiance spectrum (per nm), as the
  // weighted mean of the pixel's samples. Row-major, `spectral_bins` floats per pixel, bin b
  // spanning 360 + [b, b+1)·470/bins nm. Empty when disabled.
  std::vector<float> develop_spectral() const;
  int64_t invalid_samples() const;

 private:
  FilmSettings settings_;
  std::atomic<int> next_tile_{0};
  mutable std::mutex mutex_;
  // Merged tiles are kept, not summed on arrival: with overlapping filter margins a pixel gets
  // contributions from up to four tiles, and floating-point addition is not associative, so the
  // sum is only reproducible if it is formed in a fixed order. Their storage is about the
  // image's (plus the margins), the same as one whole-image accumulator.
  std::vector<std::unique_ptr<FilmTile>> tiles_;  // in arrival order
  std::vector<bool> merged_;                      // by tile number
  int64_t invalid_samples_ = 0;

  struct Sums {
    std::vector<double> xyzw;
    std::vector<float> spectral;
  };
  Sums reduce(bool with_spectral) const;  // all merged tiles, in the order of their bounds, then shared_'s
  void fold_tiles(Sums& sums, int bins) const;
  const Film* shared_ = nullptr;
};

// The image whose pixel i has the CIE XYZ xyz_of(i), in linear sRGB (Rec. 709, D65 white); a
// pixel for which xyz_of gives nothing stays black.
RgbImage develop_xyz(int width, int height, const std::function<std::optional<Vec3>(size_t pixel)>& xyz_of);

// Spectral EXR in the layout of Fichet et al. 2021 ("An OpenEXR Layout for Spectral Images"):
// channels "S0.<λ>nm" with a comma as the decimal point (e.g. "S0.512,5nm"), attributes
// `spectralLayoutVersion` = "1.0" and `emissiveUnits` = "W.m^-2.sr^-1", plus R,G,B.
// Bins are equal over [360, 830] nm and named by their centre, written as the authors'
// reference implementation does (std::to_string, six decimals): "S0.365,000000nm".
// `spectral` is the output of Film::develop_spectral. Throws std::invalid_argument for
// inconsistent sizes or attribute names that clash with the layout, std::runtime_error naming
// the path when the file cannot be written.
std::string spectral_channel_name(double wavelength_nm);
void write_spectral_exr(const std::string& path, const RgbImage& rgb,
                        const std::vector<float>& spectral, int bins,
                        const std::map<std::string, std::string>& attributes = {});

}  // namespace spectra
