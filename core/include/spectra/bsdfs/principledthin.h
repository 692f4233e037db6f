#pragma once
// `principledthin`: the thin-surface Disney BSDF as Mitsuba 3 implements it
// (src/bsdfs/principledthin.cpp, Mitsuba 3.9; Burley 2015, "Extending the Disney BRDF to a BSDF
// with Integrated Subsurface Scattering", §5.4-5.5): a sheet with no interior, the same from both
// sides (wi is mirrored to the front first), for leaves, paper and fabric. Its lobes, f·|cos θo|,
// with st = spec_trans and dt = diff_trans / 2:
//  - specular reflection (GGX, α from roughness and anisotropic): st F_thin D G / (4 cos θi),
//    F_thin = lerp(F(wi·h, η), Schlick(c_tint R0(η)), spec_tint), F the exact dielectric term;
//  - specular transmission, straight through: the mirror of a microfacet reflection through the
//    sheet (no bending), with α from roughness (0.65 η − 0.35) (Burley 2015, Figure 15):
//    st base_color (1 − F) D G / (4 cos θi);
//  - diffuse, retro-reflection, fake subsurface and sheen as `principled`, times (1 − st)(1 − dt);
//  - Lambertian transmission (1 − st) dt base_color / π |cos θo|.
// h is the half vector of wi and wo mirrored to wi's side. The straight-through lobe counts only
// where wo is behind h (wo·h < 0), as Mitsuba's; that test is not symmetric in wi and wo, so this
// one lobe is not reciprocal (f(wi, wo) ≠ f(wo, wi) near its edge); the others are.
//
// Sampling, as Mitsuba: one lobe by u1 with probabilities proportional to st r_sr / 2, st r_st / 2,
// (1 − st)(1 − dt) r_dr and (1 − st) dt r_dt (the *_sampling_rate parameters); visible normals of
// GGX (Heitz 2018) for the specular lobes, cosine-weighted hemispheres for the diffuse ones. pdf()
// is the mixture and a sample's weight eval/pdf. Spectral as `principled` (principled.h).
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <bsdf type="principledthin">
//     <rgb name="base_color" value="0.7, 0.1, 0.1"/><float name="roughness" value="0.15"/>
//     <float name="spec_trans" value="0.8"/><float name="diff_trans" value="0.3"/>
//     <float name="eta" value="1.33"/>
//   </bsdf>
#include <memory>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/scene/scene_description.h"

namespace spectra {

// Builds the plugin from its scene node; SceneError at the parameter's file:line on bad input.
std::unique_ptr<Bsdf> build_principledthin_bsdf(const SceneNode& node);

}  // namespace spectra
