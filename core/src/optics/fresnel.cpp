#include "spectra/optics/fresnel.h"

#include <algorithm>
#include <cmath>

#include "optics/stratified.h"

namespace spectra {
namespace {

template <typename F>
DielectricFresnel<F> dielectric(F cos_theta_i, F eta) {
  const bool from_outside = cos_theta_i >= F(0);
  const F eta_ti = from_outside ? eta : F(1) / eta;
  const F c_i = std::min(std::abs(cos_theta_i), F(1));
  // An index-matched boundary is no interface at all. Handled first because at grazing
  // incidence the general formula below would be 0/0.
  if (eta_ti == F(1)) return {F(0), F(0), F(0), -cos_theta_i, eta_ti};

  // cos²θt = 1 − (1 − cos²θi)/η² written as ((η − 1)(η + 1) + cos²θi)/η²: near the critical
  // angle the two terms cancel, and in this form each is exact to one rounding (η − 1 is exact
  // for η in [1/2, 2] by Sterbenz, the fma rounds cos²θi only once), so the TIR boundary sits
  // where it should to round-off instead of being smeared by the rounding of 1 − sin²θt.
  const F numerator = std::fma(c_i, c_i, (eta_ti - F(1)) * (eta_ti + F(1)));
  if (numerator <= F(0)) return {F(1), F(1), F(1), F(0), eta_ti};  // total internal reflection
  const F c_t = std::sqrt(numerator) / eta_ti;

  // Born & Wolf §1.5.2 eq. (21), amplitude ratios divided through by n_i.
  const F r_s = (c_i - eta_ti * c_t) / (c_i + eta_ti * c_t);
  const F r_p = (eta_ti * c_i - c_t) / (eta_ti * c_i + c_t);
  const F R_s = r_s * r_s;
  const F R_p = r_p * r_p;
  return {R_s, R_p, F(0.5) * (R_s + R_p), from_outside ? -c_t : c_t, eta_ti};
}

// |numerator|² / |denominator|², with the single 0/0 case (index-matched at grazing incidence,
// where there is no interface) defined as no reflection.
template <typename F>
F ratio_of_norms(const std::complex<F>& numerator, const std::complex<F>& denominator) {
  const F d = std::norm(denominator);
  return d > F(0) ? std::norm(numerator) / d : F(0);
}

template <typename F>
ConductorFresnel<F> conductor(F cos_theta_i, F n, F k, F n_ambient) {
  using Complex = std::complex<F>;
  const F c_i = std::min(std::abs(cos_theta_i), F(1));
  const Complex N(n, k);
  const Complex N2 = N * N;
  // n_t cosθt = √(N² − n₁² sin²θ₁) in complex arithmetic (architecture: never √(1 − sin²θ) of a
  // real number), by the one rule the thin films use (optics/stratified.h): the principal root
  // with Re ≥ 0 and, since Im N² = 2nk ≥ 0, Im ≥ 0, so the transmitted wave decays away from
  // the surface; N² − n₁² sin²θ₁ is formed as (n − n₁)(n + n₁) − k² + (n₁ cosθ₁)², which keeps
  // cos²θ₁ at grazing incidence, and its root needs no libm csqrt (4% of Veach's MIS scene).
  // For k = 0 below the critical angle the root is purely imaginary and both reflectances come
  // out as exactly 1.
  const Complex n_t_cos_t = optics_detail::n_cos_theta(N, n_ambient, n_ambient * c_i);
  const F n_i_cos_i = n_ambient * c_i;
  // Born & Wolf §14.2: the dielectric formulas with n_t → N, cosθt → complex. The p amplitude is
  // (N cosθi − n₁ cosθt)/(N cosθi + n₁ cosθt), multiplied through by N so only N·cosθt appears.
  const F R_s = ratio_of_norms(Complex(n_i_cos_i, F(0)) - n_t_cos_t,
                               Complex(n_i_cos_i, F(0)) + n_t_cos_t);
  const F R_p = ratio_of_norms(N2 * c_i - n_ambient * n_t_cos_t, N2 * c_i + n_ambient * n_t_cos_t);
  return {R_s, R_p, F(0.5) * (R_s + R_p)};
}

}  // namespace

DielectricFresnel<float> fresnel_dielectric(float cos_theta_i, float eta) {
  return dielectric<float>(cos_theta_i, eta);
}
DielectricFresnel<double> fresnel_dielectric(double cos_theta_i, double eta) {
  return dielectric<double>(cos_theta_i, eta);
}
ConductorFresnel<float> fresnel_conductor(float cos_theta_i, float n, float k, float n_ambient) {
  return conductor<float>(cos_theta_i, n, k, n_ambient);
}
ConductorFresnel<double> fresnel_conductor(double cos_theta_i, double n, double k,
                                           double n_ambient) {
  return conductor<double>(cos_theta_i, n, k, n_ambient);
}

}  // namespace spectra
