#pragma once
// Complex Fresnel amplitudes of one smooth interface between a real ambient medium and a medium of
// complex index n + ik, and the conventions shared by the thin-film (airy_film.h) and multilayer
// (transfer_matrix_stack.h) code built on them.
//
// Conventions (the same as Born & Wolf, Principles of Optics, 7th ed., §1.5.2 and §14.2, and as
// Byrnes, "Multilayer optical calculations", arXiv:1603.02720, which the `tmm` package implements):
// - Time dependence e^{-iωt}: a plane wave is e^{i(k·r − ωt)}, so an absorbing medium has the
//   complex index N = n + ik with k ≥ 0, and a wave travelling into it decays as e^{-k k₀ z}.
// - The normal component of the wave vector in medium j, in units of the vacuum wavenumber k₀, is
//   N_j cosθ_j = √(N_j² − n₀² sin²θ₀), computed in complex arithmetic (never as √(1 − sin²θ) of a
//   real number) and written as √((N_j − n₀)(N_j + n₀) + (n₀ cosθ₀)²) so that a medium matching
//   the ambient gives exactly n₀ cosθ₀ even at grazing incidence. The branch is the principal
//   root, Re ≥ 0 and Im ≥ 0 (Im N_j² = 2nk ≥ 0 makes it so): past the critical angle the wave in
//   medium j is evanescent and decays away from the interface, and in an absorbing medium it
//   decays in the direction it carries power.
// - s (TE, E perpendicular to the plane of incidence) and p (TM, E in the plane):
//     r_s = (n₁cosθ₁ − n₂cosθ₂) / (n₁cosθ₁ + n₂cosθ₂),   t_s = 2n₁cosθ₁ / (n₁cosθ₁ + n₂cosθ₂),
//     r_p = (n₂cosθ₁ − n₁cosθ₂) / (n₂cosθ₁ + n₁cosθ₂),   t_p = 2n₁cosθ₁ / (n₂cosθ₁ + n₁cosθ₂),
//   with complex n₂ and cosθ₂ (Born & Wolf §1.5.2 eq. (20)–(21)); t is the ratio of the complex
//   electric field amplitudes. At normal incidence r_p = −r_s (the sign convention of Born & Wolf
//   and tmm); powers do not depend on it.
// - Transmitted power is the normal Poynting flux into the far medium, just past the interface:
//   T_s = Re(n₂cosθ₂)/(n₁cosθ₁)·|t_s|², T_p = Re(n₂ conj(cosθ₂))/(n₁cosθ₁)·|t_p|² (Byrnes eq. (21)
//   and (22)). For a lossless far medium R + T = 1; under total internal reflection T = 0; for an
//   absorbing one T is the power absorbed in it.
// - Angles: cos_theta_i is the cosine of the incidence angle in the ambient medium, in [0, 1]
//   (the sign is ignored: light always arrives from the ambient side). 0 is grazing incidence,
//   where R = 1 for any interface and R = 0, T = 1 when there is no interface at all (matched
//   indices), the limit of every other angle.
// - Units: indices are absolute (relative to vacuum); wavelengths are in vacuum, in nm;
//   thicknesses are geometric, in nm.
//
// Preconditions (not checked per call; scene loading and the `spectra optics` CLI validate them):
// eta_ambient > 0 finite, n > 0, k ≥ 0, all finite.
//
// Overloads for float (the renderer's per-sample path), double (references, CLI, tests) and
// long double (precision references for the bench). See airy_film.h for the measured precision.
#include <complex>

namespace spectra {

// Complex amplitude coefficients for s and p polarisation.
template <typename Float>
struct PolarizedAmplitudes {
  std::complex<Float> r_s, r_p;  // reflected / incident electric field
  std::complex<Float> t_s, t_p;  // transmitted / incident electric field
};

// Power reflectance and transmittance for s and p polarisation. Unpolarised light is the mean
// (the architecture averages polarisation inside the Fresnel and film terms). T is the power
// entering the last medium (all of it absorbed there when that medium has k > 0), so
// A = 1 − R − T is the power absorbed inside the films.
template <typename Float>
struct PolarizedRT {
  Float R_s, R_p;
  Float T_s, T_p;
  Float R() const { return Float(0.5) * (R_s + R_p); }
  Float T() const { return Float(0.5) * (T_s + T_p); }
};

// N cosθ = √(N² − n₀² sin²θ₀) in the medium of complex index `ior` for a plane wave whose angle in
// the real ambient medium has cosine cos_theta_ambient (see the branch convention above).
std::complex<float> n_cos_theta(std::complex<float> ior, float eta_ambient,
                                float cos_theta_ambient);
std::complex<double> n_cos_theta(std::complex<double> ior, double eta_ambient,
                                 double cos_theta_ambient);
std::complex<long double> n_cos_theta(std::complex<long double> ior, long double eta_ambient,
                                      long double cos_theta_ambient);

// Amplitudes of the interface from the real ambient index eta_ambient into the medium `ior`.
PolarizedAmplitudes<float> fresnel_amplitudes(float cos_theta_i, float eta_ambient,
                                              std::complex<float> ior);
PolarizedAmplitudes<double> fresnel_amplitudes(double cos_theta_i, double eta_ambient,
                                               std::complex<double> ior);
PolarizedAmplitudes<long double> fresnel_amplitudes(long double cos_theta_i,
                                                    long double eta_ambient,
                                                    std::complex<long double> ior);

// Powers of the same interface: R = |r|², T the Poynting flux into `ior` (absorbed there when
// k > 0). Equals fresnel_conductor() for R.
PolarizedRT<float> fresnel_interface(float cos_theta_i, float eta_ambient, std::complex<float> ior);
PolarizedRT<double> fresnel_interface(double cos_theta_i, double eta_ambient,
                                      std::complex<double> ior);
PolarizedRT<long double> fresnel_interface(long double cos_theta_i, long double eta_ambient,
                                           std::complex<long double> ior);

}  // namespace spectra
