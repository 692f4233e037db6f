#pragma once
// `roughconductor`: a rough metal, as Mitsuba 3's `roughconductor` plugin. A microfacet BRDF
// (Beckmann by default, as Mitsuba 3, or GGX; microfacet.h)
// (Cook & Torrance 1982; Walter et al. 2007, "Microfacet Models for Refraction through Rough
// Surfaces", eq. 20):
//
//   f(wi, wo) = F(wi·h) D(h) G(wi, wo, h) / (4 |cos θi| |cos θo|),   h = (wi + wo) / ‖wi + wo‖
//
// with D and the separable Smith G of microfacet.h and F the exact unpolarised Fresnel term of
// the complex index n(λ) + i k(λ) at every hero wavelength (fresnel_conductor, Born & Wolf §14.2),
// times `specular_reflectance`. eval returns f |cos θo|. Sampling draws h from the visible normals
// of wi (microfacet.h) and reflects wi about it: pdf(wo) = D_wi(h) / (4 |wo·h|) (Walter 2007 eq. 14),
// so the weight is F G1(wo, h) · specular_reflectance. One-sided like Mitsuba 3 (nothing is
// reflected from behind the normal); wrap it in `twosided` for both sides. A single microfacet
// bounce: the energy of inter-reflections between microfacets is lost. With F = 1 the albedo is
// 0.997 at α = 0.05, 0.948 at α = 0.2, 0.688 at α = 0.5 and exactly 1 − ln 2 = 0.307 at α = 1
// (normal incidence; rough_bsdf_test derives and checks the α = 1 closed form
// E(μ) = 2 (1 − ln 2) / (1 + μ)).
//
// As the base of a `thinfilm` or `multilayer` (a coating, fresnel_term.h), the coating's power
// reflectance R(λ) at the microfacet's angle wi·h replaces F, on the substrate n(λ) + i k(λ) (the
// ideal mirror is n = 0, k = 1); the microfacet geometry, the sampling and the pdf are unchanged.
// The coating's T(λ) is the power absorbed by the metal. A coated base takes no ext_ior: the
// coating's is the exterior (an ext_ior on the base is an error naming it).
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <bsdf type="roughconductor"><string name="material" value="Au"/>
//                               <float name="alpha" value="0.2"/></bsdf>
//   <bsdf type="roughconductor"><string name="material" value="Al"/>
//                               <float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.3"/></bsdf>
//   <bsdf type="thinfilm"><float name="thickness" value="230"/><float name="film_ior" value="2.6"/>
//     <bsdf type="roughconductor"><string name="material" value="Au"/><float name="alpha" value="0.15"/></bsdf>
//   </bsdf>
#include <memory>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/optics/fresnel_term.h"
#include "spectra/optics/microfacet.h"
#include "spectra/scene/scene_description.h"
#include "spectra/color/spectrum.h"

namespace spectra {

// eta and k both null: an ideal mirror microsurface (F = 1). Otherwise both set, with n ≥ 0 and
// k ≥ 0 over 360–830 nm (std::invalid_argument otherwise). `coating` (fresnel_term.h) replaces
// the bare Fresnel term; null keeps the bare interface and its inline code.
std::unique_ptr<Bsdf> make_roughconductor_bsdf(const MicrofacetDistribution& distribution,
                                               std::shared_ptr<Spectrum> eta,
                                               std::shared_ptr<Spectrum> k,
                                               std::shared_ptr<Spectrum> specular_reflectance,
                                               std::shared_ptr<const FresnelTerm> coating = nullptr);

// Builds the plugin from its scene node; SceneError naming the parameter on bad input. With a
// coating (the node is the base of a `thinfilm` or `multilayer`), an ext_ior on the node is an
// error naming its file:line.
std::unique_ptr<Bsdf> build_roughconductor_bsdf(const SceneNode& node,
                                                std::shared_ptr<const FresnelTerm> coating = nullptr);

}  // namespace spectra
