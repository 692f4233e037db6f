#pragma once
// `conductor`: a smooth (perfectly specular) metal, as Mitsuba 3's `conductor` plugin. The
// reflectance is the exact unpolarised Fresnel term of the complex index n(λ) + i k(λ)
// (fresnel_conductor, Born & Wolf §14.2), evaluated at every hero wavelength, times
// `specular_reflectance`. One-sided like Mitsuba 3 (light arriving from behind the normal is not
// reflected); wrap it in `twosided` for both sides. A delta lobe: eval and pdf are 0, sample
// returns the mirror direction with pdf 1 and weight F(λ)·specular_reflectance(λ).
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
// `material` and `eta`/`k` are exclusive. With neither, the defaults eta = 0, k = 1 give R = 1
// exactly, which is how Mitsuba 3 defines material="none". The tabulated indices are linearly
// interpolated in λ and held constant beyond the table ends (the tables stop at 826.6 nm).
//
//   <bsdf type="conductor"><string name="material" value="Au"/></bsdf>
//   <bsdf type="conductor"><spectrum name="eta" value="400:0.2, 700:0.15"/>
//                          <spectrum name="k" value="400:2.0, 700:4.5"/></bsdf>
#include <memory>
#include <string>
#include <vector>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/optics/fresnel_term.h"
#include "spectra/scene/scene_description.h"
#include "spectra/color/spectrum.h"

namespace spectra {

// eta and k both null: an ideal mirror (R = 1). Otherwise both must be set, with n ≥ 0 and k ≥ 0
// over 360–830 nm (throws std::invalid_argument otherwise).
// `coating` (fresnel_term.h) replaces the bare Fresnel term; null keeps the bare interface.
std::unique_ptr<Bsdf> make_conductor_bsdf(std::shared_ptr<Spectrum> eta, std::shared_ptr<Spectrum> k,
                                          std::shared_ptr<Spectrum> specular_reflectance,
                                          std::shared_ptr<const FresnelTerm> coating = nullptr);

// The tabulated complex index of a named metal (Ag, Al, Au or Cu, case
// sensitive as in Mitsuba); throws std::invalid_argument listing the names on an unknown one.
struct ConductorIndex {
  std::shared_ptr<Spectrum> eta, k;
};
ConductorIndex named_conductor_index(const std::string& material);

// Builds the plugin from its scene node; SceneError naming the parameter on bad input.
std::unique_ptr<Bsdf> build_conductor_bsdf(const SceneNode& node,
                                           std::shared_ptr<const FresnelTerm> coating = nullptr);

}  // namespace spectra
