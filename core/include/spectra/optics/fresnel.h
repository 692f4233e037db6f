#pragma once
// Fresnel reflectance of a smooth interface, per wavelength, for s and p polarisation and their
// unpolarised mean (the architecture averages polarisation inside the Fresnel term instead of
// carrying it along the path).
//
// Dielectric: real relative index eta = n_t / n_i. Conductor: complex index n + ik (k ≥ 0) of the
// far side relative to a real ambient index. Both use the exact amplitude coefficients (Born &
// Wolf, Principles of Optics, 7th ed., §1.5.2 eq. 20-21 and §14.2 for absorbing media), never
// Schlick's approximation.
//
// Angle convention (as in Mitsuba 3's `fresnel()`): cos_theta_i is the cosine between the
// incident direction (pointing away from the surface) and the surface normal. A positive value
// means the light arrives from the side the normal points into, whose index is n_i; a negative
// value means it arrives from the other side, so the relative index seen is 1/eta.
//
// The float overloads are meant for the per-sample path; the double overloads are the same
// formulas in double precision, for references and tests.
//
// Preconditions (not checked per call; IorSpectrum validates indices when a scene is built):
// eta > 0 and finite, n_ambient > 0, n ≥ 0, k ≥ 0, |cos_theta_i| ≤ 1. Indices up to ~1e15 are
// finite in float.
#include <complex>

namespace spectra {

template <typename Float>
struct DielectricFresnel {
  Float R_s;  // power reflectance, E perpendicular to the plane of incidence
  Float R_p;  // power reflectance, E in the plane of incidence
  Float R;    // unpolarised: (R_s + R_p) / 2
  // Cosine of the refraction angle, signed opposite to cos_theta_i (the transmitted direction is
  // on the far side). 0 under total internal reflection, where R_s = R_p = R = 1.
  Float cos_theta_t;
  // Relative index of the transmitted over the incident medium for this direction:
  // eta if cos_theta_i ≥ 0, 1/eta otherwise (radiance scales by 1/eta_ti² on refraction).
  Float eta_ti;
};

template <typename Float>
struct ConductorFresnel {
  Float R_s;
  Float R_p;
  Float R;  // (R_s + R_p) / 2
};

// Smooth dielectric interface with relative index eta = n_t / n_i. The transmittance of each
// polarisation is 1 − R_s and 1 − R_p (energy conservation holds to round-off).
DielectricFresnel<float> fresnel_dielectric(float cos_theta_i, float eta);
DielectricFresnel<double> fresnel_dielectric(double cos_theta_i, double eta);

// Smooth conductor (or absorbing dielectric) with complex index n + ik, seen from an ambient
// medium of real index n_ambient. The sign of cos_theta_i is ignored: a conductor is opaque, so
// light always arrives from the ambient side. With k = 0 this equals fresnel_dielectric with
// eta = n / n_ambient (including total internal reflection when n < n_ambient).
ConductorFresnel<float> fresnel_conductor(float cos_theta_i, float n, float k,
                                          float n_ambient = 1.0f);
ConductorFresnel<double> fresnel_conductor(double cos_theta_i, double n, double k,
                                           double n_ambient = 1.0);

}  // namespace spectra
