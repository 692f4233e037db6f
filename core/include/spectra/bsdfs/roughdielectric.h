#pragma once
// `roughdielectric`: a rough interface between two dielectrics (frosted glass), as Mitsuba 3's
// `roughdielectric` plugin, after Walter et al. 2007, "Microfacet Models for Refraction through
// Rough Surfaces" (EGSR), with Beckmann (default, as Mitsuba 3) or GGX microfacets
// (microfacet.h). The normal points into the exterior; wi may be on either side, and
// η_rel = n_o / n_i is the index of the side of wo over the side of wi. With the generalized half
// vector (Walter eq. 13 and 16; flipped so that h.z > 0)
//
//   h = ±(wi + wo) / ‖·‖ for reflection,   h = ±(wi + η_rel wo) / ‖·‖ for refraction,
//
// and the D, separable Smith G of microfacet.h and the exact unpolarised dielectric Fresnel F of
// the microfacet (fresnel_dielectric at wi·h), eval returns f |cos θo| with
//
//   reflection:  F D G / (4 |cos θi|)                                       (Walter eq. 20)
//   refraction:  |wi·h| |wo·h| (1 − F) D G / (|cos θi| (wi·h + η_rel wo·h)²)  (Walter eq. 21)
//
// The refraction term is Walter's eq. 21 multiplied by 1/η_rel², the radiance-mode factor of the
// smooth `dielectric` (dielectric.h; Veach 1997 §5.2): camera paths carry radiance, which is
// compressed by (n_i/n_o)² crossing into the denser side. The BSDF so defined obeys
// f(wi, wo) / n_i² = f(wo, wi) / n_o² (Veach 1997 eq. 5.12-5.14), which bsdf_reciprocity_test
// checks.
//
// Sampling: h from the visible normals of wi (microfacet.h; mirrored to the exterior side when wi
// is inside), reflection with probability F(wi·h) else refraction by Snell's law about h. The pdf
// is D_wi(h) F / (4 |wo·h|) or D_wi(h) (1 − F) η_rel² |wo·h| / (wi·h + η_rel wo·h)² (the
// Jacobians of Walter eq. 14 and 17), so the weight is G1(wo, h) · specular_reflectance, or
// G1(wo, h) · specular_transmittance / η_rel². (sample_visible=false: h from
// D(h) cos θh instead, and the weight keeps D G |wi·h| / (|cos θi| pdf(h)) for G1(wo, h).)
// Total internal reflection at a microfacet reflects with probability 1. A single microfacet bounce: the energy of light that would scatter
// again between microfacets is lost. For η = 1.5 at normal incidence R + T is 0.996 (α = 0.2),
// 0.969 (α = 0.5) and 0.895 (α = 1) from outside, 0.955, 0.754 and 0.417 from inside
// (rough_bsdf_test prints and bounds these).
//
// Dispersion (our extension, as `dielectric`): a wavelength-dependent index bends each wavelength
// differently, so eval and sample terminate the secondary hero wavelengths and use the hero
// wavelength's index; the secondary channels are 0. pdf() takes the path's wavelengths and uses
// the hero wavelength's index too, so a sample's pdf and pdf() of its direction agree.
//
// Under a coating (the base of a `thinfilm` or `multilayer`; fresnel_term.h) the coating's R(λ)
// and T(λ) at the microfacet's signed angle wi·h (the stack reversed from inside) replace F and
// 1 − F in both terms above, on the substrate int_ior; the coating's ambient index replaces
// ext_ior (an ext_ior on the base is an error naming it). Half vectors, D, G and the Jacobians
// stay the bare interface's (n sin θ is conserved through parallel layers). Reflection or
// refraction at the sampled microfacet is chosen with reflect_probability of the path's
// wavelengths instead of F, and pdf() uses the same choice with its F replaced by P_r of the
// wavelengths it is given; R + T ≤ 1 per microfacet, the rest is absorbed in the layers. A
// dispersive substrate or ambient terminates the secondary wavelengths
// at every call, as the bare interface does (the refracted half vector depends on λ).
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <bsdf type="roughdielectric"><float name="alpha" value="0.2"/>
//                                <string name="int_ior" value="bk7"/></bsdf>
//   <bsdf type="roughdielectric"><float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.3"/>
//                                <string name="int_ior" value="glass:sf11"/></bsdf>
//   <bsdf type="thinfilm"><float name="thickness" value="350"/><float name="film_ior" value="1.33"/>
//     <bsdf type="roughdielectric"><float name="int_ior" value="1.5"/><float name="alpha" value="0.2"/></bsdf>
//   </bsdf>
#include <memory>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/optics/fresnel_term.h"
#include "spectra/optics/ior.h"
#include "spectra/optics/microfacet.h"
#include "spectra/scene/scene_description.h"
#include "spectra/color/spectrum.h"

namespace spectra {

// `coating` (fresnel_term.h) replaces the bare Fresnel term and its ambient index replaces ext_ior
// (which may then be null); null keeps the bare interface and its inline code.
std::unique_ptr<Bsdf> make_roughdielectric_bsdf(const MicrofacetDistribution& distribution,
                                                std::shared_ptr<const IorSpectrum> int_ior,
                                                std::shared_ptr<const IorSpectrum> ext_ior,
                                                std::shared_ptr<Spectrum> specular_reflectance,
                                                std::shared_ptr<Spectrum> specular_transmittance,
                                                std::shared_ptr<const FresnelTerm> coating = nullptr);

// Builds the plugin from its scene node; SceneError naming the parameter on bad input. With a
// coating (the node is the base of a `thinfilm` or `multilayer`), an ext_ior on the node is an
// error: the coating's ext_ior is the exterior.
std::unique_ptr<Bsdf> build_roughdielectric_bsdf(const SceneNode& node,
                                                 std::shared_ptr<const FresnelTerm> coating = nullptr);

}  // namespace spectra
