#pragma once
// `thindielectric`: a thin, lossless dielectric slab (a window pane, a soap-free bubble wall), as
// Mitsuba 3's `thindielectric` plugin. The slab is modelled as a single surface: light either
// reflects specularly or passes straight through with no refraction (the two parallel interfaces
// undo each other's bending, and the lateral offset of a thin slab is neglected). Both sides of the
// surface behave the same.
//
// Reflectance of the slab. With R the Fresnel reflectance of one interface at the incidence angle
// (fresnel_dielectric, unpolarised) and T = 1 − R, the light bouncing back and forth inside the
// slab adds up incoherently (no interference: the slab is thick compared with the coherence
// length, unlike `thinfilm`) to the geometric series
//   R' = R + T² R Σₖ (R²)ᵏ = R + T² R / (1 − R²) = 2R / (1 + R),   T' = 1 − R' = (1 − R) / (1 + R)
// (Born & Wolf, Principles of Optics, §1.6 for the interface; the incoherent pile-of-plates sum
// is Stokes 1862). As Mitsuba (src/bsdfs/thindielectric.cpp), the series is summed for the
// unpolarised R; summing R_s and R_p separately and then averaging would give slightly more
// reflection at oblique incidence (identical at normal incidence), but would not match Mitsuba.
//
// Sampling: reflection with probability P = mean of R'(λ) over the path's live hero wavelengths,
// transmission with 1 − P; the weights are R'(λ)/P · specular_reflectance(λ) and
// (1 − R'(λ))/(1 − P) · specular_transmittance(λ), both at most N (= 4) because P is a mean. With a
// constant index R' is the same at every wavelength and the weights are the factors alone.
//
// Dispersion does NOT terminate the secondary wavelengths here: the directions (mirror and
// straight through) do not depend on λ, only R'(λ) does, and the per-wavelength weights above
// carry that exactly. A dispersive `int_ior` therefore costs nothing in colour noise.
//
// Absorption inside the slab is not modelled (`sigma_a` is a `dielectric` parameter only): a
// thin pane has no interior path length to attenuate over.
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <bsdf type="thindielectric"><string name="int_ior" value="glass:bk7"/></bsdf>
//   <bsdf type="thindielectric">
//     <!-- passes 570-600 nm only: a tabulated spectrum is 0 outside its samples -->
//     <spectrum name="specular_transmittance" value="570:1, 600:1"/>
//   </bsdf>
#include <memory>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/optics/ior.h"
#include "spectra/scene/scene_description.h"
#include "spectra/color/spectrum.h"

namespace spectra {

// Null spectra mean 1.
std::unique_ptr<Bsdf> make_thindielectric_bsdf(std::shared_ptr<const IorSpectrum> int_ior,
                                               std::shared_ptr<const IorSpectrum> ext_ior,
                                               std::shared_ptr<Spectrum> specular_reflectance,
                                               std::shared_ptr<Spectrum> specular_transmittance);

// Builds the plugin from its scene node; SceneError naming the parameter on bad input.
std::unique_ptr<Bsdf> build_thindielectric_bsdf(const SceneNode& node);

// R' = 2R / (1 + R): the reflectance of a thin slab of relative index eta at |cos θi|, all
// internal bounces summed.
float thin_slab_reflectance(float abs_cos_theta_i, float eta);

}  // namespace spectra
