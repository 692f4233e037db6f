#pragma once
// `dielectric`: a smooth interface between two dielectrics (glass, water, ...), as Mitsuba 3's
// `dielectric` plugin. Light is reflected with the exact unpolarised Fresnel reflectance R of
// the relative index η = int_ior / ext_ior (fresnel_dielectric) and refracted by Snell's law
// with probability 1 − R. Both sides are handled: the normal points into the exterior, and a
// direction below the surface sees 1/η. Total internal reflection reflects with probability 1.
//
// Two delta lobes: eval and pdf are 0. A sample chooses reflection with probability R (it is the
// same at every wavelength for a constant index) and then carries the weight
// specular_reflectance, or specular_transmittance / η_ti² for refraction, where η_ti = n_t / n_i
// is the index ratio crossed (BsdfSample::eta): radiance is compressed by (n_i/n_t)² when it
// crosses into a denser medium (pbrt-v4 §9.5.2, "Non-Symmetric Scattering and Refraction";
// Veach 1997 §5.2). The integrator follows camera paths, so this is the radiance-mode factor.
//
// Dispersion (our extension): with a wavelength-dependent index each wavelength refracts into a
// different direction, and even the reflectance differs per wavelength, so every sample
// terminates the secondary hero wavelengths (SampledWavelengths::terminate_secondary) and uses
// the hero wavelength's index for the lobe choice and the direction. Secondary channels of the
// weight are then 0.
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
// Absorbing interior (our extension, Beer–Lambert): with sigma_a > 0 the medium on the side
// opposite the normal absorbs, and the path integrator multiplies every segment a path travels
// inside by exp(−sigma_a(λ)·t), t the segment's length in scene units; light that crosses d of
// glass along a straight line keeps exp(−sigma_a·d), so thick glass tints (sigma_a = −ln(τ)/d
// for an internal transmittance τ over a thickness d). The interior is entered and left by
// refraction through this surface (the shape must be closed, normals out); nested absorbing
// shapes are not tracked, and a camera inside one is treated as outside. Applies to `path`
// only; `direct` ignores it. Unlike the index, an absorbing interior does not split the hero
// wavelengths: directions do not depend on σa, only weights do.
//
// Note that Mitsuba's constant "bk7" (1.5046) is not the dispersive "glass:bk7" (SCHOTT N-BK7,
// n_d = 1.5168); see ior.h.
//
//   <bsdf type="dielectric"><string name="int_ior" value="water"/></bsdf>
//   <bsdf type="dielectric"><float name="int_ior" value="1.33"/><float name="ext_ior" value="1"/></bsdf>
//   <bsdf type="dielectric"><string name="int_ior" value="glass:sf11"/></bsdf>
//   <bsdf type="dielectric">  <!-- a Cauchy glass, tinted green-blue: 1.5 /m absorbed in the red -->
//     <spectrum type="cauchy" name="int_ior"><float name="A" value="1.50"/><float name="B" value="4500"/></spectrum>
//     <spectrum name="sigma_a" value="360:0.1, 550:0.1, 650:1.5, 830:1.5"/>
//   </bsdf>
#include <memory>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/optics/fresnel_term.h"
#include "spectra/optics/ior.h"
#include "spectra/scene/scene_description.h"
#include "spectra/color/spectrum.h"

namespace spectra {

// `coating` (fresnel_term.h) replaces the bare Fresnel term and its ambient index replaces
// ext_ior (which may then be null); null keeps the bare interface.
std::unique_ptr<Bsdf> make_dielectric_bsdf(std::shared_ptr<const IorSpectrum> int_ior,
                                           std::shared_ptr<const IorSpectrum> ext_ior,
                                           std::shared_ptr<Spectrum> specular_reflectance,
                                           std::shared_ptr<Spectrum> specular_transmittance,
                                           std::shared_ptr<const FresnelTerm> coating = nullptr,
                                           std::shared_ptr<Spectrum> sigma_a = nullptr);

// Builds the plugin from its scene node; SceneError naming the parameter on bad input. With a
// coating (the node is the base of a `thinfilm` or `multilayer`), an ext_ior on the node is an
// error: the coating's ext_ior is the exterior.
std::unique_ptr<Bsdf> build_dielectric_bsdf(const SceneNode& node,
                                            std::shared_ptr<const FresnelTerm> coating = nullptr);

}  // namespace spectra
