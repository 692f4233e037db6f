#pragma once
// What `thinfilm` and `multilayer` share: a coating (a FresnelTerm, fresnel_term.h) applied to a
// nested base BSDF, or to nothing at all (thin_walled=true, a free-standing film such as a soap
// bubble).
#include <memory>
#include <string>
#include <vector>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/optics/fresnel_term.h"
#include "spectra/scene/scene_description.h"

namespace spectra {

// A free-standing coating in its ambient medium on both sides. Light is reflected (mirror
// direction) or transmitted straight through (wo = −wi: the two faces are parallel and the medium
// on both sides is the same, so n sin θ gives back the incident angle), with R(λ) and T(λ) of the
// term for a substrate equal to the ambient medium. Neither direction depends on the wavelength, so
// no sample ever terminates the secondary wavelengths, whatever the dispersion of the layers. The
// lobe is chosen with reflect_probability (fresnel_term.h). Light from behind (cos θi < 0) sees
// the layers in reverse order, which matters only for absorbing, asymmetric stacks.
std::unique_ptr<Bsdf> make_thin_walled_bsdf(std::shared_ptr<const FresnelTerm> term, std::string label);

// The base of a coating node: `bases` are the node's nested bsdfs that are not layers. Exactly
// one of thin_walled=true and a single base must be given; the base must be `dielectric` or
// `conductor` (or `roughdielectric` / `roughconductor` / `principled`) and is built with `term` replacing its
// Fresnel term. SceneError naming the file:line and the parameter otherwise.
std::unique_ptr<Bsdf> build_coated_base(const SceneNode& node,
                                        const std::vector<std::shared_ptr<SceneNode>>& bases,
                                        std::shared_ptr<const FresnelTerm> term, const std::string& label);

}  // namespace spectra
