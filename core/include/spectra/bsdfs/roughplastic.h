#pragma once
// `roughplastic`: a rough dielectric coating over a Lambertian base, as Mitsuba 3's
// `roughplastic` plugin (src/bsdfs/roughplastic.cpp); the rough counterpart of `plastic`
// (plastic.h), which it approaches as alpha → 0. Beckmann microfacets by default, as Mitsuba 3,
// or GGX (microfacet.h). Front side only, as Mitsuba. Two lobes:
//  - glossy reflection off the coating's microfacets (Walter et al. 2007, "Microfacet Models for
//    Refraction through Rough Surfaces", eq. 20):
//      f_s(wi, wo) cos θo = F(wi·h, η) D(h) G(wi, wo, h) / (4 cos θi) × specular_reflectance,
//    h = normalize(wi + wo), F = fresnel_dielectric, η = int_ior / ext_ior;
//  - the internally scattered light, as plastic's with the rough coating's directional
//    transmittance T(μ) in place of 1 − F(μ) and its internal diffuse reflectance R_int in place
//    of F_dr:
//      f_d(wi, wo) cos θo = ρ / (1 − R_int) · T(cos θi) T(cos θo) / η² · cos θo / π
//    (1 − ρ R_int with nonlinear=true).
//
// T and R_int are precomputed when the material is built, with Mitsuba 3's definitions
// (eval_transmittance and eval_reflectance in include/mitsuba/render/microfacet.h, and
// roughplastic's parameters_changed): for wi = (√(1 − μ²), 0, μ) at 64 cosines μ_j = j/63
// (raised to 1e-6),
//      T(μ) = E_m[(1 − F(wi·m, η)) G1(wt, m)],   wt = wi refracted through m (if below),
//      R(μ) = E_m[F(wi·m, 1/η) G1(wr, m)],       wr = wi reflected by m (if above), from inside,
// expectations over the visible normals m ~ D_wi (Heitz 2018, eq. 1), i.e. the single-scattering
// directional albedo of the rough interface's transmission and (internal) reflection lobes; and
//      R_int = 2 · mean_j(μ_j R(μ_j)),
// Mitsuba's discretisation of the cosine-weighted hemispherical average 2∫R(μ)μ dμ. T(μ) is
// interpolated linearly between the nodes. (The mean over 64 equispaced nodes with both ends is
// 1.5 % below the integral for a smooth coating of η = 1.5: the test measures it. We keep
// Mitsuba's rule so that renders agree with Mitsuba's.) The expectations are tensor Gauss–Legendre rules on the unit
// square of the exact visible-normal sampler of microfacet.h (GGX or Beckmann), as Mitsuba (32²
// nodes for η > 1 and 128² for η < 1). Against an independent integral over the normals
// (plastic_bsdf_test) the rules are within 7e-4 for α ≤ 0.7. The tables always use visible normals, as Mitsuba's:
// sample_visible only changes how the glossy lobe is sampled.
//
// Sampling, as Mitsuba: the glossy lobe is chosen with P = (1 − T(μi)) w / ((1 − T(μi)) w +
// T(μi)(1 − w)), w = s / (d + s) from the reflectances as in plastic (their luminance at the hit);
// the glossy lobe draws m from microfacet.h's sampler (visible normals, or D(m) cos θm) and
// reflects wi; the diffuse lobe is cosine-weighted. pdf is the mixture, and a sample's weight is
// eval / pdf (one-sample MIS between the lobes).
//
// The index is constant (a dispersive index is refused, SceneError), η must differ from 1 and lie
// in [0.1, 3] (plastic.h). Mitsuba refuses anisotropic roughness here, and so do we.
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <bsdf type="roughplastic">
//     <float name="alpha" value="0.1"/><float name="int_ior" value="1.5"/>
//     <rgb name="diffuse_reflectance" value="0.1, 0.27, 0.36"/>
//   </bsdf>
//   <bsdf type="roughplastic">
//     <string name="distribution" value="ggx"/><float name="alpha" value="0.3"/>
//     <boolean name="nonlinear" value="true"/>
//     <texture name="diffuse_reflectance" type="bitmap"><string name="filename" value="wood.jpg"/></texture>
//   </bsdf>
#include <memory>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/optics/microfacet.h"
#include "spectra/scene/scene_description.h"
#include "spectra/textures/texture.h"

namespace spectra {

// eta in [kPlasticMinEta, kPlasticMaxEta] and ≠ 1, an isotropic distribution, diffuse_reflectance
// required, specular_reflectance may be null (a factor of 1). std::invalid_argument otherwise.
std::unique_ptr<Bsdf> make_roughplastic_bsdf(float eta, const MicrofacetDistribution& distribution,
                                             std::shared_ptr<const Texture> diffuse_reflectance,
                                             std::shared_ptr<const Texture> specular_reflectance,
                                             bool nonlinear);

// Builds the plugin from its scene node; SceneError at the parameter's file:line on bad input.
std::unique_ptr<Bsdf> build_roughplastic_bsdf(const SceneNode& node);

}  // namespace spectra
