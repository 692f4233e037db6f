#pragma once
// One thin film between a real ambient medium and a substrate: the exact Airy sum of all internal
// reflections, with the phase of every Fresnel coefficient (Born & Wolf, Principles of Optics,
// 7th ed., §1.6.4 "a homogeneous dielectric film" and §7.6.1 for the sum of the multiply
// reflected waves, §14.4 for absorbing films; Heavens, Optical Properties of Thin Solid Films,
// 1955, ch. 4; Byrnes, arXiv:1603.02720, §2):
//
//   r = (r₀₁ + r₁₂ e^{2iδ}) / (1 + r₀₁ r₁₂ e^{2iδ}),   t = t₀₁ t₁₂ e^{iδ} / (1 + r₀₁ r₁₂ e^{2iδ}),
//   δ = 2π d N₁cosθ₁ / λ,
//
// for s and p, with the coefficients and conventions of complex_fresnel.h (e^{-iωt}, N = n + ik
// with k ≥ 0, N cosθ with Im ≥ 0). The film may absorb (k_f > 0) and the substrate may be a
// dielectric or a conductor. The sum is evaluated with its denominators cleared,
// r = (a'b + b'a e^{2iδ}) / (ab + a'b' e^{2iδ}) with a = y₀ + y₁, a' = y₀ − y₁, b = y₁ + y₂,
// b' = y₁ − y₂ (y the admittances of complex_fresnel.h), so R and T cost one real division per
// polarisation.
//
// R = |r|²; T is the Poynting flux into the substrate (complex_fresnel.h): for a lossless stack
// R + T = 1, for an absorbing substrate T is the power it absorbs, and under total internal
// reflection at the substrate T = 0. The film's own absorption is 1 − R − T.
//
// Hard cases, all finite and continuous in every input:
// - thickness 0 gives the bare ambient|substrate interface; a film matching the ambient (or the
//   substrate) index gives the bare interface too, at any thickness;
// - grazing incidence (cos_theta_i = 0) gives R = 1 when there is an interface, R = 0 and T = 1
//   when all indices match the ambient;
// - past the film's critical angle the wave in the film is evanescent (frustrated total internal
//   reflection: tunnelling through a thin low-index gap); at the film's critical angle itself,
//   N₁cosθ₁ = 0 and the Airy sum is 0/0 (r₀₁ = 1, r₁₂ = −1, δ = 0). Where its denominator falls
//   below 1e-3 (double) or 3e-2 (float) of its scale, the same sum is evaluated in the form of the
//   one-layer characteristic matrix (Born & Wolf §1.6.2), whose entries
//   sin δ / (N₁cosθ₁) are written with (e^{2iδ} − 1)/(2iδ) and stay finite at N₁cosθ₁ = 0;
// - thicknesses up to 20 µm and strongly absorbing films: only e^{iδ} with Im δ ≥ 0 appears,
//   which underflows to 0 instead of overflowing.
//
// Precision and cost of each evaluation against a long double one, over ambients, films,
// substrates, thicknesses 0–20 µm, angles up to 90° and the critical angles, are measured by
// bench/optics_precision_bench.cpp (figures in bench/README.md).
//
// Double costs no more than float here (the float path needs double for its divisions and
// square roots anyway, to keep their range), and is far more accurate. The renderer uses
// airy_film_lanes (below): the four hero wavelengths in the four lanes of one evaluation in
// double, dispersive or not, converted to float at the end. The float overloads exist for the
// measurement and for callers that need no better than 1e-4. At a critical angle R and T
// depend on √(N² − n₀² sin²θ₀) of a difference that is 0 up to rounding, so any evaluation from
// rounded inputs differs by ~√ε there.
//
// Usage. One call per wavelength:
//   const PolarizedRT<double> f = airy_film(cos_theta_i, 1.0, {1.33, 0.0}, thickness_nm,
//                                           {1.5, 0.0}, wavelength_nm);
//   float R = float(f.R()), T = float(f.T());
// or the angle- and index-dependent part once and each wavelength for only the phase:
//   const AiryFilm<double> film(cos_theta_i, 1.0, {1.33, 0.0}, {1.5, 0.0});
//   for (int i = 0; i < 4; ++i) R[i] = float(film(thickness_nm, lambda[i]).R());
// or, fastest, all four at once (each lane may have its own indices, angle and thickness):
//   AiryFilmLanesInput in;  // fill in.cos_theta_i[i], in.film_n[i], … for i = 0…3
//   const PolarizedRTLanes f = airy_film_lanes(in);  // f.R_s[i], f.R_p[i], f.T_s[i], f.T_p[i]
#include <complex>

#include "spectra/optics/complex_fresnel.h"

namespace spectra {

// The Airy film with everything that depends only on the angle and the indices computed once:
// N cosθ in the film and substrate, the cleared Fresnel products for s and p. Evaluating a
// (thickness, wavelength) pair then costs one complex exponential and a few products per
// polarisation. Results are those of airy_film() (which is built on it). Cheap to copy.
template <typename Float>
class AiryFilm {
 public:
  using Complex = std::complex<Float>;
  AiryFilm(Float cos_theta_i, Float eta_ambient, Complex film_ior, Complex substrate_ior);

  // R_s, R_p, T_s, T_p at this thickness (nm, ≥ 0) and vacuum wavelength (nm, > 0).
  PolarizedRT<Float> operator()(Float thickness_nm, Float wavelength_nm) const;
  PolarizedAmplitudes<Float> amplitudes(Float thickness_nm, Float wavelength_nm) const;

 private:
  // One polarisation: the Airy sum r = (U + V e^{2iδ}) / (P + Q e^{2iδ}) with the products of the
  // admittances a = y₀ + y₁, a' = y₀ − y₁, b = y₁ + y₂, b' = y₁ − y₂: P = ab, Q = a'b', U = a'b,
  // V = b'a (airy_film.cpp).
  struct Channel {
    Complex P, Q, U, V;
    Float T_numerator;       // 16 y₀ Re(y₂) |y₁|², so that T = T_numerator |e^{iδ}|² / |den|²
    Float near_singular;     // |den|² at or below this is a near 0/0: matrix form instead
    Float y0;                // ambient admittance (real)
    Complex y1, y2;          // film and substrate admittances
    Complex y_s_over_y;      // 1 for s, N_film² for p (characteristic-matrix entries)
  };

  static Channel prepare(Float y0, Complex y1, Complex y2, Complex y_s_over_y);

  Channel s_, p_;
  Complex film_n_cos_;       // N₁cosθ₁, the phase thickness per unit k₀d
  Complex t_p_to_electric_;  // n₀ / N_substrate: the p channel works with the magnetic field
};

extern template class AiryFilm<float>;
extern template class AiryFilm<double>;
extern template class AiryFilm<long double>;

// Film of complex index film_ior and geometric thickness thickness_nm (≥ 0) on a substrate of
// complex index substrate_ior, lit from a real ambient index eta_ambient at cos_theta_i, for the
// vacuum wavelength wavelength_nm (> 0).
PolarizedRT<float> airy_film(float cos_theta_i, float eta_ambient, std::complex<float> film_ior,
                             float thickness_nm, std::complex<float> substrate_ior,
                             float wavelength_nm);
PolarizedRT<double> airy_film(double cos_theta_i, double eta_ambient,
                              std::complex<double> film_ior, double thickness_nm,
                              std::complex<double> substrate_ior, double wavelength_nm);
PolarizedRT<long double> airy_film(long double cos_theta_i, long double eta_ambient,
                                   std::complex<long double> film_ior, long double thickness_nm,
                                   std::complex<long double> substrate_ior,
                                   long double wavelength_nm);

// The complex amplitudes r_s, r_p, t_s, t_p of the same film (t: substrate field over incident
// field, as in complex_fresnel.h).
PolarizedAmplitudes<float> airy_film_amplitudes(float cos_theta_i, float eta_ambient,
                                                std::complex<float> film_ior, float thickness_nm,
                                                std::complex<float> substrate_ior,
                                                float wavelength_nm);
PolarizedAmplitudes<double> airy_film_amplitudes(double cos_theta_i, double eta_ambient,
                                                 std::complex<double> film_ior,
                                                 double thickness_nm,
                                                 std::complex<double> substrate_ior,
                                                 double wavelength_nm);
PolarizedAmplitudes<long double> airy_film_amplitudes(
    long double cos_theta_i, long double eta_ambient, std::complex<long double> film_ior,
    long double thickness_nm, std::complex<long double> substrate_ior, long double wavelength_nm);

// Four films evaluated together, one per SIMD lane: the renderer's four hero wavelengths, each
// with its own indices (a dispersive film or substrate) and, in general, its own angle and
// thickness. Same formulas and hard cases as AiryFilm<double>, in real arithmetic on four
// lanes at once (airy_film.cpp; each complex number is two 4-wide registers, sin, cos and exp are
// 4-wide polynomials, core/src/optics/lanes.h). The rare lanes that need the characteristic-
// matrix form (near the film's critical angle, see above) or a phase beyond 2^50 quarter turns
// (a film index above ~1e12) take the scalar code. Agrees with AiryFilm<double> to 1e-12, plus,
// for thick films near grazing incidence, what a few ulp of phase rounding move there
// (airy_film_lanes_test). The renderer calls the same function with its inputs in registers
// (core/src/optics/airy_film_lanes.h).
constexpr int kAiryLanes = 4;
struct alignas(32) AiryFilmLanesInput {
  double cos_theta_i[kAiryLanes];    // cosine of the incidence angle in the ambient, [0, 1]
  double eta_ambient[kAiryLanes];    // real ambient index (> 0)
  double film_n[kAiryLanes], film_k[kAiryLanes];            // film index n + ik
  double thickness_nm[kAiryLanes];   // ≥ 0
  double substrate_n[kAiryLanes], substrate_k[kAiryLanes];  // substrate index n + ik
  double wavelength_nm[kAiryLanes];  // vacuum wavelength (> 0)
};
struct alignas(32) PolarizedRTLanes {
  double R_s[kAiryLanes], R_p[kAiryLanes], T_s[kAiryLanes], T_p[kAiryLanes];
};
PolarizedRTLanes airy_film_lanes(const AiryFilmLanesInput& in);

// Thin-walled film: the ambient medium on both sides (a soap bubble wall, a free-standing film in
// air). R is what the wall reflects, T what it transmits into the ambient behind it (the
// direction is unchanged, as for any parallel slab); 1 − R − T is absorbed by the film.
PolarizedRT<float> airy_film_thin_walled(float cos_theta_i, float eta_ambient,
                                         std::complex<float> film_ior, float thickness_nm,
                                         float wavelength_nm);
PolarizedRT<double> airy_film_thin_walled(double cos_theta_i, double eta_ambient,
                                          std::complex<double> film_ior, double thickness_nm,
                                          double wavelength_nm);
PolarizedRT<long double> airy_film_thin_walled(long double cos_theta_i, long double eta_ambient,
                                               std::complex<long double> film_ior,
                                               long double thickness_nm,
                                               long double wavelength_nm);

}  // namespace spectra
