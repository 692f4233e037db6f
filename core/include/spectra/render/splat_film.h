#pragma once
// SplatFilm: the image of light paths that end on the camera wherever they land (the particle
// tracer's), where Film (film.h) keeps per-pixel weighted means of camera samples. A splat of
// value V at film position x adds V·h(c − x) / ∫h to the pixel of centre c, h being the film's
// pixel filter, so that each splat keeps its energy whatever the filter; develop() multiplies the
// sums by `scale` (for a particle tracer, pixels / light paths). XYZ sums are in double (the
// spectral bins in float, as Film's), in the order the splats are added: a renderer that adds them in an order fixed by its paths (not by its
// threads) gets the same image for any thread count.
//
// Splats whose value is NaN or infinite never reach a pixel: they are dropped and counted.
#include <cstdint>
#include <vector>

#include "spectra/color/sampled_spectrum.h"
#include "spectra/color/sampled_wavelengths.h"
#include "spectra/render/film.h"
#include "spectra/render/image.h"

namespace spectra {

// One light path's contribution at one film position: `value` at the path's hero wavelengths,
// to be estimated over them as Film's samples are (mean of value·cmf/pdf).
struct Splat {
  Vec2 film_pos;
  SampledSpectrum value;
  SampledWavelengths w;
};

// A splat with its colour computed (SplatFilm::prepare), ready to be added: rendering threads
// prepare their splats, and only the additions run in order.
struct PreparedSplat {
  Vec2 film_pos;
  Vec3 xyz;
  float value[kNumWavelengths];  // per spectral bin, see film.cpp
  int16_t bin[kNumWavelengths];  // −1: none
  bool valid;                    // false: NaN or infinite somewhere; counted, never added
};

class SplatFilm {
 public:
  // Throws std::invalid_argument for settings that Film refuses.
  explicit SplatFilm(const FilmSettings& settings);
  const FilmSettings& settings() const { return settings_; }

  PreparedSplat prepare(const Splat& splat) const;  // thread-safe
  void add(const PreparedSplat& splat);             // not thread-safe
  void add(const Splat& splat) { add(prepare(splat)); }
  int64_t invalid_samples() const { return invalid_samples_; }

  // Linear sRGB (Rec. 709, D65 white) of the sums times `scale`.
  RgbImage develop(double scale) const;
  // Spectral radiance per bin (Film::develop_spectral's layout) times `scale`; empty without bins.
  std::vector<float> develop_spectral(double scale) const;

 private:
  void add_to_pixel(int x, int y, double weight, const PreparedSplat& s);

  FilmSettings settings_;
  double inv_filter_integral_;  // 1 / ∫h over the plane, pixels⁻²
  std::vector<double> xyz_;     // 3 per pixel
  std::vector<float> spectral_;  // float, as Film's, to bound memory (up to 470 bins a pixel)
  int64_t invalid_samples_ = 0;
};

// ∫ h(dx, dy) over the plane, in pixels², of a filter as PixelFilter::eval defines it.
double filter_integral(const PixelFilter& filter);

}  // namespace spectra
