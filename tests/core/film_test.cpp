// Film: colorimetry against published CIE/sRGB values, filter normalisation against closed
// forms, NaN handling, and determinism of the tile reduction.
#include "spectra/render/film.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <thread>

#include "spectra/color/cie.h"
#include "spectra/color/embedded_data.h"

namespace spectra {
namespace {

FilmSettings settings_of(int width, int height, PixelFilter filter = PixelFilter::box(),
                         int bins = 0) {
  FilmSettings s;
  s.width = width;
  s.height = height;
  s.filter = filter;
  s.spectral_bins = bins;
  return s;
}

SampledSpectrum spectrum_at(const SampledWavelengths& wl, float (*f)(float)) {
  SampledSpectrum s;
  for (int i = 0; i < kNumWavelengths; ++i) s[i] = f(wl.lambda_nm(i));
  return s;
}

// (a) A perfect white reflector under D65 is the sRGB white (1, 1, 1): sRGB's white point is
// D65 at unit luminance. Wavelengths are stratified in u, so the Monte Carlo error is far below
// the 2e-4 bound (the integrand is piecewise smooth in u); what remains (~2e-5) is the
// difference between the tabulated D65 and the rounded white point behind the sRGB matrix.
TEST(FilmColorimetry, WhiteUnderD65DevelopsToSrgbWhite) {
  for (WavelengthSampling mode : {WavelengthSampling::Visible, WavelengthSampling::Uniform}) {
    Film film(settings_of(1, 1));
    FilmTile tile = film.make_tile(0, 0, 1, 1);
    const int n = 1 << 17;
    for (int k = 0; k < n; ++k) {
      const SampledWavelengths wl = SampledWavelengths::sample((k + 0.5f) / n, mode);
      tile.add_sample({0.5f, 0.5f}, spectrum_at(wl, cie::d65_normalized), wl);
    }
    film.merge(std::move(tile));
    const Vec3 rgb = film.develop().at(0, 0);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[c], 1.0f, 2e-4f) << "channel " << c;
    // Rec. 709 luminance: the spectrum was normalised to Y = 1.
    EXPECT_NEAR(0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z, 1.0f, 1e-4f);
  }
}

// (b) The observer table itself, integrated independently of cie.cpp.
TEST(FilmColorimetry, ColourMatchingFunctionIntegrals) {
  const CsvTable cmf = embedded_table("cie1931_2deg_xyz_1nm.csv");
  ASSERT_EQ(cmf.rows.size(), 471u);  // 360..830 nm inclusive
  double X = 0, Y = 0, Z = 0;
  for (const auto& row : cmf.rows) X += row[1], Y += row[2], Z += row[3];  // 1 nm steps
  // CIE 015:2018: Σȳ(λ)Δλ over the 1 nm table is 106.856895.
  EXPECT_NEAR(Y, 106.856895, 1e-4);
  EXPECT_NEAR(cie::y_integral(), 106.856895, 1e-4);
  // The CMFs are normalised to equal energy: illuminant E has chromaticity (1/3, 1/3).
  EXPECT_NEAR(X / (X + Y + Z), 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(Y / (X + Y + Z), 1.0 / 3.0, 1e-3);
  EXPECT_NEAR(X / Y, 1.0, 1e-3);
  EXPECT_NEAR(Z / Y, 1.0, 1e-3);
}

TEST(FilmColorimetry, SrgbMatrixMapsD65WhiteToOne) {
  // IEC 61966-2-1: D65 white XYZ = (0.95047, 1, 1.08883) is RGB (1, 1, 1).
  const Vec3 rgb = cie::xyz_to_linear_srgb({0.95047f, 1.0f, 1.08883f});
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[c], 1.0f, 1e-4f);
  const Vec3 xyz = cie::linear_srgb_to_xyz({1, 1, 1});
  EXPECT_NEAR(xyz.x, 0.95047f, 1e-4f);
  EXPECT_NEAR(xyz.y, 1.0f, 1e-4f);
  EXPECT_NEAR(xyz.z, 1.08883f, 1e-4f);
}

// Spectral bins hold the mean spectral radiance over each bin. With stratified u a bin's
// estimate is off by about one stratum's worth of hits; the rarest bin (825 nm under the
// visible pdf) still gets ~5000 hits from 2^18 paths, hence the 1e-3 relative bound.
TEST(FilmSpectral, FlatSpectrumGivesFlatBins) {
  const int bins = 47;
  for (WavelengthSampling mode : {WavelengthSampling::Visible, WavelengthSampling::Uniform}) {
    Film film(settings_of(1, 1, PixelFilter::box(), bins));
    FilmTile tile = film.make_tile(0, 0, 1, 1);
    const int n = 1 << 18;
    for (int k = 0; k < n; ++k) {
      const SampledWavelengths wl = SampledWavelengths::sample((k + 0.5f) / n, mode);
      tile.add_sample({0.5f, 0.5f}, SampledSpectrum(2.5f), wl);
    }
    film.merge(std::move(tile));
    const std::vector<float> s = film.develop_spectral();
    ASSERT_EQ(s.size(), size_t(bins));
    for (int b = 0; b < bins; ++b) EXPECT_NEAR(s[b], 2.5f, 2.5e-3f) << "bin " << b;
  }
}

TEST(FilmSpectral, D65BinsAreBinMeansOfTheSpd) {
  const int bins = 10;  // 47 nm bins
  Film film(settings_of(1, 1, PixelFilter::box(), bins));
  FilmTile tile = film.make_tile(0, 0, 1, 1);
  const int n = 1 << 17;
  for (int k = 0; k < n; ++k) {
    SampledWavelengths wl = SampledWavelengths::sample((k + 0.5f) / n);
    if (k % 2) wl.terminate_secondary();  // the single-wavelength estimator must agree
    tile.add_sample({0.5f, 0.5f}, spectrum_at(wl, cie::d65_normalized), wl);
  }
  film.merge(std::move(tile));
  const std::vector<float> s = film.develop_spectral();
  const double width_nm = 47.0;
  for (int b = 0; b < bins; ++b) {
    // Reference: midpoint quadrature of the SPD over the bin, 0.01 nm steps.
    double sum = 0;
    const int steps = 4700;
    for (int i = 0; i < steps; ++i)
      sum += cie::d65_normalized(float(360.0 + b * width_nm + (i + 0.5) * width_nm / steps));
    const double mean = sum / steps;
    EXPECT_NEAR(s[b], mean, 3e-3 * mean) << "bin " << b;
  }
}

// (c) Bad samples are counted and have no effect at all, not even through their weight.
TEST(FilmInvalidSamples, NanAndInfAreDroppedAndCounted) {
  for (PixelFilter filter : {PixelFilter::box(), PixelFilter::gaussian()}) {
    Film film(settings_of(3, 1, filter, 5));
    FilmTile tile = film.make_tile(0, 0, 3, 1);
    const SampledWavelengths wl = SampledWavelengths::sample(0.3f);
    const float nan = std::nanf(""), inf = INFINITY;
    tile.add_sample({1.5f, 0.5f}, SampledSpectrum(1.0f), wl);
    tile.add_sample({1.5f, 0.5f}, SampledSpectrum({0.5f, nan, 0.5f, 0.5f}), wl);
    tile.add_sample({1.5f, 0.5f}, SampledSpectrum(3.0f), wl);
    tile.add_sample({1.5f, 0.5f}, SampledSpectrum({inf, 1, 1, 1}), wl);
    tile.add_sample({1.5f, 0.5f}, SampledSpectrum({1, 1, 1, -inf}), wl);
    // Finite, but L/pdf overflows float.
    tile.add_sample({1.5f, 0.5f}, SampledSpectrum(3e38f), wl);
    EXPECT_EQ(tile.invalid_samples(), 4);
    film.merge(std::move(tile));
    EXPECT_EQ(film.invalid_samples(), 4);

    const Vec3 xyz1 = cie::xyz_from_samples(SampledSpectrum(1.0f), wl);
    const Vec3 xyz3 = cie::xyz_from_samples(SampledSpectrum(3.0f), wl);
    const Vec3 expected = cie::xyz_to_linear_srgb((xyz1 + xyz3) * 0.5f);
    const RgbImage image = film.develop();
    for (float v : image.pixels) EXPECT_TRUE(std::isfinite(v));
    const Vec3 got = image.at(1, 0);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1e-6f * std::fabs(expected[c]));
    for (float v : film.develop_spectral()) EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(FilmInvalidSamples, PixelWithOnlyBadSamplesIsZero) {
  Film film(settings_of(2, 1));
  FilmTile tile = film.make_tile(0, 0, 2, 1);
  const SampledWavelengths wl = SampledWavelengths::sample(0.7f);
  tile.add_sample({0.5f, 0.5f}, SampledSpectrum(std::nanf("")), wl);
  tile.add_sample({1.5f, 0.5f}, SampledSpectrum(1.0f), wl);
  // A NaN film position reaches no pixel and must not crash.
  tile.add_sample({std::nanf(""), 0.5f}, SampledSpectrum(1.0f), wl);
  film.merge(std::move(tile));
  const RgbImage image = film.develop();
  EXPECT_EQ(image.at(0, 0).x, 0.0f);
  EXPECT_EQ(image.at(0, 0).y, 0.0f);
  EXPECT_EQ(image.at(0, 0).z, 0.0f);
  EXPECT_GT(image.at(1, 0).y, 0.0f);
}

// (d) The developed image does not depend on the order tiles are merged in.
void fill_tile(FilmTile& tile, int x0, int y0, int x1, int y1, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int s = 0; s < 8; ++s) {
        const SampledWavelengths wl = SampledWavelengths::sample(std::min(u(rng), 0.999f));
        SampledSpectrum L;
        for (int i = 0; i < kNumWavelengths; ++i) L[i] = 10.0f * u(rng) * u(rng);
        tile.add_sample({x + u(rng), y + u(rng)}, L, wl);
      }
}

TEST(FilmDeterminism, MergeOrderDoesNotChangeTheImage) {
  const int width = 37, height = 29, size = 8;
  const FilmSettings settings = settings_of(width, height, PixelFilter::gaussian(), 12);
  struct Bounds {
    int x0, y0, x1, y1;
  };
  std::vector<Bounds> bounds;
  for (int y = 0; y < height; y += size)
    for (int x = 0; x < width; x += size)
      bounds.push_back({x, y, std::min(x + size, width), std::min(y + size, height)});

  // Tile i's samples depend only on i, as a renderer's per-pixel sampler state does.
  auto render_tile = [&](Film& film, size_t i) {
    const Bounds& b = bounds[i];
    FilmTile tile = film.make_tile(b.x0, b.y0, b.x1, b.y1);
    fill_tile(tile, b.x0, b.y0, b.x1, b.y1, unsigned(i) + 1);
    return tile;
  };

  Film in_order(settings);
  for (size_t i = 0; i < bounds.size(); ++i) in_order.merge(render_tile(in_order, i));

  // Made in order, merged in reverse order.
  Film reversed(settings);
  std::vector<FilmTile> r;
  for (size_t i = 0; i < bounds.size(); ++i) r.push_back(render_tile(reversed, i));
  for (auto it = r.rbegin(); it != r.rend(); ++it) reversed.merge(std::move(*it));

  // Made and merged by two threads in a shuffled order, as a parallel renderer does: the tile
  // numbers now differ from the other films'.
  Film threaded(settings);
  std::vector<size_t> order(bounds.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(42));
  auto worker = [&](size_t parity) {
    for (size_t k = parity; k < order.size(); k += 2)
      threaded.merge(render_tile(threaded, order[k]));
  };
  std::thread a(worker, 0), b(worker, 1);
  a.join();
  b.join();

  const RgbImage reference = in_order.develop();
  const std::vector<float> reference_spectral = in_order.develop_spectral();
  ASSERT_GT(reference.mean().y, 0.1f);
  for (const Film* film : {&reversed, &threaded}) {
    const RgbImage image = film->develop();
    ASSERT_EQ(image.pixels.size(), reference.pixels.size());
    EXPECT_EQ(0, std::memcmp(image.pixels.data(), reference.pixels.data(),
                             image.pixels.size() * sizeof(float)));
    const std::vector<float> spectral = film->develop_spectral();
    ASSERT_EQ(spectral.size(), reference_spectral.size());
    EXPECT_EQ(0, std::memcmp(spectral.data(), reference_spectral.data(),
                             spectral.size() * sizeof(float)));
  }
}

TEST(FilmDeterminism, DevelopWithAMissingTileIsStillOrderIndependent) {
  const FilmSettings settings = settings_of(16, 8, PixelFilter::gaussian());
  auto run = [&](bool reverse) {
    Film film(settings);
    std::vector<FilmTile> tiles;
    for (int i = 0; i < 4; ++i) {
      tiles.push_back(film.make_tile(4 * i, 0, 4 * i + 4, 8));
      fill_tile(tiles.back(), 4 * i, 0, 4 * i + 4, 8, unsigned(i) + 7);
    }
    // Tile 0 never arrives (a cancelled render).
    if (reverse)
      for (int i = 3; i >= 1; --i) film.merge(std::move(tiles[i]));
    else
      for (int i = 1; i <= 3; ++i) film.merge(std::move(tiles[i]));
    return film.develop();
  };
  const RgbImage a = run(false), b = run(true);
  EXPECT_EQ(0, std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)));
  EXPECT_EQ(a.at(0, 4).y, 0.0f);  // only tile 0 (and its neighbour's margin) cover x = 0
  EXPECT_GT(a.at(8, 4).y, 0.0f);
}

// (e) Filters.
TEST(PixelFilter, GaussianMatchesMitsubaDefinitionAndClosedFormIntegral) {
  const PixelFilter g = PixelFilter::gaussian(0.5f);
  EXPECT_FLOAT_EQ(g.support_radius(), 2.0f);
  const double sigma = 0.5, r = 2.0, bias = std::exp(-r * r / (2 * sigma * sigma));
  auto f = [&](double x) { return std::max(0.0, std::exp(-x * x / (2 * sigma * sigma)) - bias); };
  EXPECT_NEAR(g.eval(0, 0), f(0) * f(0), 1e-6);
  EXPECT_NEAR(g.eval(0.3f, -0.7f), f(0.3) * f(0.7), 1e-6);
  EXPECT_EQ(g.eval(2.0f, 0.0f), 0.0f);
  EXPECT_EQ(g.eval(0.0f, -2.5f), 0.0f);
  // ∫f over [-r, r] = σ√(2π) erf(r / (σ√2)) − 2 r bias, so ∫∫ eval = (∫f)².
  const double integral_1d =
      sigma * std::sqrt(2 * std::acos(-1.0)) * std::erf(r / (sigma * std::sqrt(2.0))) - 2 * r * bias;
  const int n = 800;
  const double h = 2 * r / n;
  double sum = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) sum += g.eval(float(-r + (i + 0.5) * h), float(-r + (j + 0.5) * h));
  EXPECT_NEAR(sum * h * h, integral_1d * integral_1d, 1e-5 * integral_1d * integral_1d);
}

TEST(PixelFilter, BoxIsOneInsideItsHalfOpenSquare) {
  const PixelFilter b = PixelFilter::box();
  EXPECT_EQ(b.eval(0, 0), 1.0f);
  EXPECT_EQ(b.eval(0.5f, -0.49f), 1.0f);
  EXPECT_EQ(b.eval(-0.5f, 0), 0.0f);
  EXPECT_EQ(b.eval(0, 0.51f), 0.0f);
}

TEST(PixelFilter, BoxSampleReachesOnlyItsPixel) {
  Film film(settings_of(4, 3));
  FilmTile tile = film.make_tile(0, 0, 4, 3);
  const SampledWavelengths wl = SampledWavelengths::sample(0.2f);
  tile.add_sample({2.3f, 1.7f}, SampledSpectrum(1.0f), wl);
  tile.add_sample({3.0f, 0.0f}, SampledSpectrum(1.0f), wl);  // a corner belongs to pixel (3, 0)
  film.merge(std::move(tile));
  const RgbImage image = film.develop();
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      const bool lit = (x == 2 && y == 1) || (x == 3 && y == 0);
      EXPECT_EQ(image.at(x, y).y > 0.0f, lit) << x << "," << y;
    }
}

TEST(PixelFilter, ConstantRadianceIsReproducedEverywhereIncludingBorders) {
  const SampledWavelengths wl = SampledWavelengths::sample(0.41f);
  const SampledSpectrum L(0.7f);
  const Vec3 expected = cie::xyz_to_linear_srgb(cie::xyz_from_samples(L, wl));
  const int bins = 9;
  for (PixelFilter filter :
       {PixelFilter::box(), PixelFilter::box(1.5f), PixelFilter::tent(), PixelFilter::tent(2.5f),
        PixelFilter::gaussian(),
        PixelFilter::gaussian(1.1f)}) {
    const int width = 13, height = 9;
    Film film(settings_of(width, height, filter, bins));
    for (int ty = 0; ty < height; ty += 4)
      for (int tx = 0; tx < width; tx += 4) {
        const int x1 = std::min(tx + 4, width), y1 = std::min(ty + 4, height);
        FilmTile tile = film.make_tile(tx, ty, x1, y1);
        for (int y = ty; y < y1; ++y)
          for (int x = tx; x < x1; ++x)
            for (int sy = 0; sy < 3; ++sy)
              for (int sx = 0; sx < 3; ++sx)
                tile.add_sample({x + (sx + 0.5f) / 3, y + (sy + 0.5f) / 3}, L, wl);
        film.merge(std::move(tile));
      }
    const RgbImage image = film.develop();
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(image.at(x, y)[c], expected[c], 1e-6f * std::fabs(expected[c]))
              << "pixel " << x << "," << y << " filter radius " << filter.support_radius();
    // Spectral: bin b holds Σ_{λ_i ∈ b} L/pdf_i / (N · bin width).
    std::vector<double> expected_bins(bins, 0.0);
    const double bin_width_nm = 470.0 / bins;
    for (int i = 0; i < kNumWavelengths; ++i) {
      const int b = int((wl.lambda_nm(i) - 360.0) / bin_width_nm);
      expected_bins[b] += 0.7 / wl.pdf(i) / (kNumWavelengths * bin_width_nm);
    }
    const std::vector<float> spectral = film.develop_spectral();
    for (size_t p = 0; p < size_t(width * height); ++p)
      for (int b = 0; b < bins; ++b)
        ASSERT_NEAR(spectral[p * bins + b], expected_bins[b], 1e-5 * (expected_bins[b] + 1e-3))
            << "pixel " << p << " bin " << b;
  }
}

// (i) Bad settings and misuse.
void expect_invalid(const FilmSettings& settings, const std::vector<std::string>& words) {
  try {
    Film film(settings);
    ADD_FAILURE() << "no exception for " << settings.width << "x" << settings.height;
  } catch (const std::invalid_argument& e) {
    for (const std::string& w : words)
      EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what() << " lacks " << w;
  }
}

TEST(FilmValidation, InvalidSizesThrowNamingTheLimit) {
  expect_invalid(settings_of(0, 10), {"width", "positive"});
  expect_invalid(settings_of(10, -3), {"height", "positive"});
  expect_invalid(settings_of(16385, 10), {"width", "16384"});
  expect_invalid(settings_of(10, 100000), {"height", "16384"});
  expect_invalid(settings_of(-2147483647 - 1, 5), {"width"});
  EXPECT_NO_THROW(Film(settings_of(16384, 1)));
}

TEST(FilmValidation, InvalidFiltersAndBinsThrow) {
  expect_invalid(settings_of(4, 4, PixelFilter::box(0.2f)), {"box", "radius"});
  expect_invalid(settings_of(4, 4, PixelFilter::box(std::nanf(""))), {"radius"});
  expect_invalid(settings_of(4, 4, PixelFilter::gaussian(0.0f)), {"stddev"});
  expect_invalid(settings_of(4, 4, PixelFilter::gaussian(5.0f)), {"stddev"});
  expect_invalid(settings_of(4, 4, PixelFilter::box(), 471), {"spectral_bins", "470"});
  expect_invalid(settings_of(4, 4, PixelFilter::box(), -1), {"spectral_bins"});
}

TEST(FilmValidation, TileMisuseThrows) {
  Film film(settings_of(8, 8));
  EXPECT_THROW(film.make_tile(0, 0, 9, 8), std::invalid_argument);
  EXPECT_THROW(film.make_tile(-1, 0, 4, 4), std::invalid_argument);
  EXPECT_THROW(film.make_tile(4, 0, 4, 4), std::invalid_argument);

  Film other(settings_of(8, 8));
  EXPECT_THROW(film.merge(other.make_tile(0, 0, 4, 4)), std::invalid_argument);
  EXPECT_THROW(film.merge(FilmTile(film.settings(), 0, 0, 4, 4)), std::invalid_argument);

  FilmTile tile = film.make_tile(0, 0, 4, 4);
  FilmTile copy = tile;
  film.merge(std::move(tile));
  EXPECT_THROW(film.merge(std::move(copy)), std::invalid_argument);   // same index twice
  EXPECT_THROW(film.merge(std::move(tile)), std::invalid_argument);   // moved-from
}

}  // namespace
}  // namespace spectra

namespace spectra {
namespace {

// Two samples of different (flat) radiance near one pixel: the pixel is their mean weighted by
// the tent's closed-form weights (1 − |dx|/r)(1 − |dy|/r).
TEST(FilmTent, PixelIsTentWeightedMean) {
  FilmSettings s;
  s.width = s.height = 8;
  s.filter = PixelFilter::tent(1.5f);
  Film film(s);
  FilmTile tile = film.make_tile(0, 0, 8, 8);
  const SampledWavelengths w = SampledWavelengths::sample(0.37f);
  const Vec2 a(4.5f + 0.3f, 4.5f), b(4.5f - 0.9f, 4.5f + 0.6f);
  tile.add_sample(a, SampledSpectrum(1.0f), w);
  tile.add_sample(b, SampledSpectrum(3.0f), w);
  film.merge(std::move(tile));
  const RgbImage img = film.develop();
  auto weight = [](Vec2 p, float cx, float cy) {
    return std::max(0.0, 1.0 - std::fabs(p.x - cx) / 1.5) * std::max(0.0, 1.0 - std::fabs(p.y - cy) / 1.5);
  };
  // Pixel (4,4) has its centre at (4.5, 4.5); a flat radiance of 1 develops to some colour c,
  // and the weighted mean of 1 and 3 scales it.
  const double wa = weight(a, 4.5f, 4.5f), wb = weight(b, 4.5f, 4.5f);
  const double expected_scale = (wa * 1 + wb * 3) / (wa + wb);
  FilmSettings one = s;
  Film reference(one);
  FilmTile t2 = reference.make_tile(0, 0, 8, 8);
  t2.add_sample(Vec2(4.5f, 4.5f), SampledSpectrum(1.0f), w);
  reference.merge(std::move(t2));
  const Vec3 unit = reference.develop().at(4, 4), got = img.at(4, 4);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], unit[c] * expected_scale, 1e-5 * std::fabs(unit[c] * expected_scale) + 1e-7);
  // A pixel beyond the radius of both samples stays empty.
  EXPECT_EQ(img.at(7, 7).y, 0.0f);
}

}  // namespace
}  // namespace spectra
