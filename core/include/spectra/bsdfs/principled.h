#pragma once
// `principled`: the Disney principled BSDF as Mitsuba 3 implements it (src/bsdfs/principled.cpp
// and principledhelpers.h, Mitsuba 3.9), after Burley 2012, "Physically Based Shading at Disney"
// and Burley 2015, "Extending the Disney BRDF to a BSDF with Integrated Subsurface Scattering".
// It is what Blender's Mitsuba add-on writes for a Principled BSDF node. Its lobes, with
// brdf = (1 − metallic)(1 − spec_trans) and bsdf = (1 − metallic) spec_trans, f·|cos θo|:
//  - main specular reflection (GGX, α from roughness and anisotropic: Burley 2012 §B.2), front and
//    back side: F_p D G / (4 |cos θi|) with, from the front,
//      F_p = (1 − metallic)(1 − spec_tint) F(wi·h, η)
//          + metallic · Schlick(base_color) + (1 − metallic) spec_tint · Schlick(c_tint R0(η)),
//    F the exact dielectric Fresnel term, Schlick(R0) = R0 + (1 − R0)(1 − cos)⁵ and c_tint the
//    base colour over its luminance; from the back, F_p = bsdf · F;
//  - main specular transmission (when spec_trans > 0), Walter et al. 2007 eq. 21 in radiance
//    units: √base_color · bsdf · (1 − F) D G |wi·h| |wo·h| / (|cos θi| (wi·h + η' wo·h)²);
//  - clearcoat (front): ¼ clearcoat · Schlick(0.04) · D_GTR1(h) · G(α = 0.25) · |cos θo|, GTR1
//    with α = lerp(0.1, 0.001, clearcoat_gloss). Mitsuba's form has no 1/(4 cos θi cos θo) (its
//    masking terms are G1, not Disney's G1/(2 cos θ)), so it is four times Disney's at normal
//    incidence; we keep Mitsuba's so that images agree;
//  - diffuse with retro-reflection and fake subsurface (front, Burley 2015 eq. 4-5): brdf ·
//    base_color/π · disney_diffuse · |cos θo|, plus sheen (1 − metallic) sheen lerp(1, c_tint,
//    sheen_tint) (1 − cos θd)⁵ |cos θo|.
// h is the half vector of wi and wo (of wi and η' wo in refraction, η' = η from the front, 1/η
// from the back), oriented outwards. η comes from `eta` or from `specular`,
// η = 2 / (1 − √(0.08 specular)) − 1 (specular 0.5 gives 1.5), never both, as Mitsuba.
//
// Sampling, as Mitsuba: one lobe by u1 with probabilities proportional to, from the front,
// diffuse brdf·r_d, clearcoat ¼ clearcoat·r_c, specular transmission r_s·bsdf·(1 − F(m)) and
// specular reflection r_s·(1 − bsdf (1 − F(m))) (the r are the *_sampling_rate parameters, m the
// visible normal drawn from wi, Heitz 2018); from the back, reflection F(m) and transmission
// 1 − F(m). Diffuse is cosine-weighted, clearcoat draws m from D_GTR1 cos θm. pdf() is the
// mixture and a sample's weight eval/pdf. Mitsuba's pdf() is non-zero from the back of an opaque
// principled (spec_trans = 0), where its sampler fails; ours is 0 there, as its sampler.
//
// Spectral: base_color is a reflectance spectrum (an rgb is upsampled, Jakob & Hanika 2019, as
// for `diffuse`); the weights are scalars (a texture's eval_float). c_tint divides by the
// luminance Y of base_color at the hit (Texture::eval_float), as Mitsuba's RGB variants do. Its
// spectral variants divide by mean_k ȳ(λk) base(λk) over the path's wavelengths, without their
// pdf (mitsuba.luminance in 3.9.1 gives 0.24 for a white spectrum at 400, 500, 600, 700 nm), so
// their spec_tint and sheen_tint are a few times stronger and vary per path; we do not copy that.
//
// A `thinfilm` may lie on it (thinfilm.h): the film between the coating's ambient and the
// substrate η·n_ambient replaces F(wi·h) by its R(λ) and 1 − F by its T(λ) in the two main
// specular lobes, and the lobe choice between them uses reflect_probability (fresnel_term.h).
// The Schlick terms (metallic, spec_tint), the clearcoat and the diffuse lobe are unchanged.
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
// With eta = 1 (or specular = 0) and spec_trans > 0, η becomes 1.001 (specular 0.001), as
// Mitsuba: a transmission lobe needs a refraction.
//
//   <bsdf type="principled">
//     <rgb name="base_color" value="0.8, 0.2, 0.1"/><float name="metallic" value="0.7"/>
//     <float name="roughness" value="0.2"/><float name="clearcoat" value="0.6"/>
//   </bsdf>
#include <memory>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/optics/fresnel_term.h"
#include "spectra/scene/scene_description.h"

namespace spectra {

// Builds the plugin from its scene node; SceneError at the parameter's file:line on bad input.
// `coating` (may be null: the bare interface) replaces the dielectric Fresnel term of the main
// specular lobes, as above.
std::unique_ptr<Bsdf> build_principled_bsdf(const SceneNode& node, std::shared_ptr<const FresnelTerm> coating = nullptr);

}  // namespace spectra
