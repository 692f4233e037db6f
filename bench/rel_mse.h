#pragma once
// relMSE of an image against a reference: mean over pixels and channels of (x − r)² / (r² + ε),
// ε = 1e-2 keeps black pixels from dominating (the convention of Rousselle et al. 2011 and of
// bench/exr_error.py).
#include "spectra/render/image.h"

inline double rel_mse(const spectra::RgbImage& img, const spectra::RgbImage& ref) {
  double s = 0;
  const size_t n = img.pixels.size();
  for (size_t i = 0; i < n; ++i) {
    const double d = img.pixels[i] - ref.pixels[i], r = ref.pixels[i];
    s += d * d / (r * r + 1e-2);
  }
  return s / double(n);
}
