#pragma once
// Piecewise-constant distributions for importance sampling tabulated functions, in the style of
// pbrt-v4's PiecewiseConstant1D / PiecewiseConstant2D (Pharr, Jakob, Humphreys, "Physically
// Based Rendering", 4th ed., §A.4.2 and §A.5.2): a function given by n non-negative cell values
// over [0, 1] is sampled by inverting its CDF, and a 2D function by sampling a row from the
// marginal (the rows' integrals) and then a column from that row's conditional distribution.
// The density is f / ∫f, so it is exactly proportional to the tabulated function; cells with
// f = 0 are never sampled. A function that is 0 everywhere has density 0 (sample() reports pdf
// 0), which callers treat as "nothing to sample".
//
// CDFs are accumulated in double and stored as float (the rounding keeps them non-decreasing),
// so maps of 10^7 cells keep their small cells.
#include <cstddef>
#include <vector>

#include "spectra/math/vector.h"

namespace spectra {

class Distribution1D {
 public:
  // Throws std::invalid_argument for an empty table or a negative or non-finite value.
  explicit Distribution1D(std::vector<float> f);

  // x in [0, 1) with density pdf(x) = f(x) / ∫f; `cell` receives the cell index.
  float sample(float u, float* pdf = nullptr, size_t* cell = nullptr) const;
  float pdf(float x) const;  // 0 outside [0, 1]
  // ∫f over [0, 1] = Σ f / n.
  double integral() const { return integral_; }
  size_t size() const { return f_.size(); }
  float value(size_t cell) const { return f_[cell]; }

 private:
  std::vector<float> f_;
  std::vector<float> cdf_;  // n + 1 entries, 0 … 1
  double integral_ = 0;
};

class Distribution2D {
 public:
  // f has nv rows of nu values, row-major (f[row·nu + column]); column ↔ x, row ↔ y.
  Distribution2D(const std::vector<float>& f, size_t nu, size_t nv);

  // (x, y) in [0, 1)² with density pdf(x, y) = f(x, y) / ∫∫f.
  Vec2 sample(Vec2 u, float* pdf = nullptr) const;
  float pdf(Vec2 p) const;
  double integral() const { return marginal_.integral(); }

 private:
  std::vector<Distribution1D> conditional_;  // one per row
  Distribution1D marginal_;                  // the rows' integrals
};

}  // namespace spectra
