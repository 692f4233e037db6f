#pragma once
// `plastic`: a smooth dielectric coating over a Lambertian base, with the internal scattering
// between them summed in closed form, as Mitsuba 3's `plastic` plugin (src/bsdfs/plastic.cpp).
// Light from outside (the front side only; nothing from behind, as Mitsuba) is
//  - reflected in the mirror direction with the exact unpolarised Fresnel reflectance
//    F(θi) = fresnel_dielectric(cos θi, η), η = int_ior / ext_ior, times specular_reflectance;
//  - or refracted in (1 − F(θi)), scattered by the base of albedo ρ, and bounced between the base
//    and the inside of the coating until it leaves through the coating at θo with 1 − F(θo).
//    The fraction the coating sends back down from a Lambertian base is the diffuse Fresnel
//    reflectance F_dr of the inside (the cosine-weighted hemispherical average of F, Fresnel's
//    reflectance seen from the denser side). Summing ρ F_dr, (ρ F_dr)², ... gives
//      f_diffuse(wi, wo) cos θo = ρ / (1 − ρ F_dr) · (1 − F(θi)) (1 − F(θo)) / η² · cos θo / π
//    (the 1/η² is the radiance compression of leaving the denser medium: Veach 1997 §5.2).
//    With nonlinear=false (the default, as Mitsuba) the denominator is 1 − F_dr, which keeps a
//    texture's colours ("no colour shift"); nonlinear=true uses 1 − ρ F_dr, the physical sum,
//    which darkens and saturates coloured bases.
//
// F_dr is Mitsuba's approximation, fresnel_diffuse_reflectance(1/η) below (a polynomial fit, not
// the integral), so a white base is energy conserving only up to the fit's error: with the exact
// F_dr, 1 − F_dr(inside) = (1 − F_dr(outside)) / η² (reciprocity of the interface), and the
// albedo F(θi) + (1 − F(θi)) (1 − F_dr,ext) / (η² (1 − F_dr,int)) is exactly 1 (the test checks
// both, and the size of the fit's deviation).
//
// Sampling, as Mitsuba: the lobe is chosen with P_specular = F w / (F w + (1 − F)(1 − w)), where
// w = s / (d + s) steers samples by the specular and diffuse reflectances (s = 1 when
// specular_reflectance is not given). Mitsuba takes d and s as the textures' means over the
// surface; we take their luminance at the hit (eval_float), which is the same number for a uniform
// reflectance and follows a bitmap's local value; only the variance depends on w. The diffuse lobe
// is sampled cosine-weighted; eval and pdf give the diffuse lobe only (the mirror is a delta).
//
// Indices are constant: a dispersive "glass:<name>" index is refused (SceneError), since
// Mitsuba's model has one η. The relative index must lie in [0.1, 3]: the fits for F_dr are
// validated to η ≈ 2–10 (see below) and the Egan–Hilgeman fit exceeds 1 above η ≈ 3.9, which
// would give a negative diffuse term.
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <bsdf type="plastic">
//     <rgb name="diffuse_reflectance" value="0.1, 0.27, 0.36"/>
//     <float name="int_ior" value="1.9"/>
//   </bsdf>
//   <bsdf type="plastic"><texture type="bitmap" name="diffuse_reflectance">
//     <string name="filename" value="wood.png"/></texture><boolean name="nonlinear" value="true"/></bsdf>
#include <memory>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/scene/scene_description.h"
#include "spectra/textures/texture.h"

namespace spectra {

// The diffuse Fresnel reflectance F_dr(η): the fraction of light arriving from a Lambertian
// distribution (radiance uniform over the hemisphere) that a smooth interface of relative index
// η = n_t / n_i reflects, 2 ∫₀¹ F(μ, η) μ dμ, by the fits Mitsuba 3 uses
// (include/mitsuba/render/fresnel.h, fresnel_diffuse_reflectance):
//  - η < 1 (from the dense side): the fit of Egan & Hilgeman (Mitsuba cites it as 1973; W. G.
//    Egan, T. W. Hilgeman, "Optical Properties of Inhomogeneous Materials", Academic Press 1979),
//    F_dr = −1.4399 η² + 0.7099 η + 0.6681 + 0.0636 / η, the form Jensen et al. 2001 ("A
//    Practical Model for Subsurface Light Transport", §2.2) use with their η = 1/η here; Mitsuba
//    quotes 0.1 % relative error for 1/η in 1–1.5, 0.6 % in 1.5–2, 9.5 % in 2–5;
//  - η ≥ 1: d'Eon & Irving 2011 ("A quantized-diffusion model for rendering translucent
//    materials", SIGGRAPH 2011, §5), a quintic in 1/η: 0.919317 − 3.4793 x + 6.75335 x²
//    − 7.80989 x³ + 4.98554 x⁴ − 1.36881 x⁵, x = 1/η; 0.1 % for η in 1–2, 0.2 % to 10.
// The test compares both with the integral.
double fresnel_diffuse_reflectance(double eta);

// Relative index limits of plastic and roughplastic (see above).
constexpr double kPlasticMinEta = 0.1;
constexpr double kPlasticMaxEta = 3.0;

// eta = int_ior / ext_ior in [kPlasticMinEta, kPlasticMaxEta]; diffuse_reflectance required;
// specular_reflectance may be null (a factor of 1, and s = 1 in the sampling weight, as Mitsuba).
// Throws std::invalid_argument naming the parameter otherwise.
std::unique_ptr<Bsdf> make_plastic_bsdf(float eta, std::shared_ptr<const Texture> diffuse_reflectance,
                                        std::shared_ptr<const Texture> specular_reflectance,
                                        bool nonlinear);

// Builds the plugin from its scene node; SceneError at the parameter's file:line on bad input.
std::unique_ptr<Bsdf> build_plastic_bsdf(const SceneNode& node);

}  // namespace spectra
