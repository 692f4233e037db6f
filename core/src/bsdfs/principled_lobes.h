#pragma once
// The pieces of the Disney principled model (Burley 2012, "Physically Based Shading at Disney";
// Burley 2015, "Extending the Disney BRDF to a BSDF with Integrated Subsurface Scattering") that
// `principled` and `principledthin` share, with Mitsuba 3's choices where the papers leave room
// (its src/bsdfs/principledhelpers.h), so that our images match Mitsuba's. Internal to core.
#include <utility>

#include "spectra/color/sampled_spectrum.h"
#include "spectra/math/vector.h"

namespace spectra::principled {

// Schlick's weight (1 − cos θ)⁵, cos θ clamped to [0, 1] (Schlick 1994, "An Inexpensive BRDF
// Model for Physically-based Rendering", eq. 15).
float schlick_weight(float cos_theta);

// The weight w of Schlick's approximation F = R0 + (1 − R0) w at the signed cosine cos θi of a
// relative index eta: w of |cos θi| when the light goes into the denser medium, else w of the
// refracted cosine (0 under total internal reflection gives w = 1), as Mitsuba's calc_schlick.
float schlick_fresnel_weight(float cos_theta_i, float eta);
inline float schlick_fresnel(float r0, float weight) { return r0 + (1.0f - r0) * weight; }
inline SampledSpectrum schlick_fresnel(const SampledSpectrum& r0, float weight) {
  return r0 + (SampledSpectrum(1.0f) - r0) * weight;
}
// Reflectance at normal incidence of a relative index eta, ((η − 1)/(η + 1))².
float schlick_r0(float eta);

// The base colour over its luminance Y (white where Y is 0): the hue that spec_tint and
// sheen_tint blend in (Burley 2012 §B.1, C_tint).
SampledSpectrum tint_colour(const SampledSpectrum& base_color, float luminance);
// The sheen's colour lerp(1, c_tint, sheen_tint).
SampledSpectrum sheen_colour(float sheen_tint, const SampledSpectrum& c_tint);

// GGX roughnesses (αx, αy) from Disney's roughness and anisotropic (Burley 2012, §B.2:
// α = roughness², aspect = √(1 − 0.9 anisotropic), αx = α/aspect, αy = α·aspect), each at least
// 0.001 as Mitsuba.
std::pair<float, float> ggx_alphas(float roughness, float anisotropic);

// GTR1 ("generalized Trowbridge-Reitz" with γ = 1, Burley 2012 §B.2 eq. 4), the clearcoat's
// normal distribution: D(m) = (α² − 1) / (π ln α² (1 + (α² − 1) cos²θm)), normalised so that
// ∫ D cos θm dω = 1, sampled from D cos θm by inverting its CDF in cos²θm.
class Gtr1 {
 public:
  explicit Gtr1(float alpha);
  float D(Vec3 m) const;
  float pdf(Vec3 m) const;  // of sample(), per steradian of m
  Vec3 sample(Vec2 u) const;

 private:
  float alpha2_minus_1_, log_alpha2_, norm_;
};

// The clearcoat's separable masking G1(wi) G1(wo) of GGX with a fixed α = 0.25 (Burley 2012
// §B.2), each 2 / (1 + √(1 + α² tan²θ)), 0 when the direction sees the back of m.
float clearcoat_G(Vec3 wi, Vec3 wo, Vec3 m);

// Whether the microfacet m (oriented to the outside) is seen from the front by wi and by wo in
// reflection (both on wi's side of m) or in refraction (wo on the other side), m flipped to wi's
// side of the macrosurface first (Mitsuba's mac_mic_compatibility).
bool microfacet_reflects(Vec3 m, Vec3 wi, Vec3 wo);
bool microfacet_refracts(Vec3 m, Vec3 wi, Vec3 wo);

// The diffuse, retro-reflection and fake-subsurface factor of Burley 2015 (§5.3, eq. 4 and 5;
// the subsurface blend of Burley 2012 §5.3) for |cos θi|, |cos θo| and cos θd = wo·h: the Lambert
// part (1 − F_i/2)(1 − F_o/2) plus R_R (F_i + F_o + F_i F_o (R_R − 1)), R_R = 2 roughness cos²θd,
// blended towards 1.25 (F_ss (1/(cos θi + cos θo) − 0.5) + 0.5) by `flatness`. Multiply by
// base_color / π for f.
float disney_diffuse(float cos_i, float cos_o, float cos_d, float roughness, float flatness);

}  // namespace spectra::principled
