#include "spectra/optics/complex_fresnel.h"

#include "optics/stratified.h"

namespace spectra {
namespace {

using optics_detail::Complex;

// The bare interface as the zero-layer stack: r = (y₀ − y₁)/(y₀ + y₁), t = 2y₀/(y₀ + y₁),
// T = 4y₀ Re(y₁)/|y₀ + y₁|² for each polarisation's admittance (complex_fresnel.h).
template <typename F>
void interface(F cos_theta_i, F eta_ambient, Complex<F> ior, PolarizedAmplitudes<F>& a,
               PolarizedRT<F>& p) {
  const F c0 = optics_detail::clamp_cos(cos_theta_i);
  const Complex<F> y_s = optics_detail::n_cos_theta(ior, eta_ambient, eta_ambient * c0);
  const Complex<F> y_p = optics_detail::div(y_s, optics_detail::mul(ior, ior));
  const F y0_s = eta_ambient * c0, y0_p = c0 / eta_ambient;
  auto one = [](F y0, Complex<F> y1, Complex<F>& r, Complex<F>& t, F& R, F& T) {
    const Complex<F> sum = y0 + y1;
    if (sum == Complex<F>(F(0))) {  // matched index at grazing incidence: no interface
      r = F(0), t = F(1), R = F(0), T = F(1);
      return;
    }
    r = optics_detail::div(y0 - y1, sum);
    t = optics_detail::div(Complex<F>(F(2) * y0), sum);
    R = std::norm(r);
    T = F(4) * y0 * y1.real() / std::norm(sum);
  };
  one(y0_s, y_s, a.r_s, a.t_s, p.R_s, p.T_s);
  one(y0_p, y_p, a.r_p, a.t_p, p.R_p, p.T_p);
  // magnetic to electric field ratio
  a.t_p = optics_detail::div(a.t_p * eta_ambient, ior);
}

template <typename F>
PolarizedAmplitudes<F> amplitudes(F cos_theta_i, F eta_ambient, Complex<F> ior) {
  PolarizedAmplitudes<F> a;
  PolarizedRT<F> p;
  interface(cos_theta_i, eta_ambient, ior, a, p);
  return a;
}

template <typename F>
PolarizedRT<F> powers(F cos_theta_i, F eta_ambient, Complex<F> ior) {
  PolarizedAmplitudes<F> a;
  PolarizedRT<F> p;
  interface(cos_theta_i, eta_ambient, ior, a, p);
  return p;
}

}  // namespace

std::complex<float> n_cos_theta(std::complex<float> ior, float eta_ambient,
                                float cos_theta_ambient) {
  return optics_detail::n_cos_theta(ior, eta_ambient,
                                    eta_ambient * optics_detail::clamp_cos(cos_theta_ambient));
}
std::complex<double> n_cos_theta(std::complex<double> ior, double eta_ambient,
                                 double cos_theta_ambient) {
  return optics_detail::n_cos_theta(ior, eta_ambient,
                                    eta_ambient * optics_detail::clamp_cos(cos_theta_ambient));
}
std::complex<long double> n_cos_theta(std::complex<long double> ior, long double eta_ambient,
                                      long double cos_theta_ambient) {
  return optics_detail::n_cos_theta(ior, eta_ambient,
                                    eta_ambient * optics_detail::clamp_cos(cos_theta_ambient));
}

PolarizedAmplitudes<float> fresnel_amplitudes(float cos_theta_i, float eta_ambient,
                                              std::complex<float> ior) {
  return amplitudes(cos_theta_i, eta_ambient, ior);
}
PolarizedAmplitudes<double> fresnel_amplitudes(double cos_theta_i, double eta_ambient,
                                               std::complex<double> ior) {
  return amplitudes(cos_theta_i, eta_ambient, ior);
}
PolarizedAmplitudes<long double> fresnel_amplitudes(long double cos_theta_i,
                                                    long double eta_ambient,
                                                    std::complex<long double> ior) {
  return amplitudes(cos_theta_i, eta_ambient, ior);
}

PolarizedRT<float> fresnel_interface(float cos_theta_i, float eta_ambient, std::complex<float> ior) {
  return powers(cos_theta_i, eta_ambient, ior);
}
PolarizedRT<double> fresnel_interface(double cos_theta_i, double eta_ambient,
                                      std::complex<double> ior) {
  return powers(cos_theta_i, eta_ambient, ior);
}
PolarizedRT<long double> fresnel_interface(long double cos_theta_i, long double eta_ambient,
                                           std::complex<long double> ior) {
  return powers(cos_theta_i, eta_ambient, ior);
}

}  // namespace spectra
