#include "spectra/math/distribution_2d.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace spectra {

namespace {

// The largest float below 1: sampled positions stay inside [0, 1).
constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;

std::vector<float> row_integrals(const std::vector<float>& f, size_t nu, size_t nv) {
  if (nu == 0 || nv == 0 || f.size() != nu * nv)
    throw std::invalid_argument("Distribution2D: " + std::to_string(f.size()) + " values for " +
                                std::to_string(nu) + " × " + std::to_string(nv) + " cells");
  std::vector<float> m(nv);
  for (size_t v = 0; v < nv; ++v) {
    double s = 0;
    for (size_t u = 0; u < nu; ++u) s += f[v * nu + u];
    m[v] = float(s / double(nu));
  }
  return m;
}

}  // namespace

Distribution1D::Distribution1D(std::vector<float> f) : f_(std::move(f)) {
  if (f_.empty()) throw std::invalid_argument("Distribution1D: no values");
  const size_t n = f_.size();
  for (size_t i = 0; i < n; ++i)
    if (!(f_[i] >= 0) || !std::isfinite(f_[i]))
      throw std::invalid_argument("Distribution1D: value " + std::to_string(i) + " is " +
                                  std::to_string(f_[i]) + " (must be finite and non-negative)");
  std::vector<double> cdf(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) cdf[i + 1] = cdf[i] + double(f_[i]) / double(n);
  integral_ = cdf[n];
  cdf_.resize(n + 1);
  for (size_t i = 0; i <= n; ++i)
    cdf_[i] = integral_ > 0 ? float(cdf[i] / integral_) : float(double(i) / double(n));
  cdf_[n] = 1.0f;
}

float Distribution1D::sample(float u, float* pdf, size_t* cell) const {
  const size_t n = f_.size();
  // The last cdf entry ≤ u, among the first n: the cell [cdf[o], cdf[o + 1]) holding u.
  const size_t o = std::min<size_t>(
      size_t(std::upper_bound(cdf_.begin(), cdf_.end(), u) - cdf_.begin()), n) - 1;
  const float width = cdf_[o + 1] - cdf_[o];
  const float du = width > 0 ? (u - cdf_[o]) / width : 0.0f;
  if (pdf) *pdf = integral_ > 0 ? float(double(f_[o]) / integral_) : 0.0f;
  if (cell) *cell = o;
  // Rounding may carry (o + du)/n into a neighbouring cell; step it back, so that pdf() of the
  // returned point is the density it was drawn with.
  float x = std::min(float((double(o) + double(du)) / double(n)), kOneMinusEpsilon);
  auto cell_of = [n](float v) { return std::min(size_t(v * float(n)), n - 1); };
  while (cell_of(x) > o) x = std::nextafter(x, 0.0f);
  while (cell_of(x) < o) x = std::nextafter(x, 1.0f);
  return x;
}

float Distribution1D::pdf(float x) const {
  if (!(x >= 0 && x <= 1) || !(integral_ > 0)) return 0.0f;
  const size_t n = f_.size();
  const size_t o = std::min(size_t(x * float(n)), n - 1);
  return float(double(f_[o]) / integral_);
}

Distribution2D::Distribution2D(const std::vector<float>& f, size_t nu, size_t nv)
    : marginal_(row_integrals(f, nu, nv)) {
  conditional_.reserve(nv);
  for (size_t v = 0; v < nv; ++v)
    conditional_.emplace_back(std::vector<float>(f.begin() + long(v * nu), f.begin() + long((v + 1) * nu)));
}

Vec2 Distribution2D::sample(Vec2 u, float* pdf) const {
  float pdf_row = 0, pdf_column = 0;
  size_t row = 0;
  const float y = marginal_.sample(u.y, &pdf_row, &row);
  const float x = conditional_[row].sample(u.x, &pdf_column);
  if (pdf) *pdf = pdf_row * pdf_column;
  return {x, y};
}

float Distribution2D::pdf(Vec2 p) const {
  if (!(p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= 1) || !(marginal_.integral() > 0)) return 0.0f;
  const size_t nv = conditional_.size(), nu = conditional_[0].size();
  const size_t row = std::min(size_t(p.y * float(nv)), nv - 1);
  const size_t column = std::min(size_t(p.x * float(nu)), nu - 1);
  return float(double(conditional_[row].value(column)) / marginal_.integral());
}

}  // namespace spectra
