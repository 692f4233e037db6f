#pragma once
// The incidence angles of ARCHITECTURE.md's hard cases, for the randomized optics tests
// (airy_film_lanes_test, multilayer_lanes_test): the cosine of incidence for a `kind` drawn by the
// caller from 0…8: 1 normal; 2 grazing (89.9°, or 90° as 0 or as cos(π/2)); 3 cosines from 1e-12
// to 1e-2; 4 and 5 exactly (to rounding) the critical angle of the index `critical_index()`
// returns, or within 1e-6 of it (when that index is below the ambient); anything else uniform.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <random>

namespace spectra::test {

template <typename CriticalIndex>
double hard_cos_theta(std::mt19937& rng, int kind, double eta_ambient, CriticalIndex&& critical_index) {
  constexpr double kPi = 3.14159265358979323846;
  const auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  double cos_theta = uniform(0, 1);
  if (kind == 1) cos_theta = 1.0;
  if (kind == 2) {
    const std::initializer_list<double> grazing = {0.0, std::cos(89.9 * kPi / 180), std::cos(kPi / 2)};
    cos_theta = *(grazing.begin() + std::uniform_int_distribution<int>(0, int(grazing.size()) - 1)(rng));
  }
  if (kind == 3) cos_theta = std::pow(10.0, uniform(-12, -2));
  if (kind == 4 || kind == 5) {
    const double ratio = critical_index() / eta_ambient;
    if (ratio < 1) {
      cos_theta = std::sqrt((1 - ratio) * (1 + ratio));
      if (uniform(0, 1) < 0.5) cos_theta *= 1 + uniform(-1e-6, 1e-6);
      cos_theta = std::min(cos_theta, 1.0);
    }
  }
  return cos_theta;
}

}  // namespace spectra::test
