#pragma once
// `thinfilm`: one thin film of thickness d over a base BSDF, or free-standing (a soap bubble).
// The film's reflectance and transmittance are the exact Airy sum of every internal reflection,
// with the phase of each Fresnel coefficient (airy_film, airy_film.h: Born & Wolf, Principles of
// Optics, §1.6.4 and §14.4), for s and p, averaged for unpolarised light, at each hero wavelength.
// They replace the base's bare Fresnel term (fresnel_term.h); the base keeps its directions.
//
// Base (exactly one of the two):
//  - a nested `dielectric`, `conductor`, `roughdielectric`, `roughconductor` or `principled`
//    (principled.h says which of its lobes the film changes): the film lies on
//    its surface, between ext_ior and the base's int_ior (or eta + ik). The base must not set its
//    own ext_ior. A dielectric base is two-sided: light from inside the substrate sees the film in
//    reverse order (substrate | film | ext). A conductor base is one-sided. On a rough base the
//    film follows the microsurface: its R and T are taken at each microfacet's angle wi·h, and
//    the rough base chooses between reflection and refraction at the microfacet with the lobe
//    probability below (roughdielectric.h, roughconductor.h).
//  - thin_walled=true with no child: ext_ior on both sides; light is reflected or transmitted
//    straight through (a bubble wall, whose two faces are parallel). No refraction, no bending.
//
// Energy: R + T + A = 1 at every wavelength, A the film's absorption (0 for film_k = 0). A sample
// chooses reflection with probability P = ½ R̄/(R̄ + T̄) + ¼ (reflect_probability, fresnel_term.h:
// means over the hero wavelengths, mixed with an even choice so that the faint reflection of a
// film is not starved of samples) and each wavelength carries R(λ)/P or T(λ)/(1 − P), so the
// estimator is unbiased per wavelength.
//
// Spectral sampling: all four hero wavelengths are kept, even for a dispersive film_ior: the film
// changes how much is reflected at each wavelength, not where it goes (n sin θ is conserved across
// parallel layers, so the directions are those of the bare base interface). Only a refraction into
// a dispersive base (int_ior="glass:...") terminates the secondary wavelengths, as the bare base
// does; a reflection never does, and a thin-walled film never does. A dispersive `roughdielectric`
// base terminates them at every reflection and refraction, as the bare one does.
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
// Cost: a scene without a thinfilm never runs film optics (the bases hold a null term). A film
// costs one airy_film_lanes per sample, all four hero wavelengths at once (airy_film.h;
// bench/thinfilm_bench.cpp compares it with a dielectric).
//
//   <bsdf type="thinfilm"><boolean name="thin_walled" value="true"/>
//     <float name="thickness" value="500"/><float name="film_ior" value="1.33"/></bsdf>
//   <bsdf type="thinfilm"><float name="thickness" value="120"/><float name="film_ior" value="1.45"/>
//     <bsdf type="conductor"><string name="material" value="Au"/></bsdf></bsdf>
//   <bsdf type="thinfilm"><float name="thickness" value="230"/><float name="film_ior" value="2.6"/>
//     <bsdf type="roughconductor"><string name="material" value="Au"/>
//       <string name="distribution" value="ggx"/><float name="alpha" value="0.15"/></bsdf></bsdf>
//   <bsdf type="thinfilm"><texture name="thickness" type="bubble_thickness"/>
//     <boolean name="thin_walled" value="true"/></bsdf>
#include <memory>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/optics/fresnel_term.h"
#include "spectra/optics/ior.h"
#include "spectra/scene/scene_description.h"
#include "spectra/color/spectrum.h"

namespace spectra {

class Texture;

// The Airy-sum Fresnel term of one film, for use as a coating of any base. `thickness_texture`
// (eval_float, nm) overrides thickness_nm when set. Throws std::invalid_argument naming the
// parameter on bad input (thickness outside [0, 20000] nm or NaN, film_k < 0, missing indices).
std::shared_ptr<const FresnelTerm> make_thin_film_term(std::shared_ptr<const IorSpectrum> ext_ior,
                                                       std::shared_ptr<const IorSpectrum> film_ior,
                                                       std::shared_ptr<Spectrum> film_k, float thickness_nm,
                                                       std::shared_ptr<const Texture> thickness_texture = nullptr);

// Builds the plugin from its scene node; SceneError naming file:line and the parameter on bad
// input. A `thickness` texture is read with float_texture (spectrum_property.h), in nm.
std::unique_ptr<Bsdf> build_thinfilm_bsdf(const SceneNode& node);

}  // namespace spectra
