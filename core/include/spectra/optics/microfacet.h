#pragma once
// Microfacet distributions for Mitsuba 3's `roughconductor`, `roughdielectric` and
// `roughplastic`: Beckmann (the scene default, `distribution="beckmann"`, as Mitsuba 3) and GGX
// (Trowbridge–Reitz), isotropic or anisotropic.
//
// Directions and microfacet normals m are in the local shading frame (macro normal +z); the
// roughness `alpha_u` acts along x (the tangent), `alpha_v` along y. With ‖m‖ = 1, m.z > 0 and
// α²tan²θ of a direction v written a2(v) = (αu² v.x² + αv² v.y²) / v.z²:
//
//   GGX       D(m) = 1 / (π αu αv (m.x²/αu² + m.y²/αv² + m.z²)²)
//             Λ(v) = (−1 + √(1 + a2(v))) / 2
//             (Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces",
//             eq. 33-34; anisotropic forms: Heitz 2014, "Understanding the Masking-Shadowing
//             Function in Microfacet-Based BRDFs", JCGT 3(2), eq. 85-86)
//   Beckmann  D(m) = exp(−(m.x²/αu² + m.y²/αv²) / m.z²) / (π αu αv m.z⁴)
//             Λ(v) = (erf(a) − 1) / 2 + exp(−a²) / (2 a √π),  a = 1 / √a2(v)
//             (Walter 2007 eq. 25 and 27; Heitz 2014 eq. 71-72)
//
// Both are normalised so that ∫ D(m) cos θm dωm = 1 (Heitz 2014 eq. 4), and
//   G1(v, m) = χ⁺((v·m)(v.z)) / (1 + Λ(v))        (Smith, Heitz 2014 eq. 43)
//   G(wi, wo, m) = G1(wi, m) G1(wo, m)              (separable, Mitsuba 3's choice; Heitz eq. 98)
//
// Sampling. With sample_visible (the default, as Mitsuba 3) both draw the visible normals of wi
// exactly,
//   D_wi(m) = G1(wi, m) max(0, wi·m) D(m) / cos θi      (Heitz & d'Eon 2014, "Importance Sampling
//   Microfacet-Based BSDFs using the Distribution of Visible Normals", CGF 33(4); Heitz 2018,
//   "Sampling the GGX Distribution of Visible Normals", JCGT 7(4), eq. 1)
// by stretching wi by (αu, αv, 1) to the α = 1 configuration, sampling there and unstretching
// (Heitz & d'Eon 2014; the stretch invariance holds for both). GGX samples the projected visible
// hemisphere (Heitz 2018 §4, Listing 1, written anew). Beckmann samples the slopes: x from its
// marginal (cos θ − x sin θ) e^{−x²} by inverting its CDF with a safeguarded Newton iteration
// (our own, in place of the inversion of W. Jakob 2014, "An Improved Visible Normal Sampling
// Routine for the Beckmann Distribution"), y from its Gaussian conditional by erfinv (Giles
// 2012, "Approximating the erfinv function"); slopes beyond |6| (x) and |3.9| (y) in the α = 1
// configuration, of probability below 1e-7, are not drawn. With sample_visible=false m is drawn
// from D(m) cos θm, by the same routines with wi = +z (D_z(m) = D(m) cos θm since G1(+z) = 1).
//
// All functions take the distribution's "upper" side: callers with wi below the surface mirror
// it to wi.z > 0 first (the microsurface is the same from both sides).
#include <string>

#include "spectra/math/vector.h"

namespace spectra {

enum class MicrofacetType { Ggx, Beckmann };

class MicrofacetDistribution {
 public:
  // alpha_u, alpha_v: finite and ≥ 0 (std::invalid_argument otherwise). Values below 1e-4 are
  // raised to 1e-4, as Mitsuba 3 does, so D stays finite in float.
  MicrofacetDistribution(float alpha_u, float alpha_v, bool sample_visible = true,
                         MicrofacetType type = MicrofacetType::Ggx);

  MicrofacetType type() const { return type_; }
  float alpha_u() const { return alpha_u_; }
  float alpha_v() const { return alpha_v_; }
  bool sample_visible() const { return sample_visible_; }
  // Whether sample() draws from D_wi rather than from D cos θm.
  bool samples_visible_normals() const { return sample_visible_; }
  bool is_isotropic() const { return alpha_u_ == alpha_v_; }

  // Microfacet density per steradian of m; 0 for m.z ≤ 0.
  float D(Vec3 m) const;
  // Smith's auxiliary function for direction v (sign of v.z ignored).
  float lambda(Vec3 v) const;
  // Masking of direction v by microfacets of normal m: 0 when v sees m's back (v·m and v.z of
  // opposite signs), else 1 / (1 + Λ(v)).
  float G1(Vec3 v, Vec3 m) const;
  // Separable masking-shadowing G1(wi, m) G1(wo, m).
  float G(Vec3 wi, Vec3 wo, Vec3 m) const { return G1(wi, m) * G1(wo, m); }

  // Draws m with m.z ≥ 0 (from D_wi when samples_visible_normals(), wi.z > 0 required; else from
  // D(m) cos θm), and its density per steradian of m.
  Vec3 sample(Vec3 wi, Vec2 u) const;
  float pdf(Vec3 wi, Vec3 m) const;

  // The visible-normal density D_wi(m) of Heitz 2018 eq. 1 for wi.z > 0 (0 for m.z ≤ 0 or
  // wi·m ≤ 0), for either distribution.
  float visible_pdf(Vec3 wi, Vec3 m) const;

  std::string to_string() const;

 private:
  Vec3 sample_ggx_visible(Vec3 wi, Vec2 u) const;  // exact sampling of D_wi (Heitz 2018 §4)
  Vec3 sample_beckmann_visible(Vec3 wi, Vec2 u) const;  // exact sampling of D_wi (Heitz & d'Eon 2014)

  float alpha_u_, alpha_v_;
  bool sample_visible_;
  MicrofacetType type_;
};

}  // namespace spectra
