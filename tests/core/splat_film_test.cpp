// SplatFilm (splat_film.h): each splat keeps its energy whatever the pixel filter (the sum of its
// pixels is its value, to float precision, away from the image's edges), lands in the pixel that
// contains it with the box filter, and NaN or infinite splats are counted and never reach a pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "spectra/color/cie.h"
#include "spectra/render/splat_film.h"

namespace spectra {
namespace {

FilmSettings settings_with(PixelFilter filter) {
  FilmSettings s;
  s.width = 32;
  s.height = 24;
  s.filter = filter;
  return s;
}

Splat unit_splat(Vec2 pos) { return {pos, SampledSpectrum(1.0f), SampledWavelengths::sample(0.3f)}; }

double image_luminance_sum(const RgbImage& image) {
  double sum = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) sum += cie::linear_srgb_to_xyz(image.at(x, y)).y;
  return sum;
}

TEST(SplatFilm, EverySplatKeepsItsEnergyWhateverTheFilter) {
  const Splat s = unit_splat(Vec2(15.3f, 11.8f));
  const double expected = cie::xyz_from_samples(s.value, s.w).y;
  for (const PixelFilter& f : {PixelFilter::box(), PixelFilter::box(1.5f), PixelFilter::tent(), PixelFilter::tent(2.5f),
                               PixelFilter::gaussian(), PixelFilter::gaussian(1.0f)}) {
    SplatFilm film(settings_with(f));
    film.add(s);
    // The filter's pixels sample it at the grid, not everywhere: a gaussian of σ = 0.5 px is the
    // least well sampled (its integral over the grid differs from the continuous one by ~1e-3).
    EXPECT_NEAR(image_luminance_sum(film.develop(1.0)), expected, 2e-3 * expected) << int(f.type) << " " << f.radius;
  }
}

TEST(SplatFilm, BoxSplatLandsInItsPixelScaled) {
  SplatFilm film(settings_with(PixelFilter::box()));
  const Splat s = unit_splat(Vec2(7.99f, 3.01f));
  film.add(s);
  const RgbImage image = film.develop(2.0);
  const double y = cie::linear_srgb_to_xyz(image.at(7, 3)).y;
  EXPECT_NEAR(y, 2.0 * cie::xyz_from_samples(s.value, s.w).y, 1e-5);
  EXPECT_NEAR(image_luminance_sum(image), y, 1e-6);
}

TEST(SplatFilm, SpectralBinsHoldEachWavelengthsValueOverItsPdfAndTheBinWidth) {
  FilmSettings settings = settings_with(PixelFilter::box());
  settings.spectral_bins = 47;  // 10 nm bins
  SplatFilm film(settings);
  const Splat s = unit_splat(Vec2(4.5f, 2.5f));
  film.add(s);
  const std::vector<float> bins = film.develop_spectral(1.0);
  ASSERT_EQ(bins.size(), size_t(32 * 24 * 47));
  const float* pixel = &bins[(2 * 32 + 4) * 47];
  std::vector<double> expected(47, 0.0);
  for (int i = 0; i < kNumWavelengths; ++i)
    expected[int((s.w.lambda_nm(i) - 360.0f) / 10.0f)] += 1.0 / s.w.pdf(i) / 10.0 / kNumWavelengths;
  for (int b = 0; b < 47; ++b) EXPECT_NEAR(pixel[b], expected[b], 1e-6 * (1 + expected[b])) << b;
}

TEST(SplatFilm, NotFiniteSplatsAreCountedAndDropped) {
  SplatFilm film(settings_with(PixelFilter::tent()));
  Splat nan = unit_splat(Vec2(5, 5)), inf = unit_splat(Vec2(6, 6));
  nan.value[1] = std::numeric_limits<float>::quiet_NaN();
  inf.value[0] = std::numeric_limits<float>::infinity();
  film.add(nan);
  film.add(inf);
  EXPECT_EQ(film.invalid_samples(), 2);
  EXPECT_EQ(image_luminance_sum(film.develop(1.0)), 0.0);
}

TEST(SplatFilm, OutsideTheImageReachesNothing) {
  SplatFilm film(settings_with(PixelFilter::box()));
  film.add(unit_splat(Vec2(-0.5f, 3)));
  film.add(unit_splat(Vec2(32.0f, 3)));
  EXPECT_EQ(image_luminance_sum(film.develop(1.0)), 0.0);
  EXPECT_EQ(film.invalid_samples(), 0);
}

TEST(SplatFilm, RefusesWhatFilmRefuses) {
  FilmSettings bad;
  bad.width = 0;
  EXPECT_THROW(SplatFilm{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace spectra
