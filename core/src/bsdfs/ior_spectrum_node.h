#pragma once
// Dispersive indices of refraction written in a scene: the nested spectrum plugins an `int_ior` /
// `ext_ior` parameter accepts (read through ior_parameter.h), and tabulated indices. Each returns
// an IorSpectrum (ior.h); every bad value is a SceneError at the file:line of the offending
// parameter, naming the parent's parameter and the coefficient (e.g. "C2 ... puts a pole at
// 400 nm, inside the rendered range").
//
// `sellmeier`: n²(λ) = 1 + Σᵢ Bᵢ λ² / (λ² − Cᵢ), λ in µm (Sellmeier 1871; the form of glass
// catalogues such as SCHOTT's). Terms i = 1..8; term 1 is required, any other term is optional
// but needs both its B and its C.
//
// | parameter | type  | default  | meaning                                                       |
// |-----------|-------|----------|---------------------------------------------------------------|
// | B1, B2, ... | float | (B1 required) | oscillator strengths, ≥ 0, dimensionless               |
// | C1, C2, ... | float | (C1 required) | squared resonance wavelengths in µm², ≥ 0; √Cᵢ must lie outside 360–830 nm |
//
//   <bsdf type="dielectric">
//     <spectrum type="sellmeier" name="int_ior">  <!-- SCHOTT N-BK7 -->
//       <float name="B1" value="1.03961212"/> <float name="C1" value="0.00600069867"/>
//       <float name="B2" value="0.231792344"/> <float name="C2" value="0.0200179144"/>
//       <float name="B3" value="1.01046945"/> <float name="C3" value="103.560653"/>
//     </spectrum>
//   </bsdf>
//
// `cauchy`: n(λ) = A + B / λ², λ in nm (Cauchy 1836, the two-term form).
//
// | parameter | type  | default    | meaning                                  |
// |-----------|-------|------------|------------------------------------------|
// | A         | float | (required) | index at infinite wavelength, > 0        |
// | B         | float | (required) | dispersion in nm², ≥ 0 (normal dispersion) |
//
//   <spectrum type="cauchy" name="int_ior"><float name="A" value="1.5046"/><float name="B" value="4200"/></spectrum>
//
// Tabulated (measured) indices, piecewise linear in λ and held constant beyond the first and last
// samples (make_tabulated_ior): at least two samples, λ increasing, every n finite and positive.
//
//   <spectrum name="int_ior" value="400:1.53, 500:1.52, 600:1.515, 700:1.512"/>
//   <spectrum type="irregular" name="int_ior">
//     <string name="wavelengths" value="400, 500, 600, 700"/>
//     <string name="values" value="1.53, 1.52, 1.515, 1.512"/>
//   </spectrum>
//
// Also accepted: `<spectrum type="uniform" name="int_ior"><float name="value" value="1.5"/></spectrum>`
// (a constant index). Reflectance-like spectra (rgb, d65, blackbody) are not indices: SceneError.
#include <memory>
#include <string>

#include "spectra/optics/ior.h"
#include "spectra/scene/scene_description.h"

namespace spectra {

// `child` is the spectrum plugin nested as `parent`'s parameter `name`.
std::shared_ptr<const IorSpectrum> ior_from_spectrum_node(const SceneNode& parent, const std::string& name,
                                                          const SceneNode& child);

// A `<spectrum name=... value="λ:n, ...">` property with (λ, n) pairs.
std::shared_ptr<const IorSpectrum> ior_from_tabulated_property(const SceneNode& parent, const Property& p);

}  // namespace spectra
