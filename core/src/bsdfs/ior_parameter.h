#pragma once
// Reads an `int_ior` / `ext_ior` scene parameter, shared by the dielectric-interface BSDFs
// (`dielectric`, `roughdielectric`, ...). Accepted forms, as Mitsuba 3 plus our extension:
//   a float or integer            <float name="int_ior" value="1.33"/>
//   a Mitsuba name                <string name="int_ior" value="water"/>   (named_constant_ior)
//   "glass:<name>" (dispersive)   <string name="int_ior" value="glass:sf11"/> (make_named_glass)
//   a uniform <spectrum>          <spectrum name="int_ior" value="1.5"/>
//   a tabulated <spectrum>        <spectrum name="int_ior" value="400:1.53, 500:1.52, 700:1.51"/>
//   a nested dispersive spectrum  <spectrum type="sellmeier" name="int_ior"> B1..C3 </spectrum>,
//                                 type="cauchy" (A, B in nm²), type="irregular" (wavelengths/values)
// (the nested forms and their parameter tables: ior_spectrum_node.h).
// A missing parameter gives the constant `default_eta`. Any other form, or an index that is not
// finite and positive, is a SceneError naming the node, the parameter and the reason.
#include <memory>
#include <string>
#include <vector>

#include "spectra/optics/ior.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/color/sampled_wavelengths.h"
#include "spectra/scene/scene_description.h"

namespace spectra {

std::shared_ptr<const IorSpectrum> ior_parameter(const SceneNode& node, const std::string& name,
                                                 double default_eta);

// A coated base takes its exterior index from the coating (FresnelTerm::ambient_ior): an `ext_ior`
// on the base node is a SceneError saying where the index belongs.
void reject_coated_ext_ior(const SceneNode& node);

// The `ext_ior` of a dielectric interface: ior_parameter(node, "ext_ior", default_eta) on a bare
// base; null under a coating (`coated`), after reject_coated_ext_ior.
std::shared_ptr<const IorSpectrum> ext_ior_parameter(const SceneNode& node, bool coated, double default_eta);

// The index at each hero wavelength of `w`, rounded to float as a SampledSpectrum holds it: what
// a coating term or the lanes get for a dispersive medium.
inline SampledSpectrum sample_eta(const IorSpectrum& ior, const SampledWavelengths& w) {
  SampledSpectrum s;
  for (int i = 0; i < kNumWavelengths; ++i) s[i] = float(ior.eta(w.lambda_nm(i)));
  return s;
}

// The forms ior_parameter reads, for the parameter tables (plugin_registry.h).
std::string ior_forms();
// int_ior, ext_ior, specular_reflectance and specular_transmittance of the dielectric plugins.
std::vector<ParameterDoc> dielectric_interface_docs(const std::string& transmittance_meaning);

}  // namespace spectra
