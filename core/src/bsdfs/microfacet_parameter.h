#pragma once
// Reads the microfacet parameters shared by `roughconductor`, `roughdielectric` and
// `roughplastic`, with Mitsuba 3's names and defaults (Beckmann, as Mitsuba 3.9's plugins, so a
// scene that omits `distribution` renders as it does in Mitsuba):
//
// | parameter        | type    | default | meaning                                             |
// |------------------|---------|---------|-----------------------------------------------------|
// | distribution     | string  | beckmann | "beckmann" or "ggx" (microfacet.h)                 |
// | alpha            | float   | 0.1     | isotropic roughness (≥ 0, raised to 1e-4)           |
// | alpha_u, alpha_v | float   | —       | anisotropic roughness along the tangent / bitangent; both or neither, not with alpha |
// | sample_visible   | boolean | true    | sample visible normals (Heitz 2018 GGX, Heitz & d'Eon 2014 Beckmann) or D(m) cos θm |
//
// Roughness textures are not supported (SceneError naming the parameter).
#include <vector>

#include "spectra/optics/microfacet.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/scene/scene_description.h"

namespace spectra {

// With `anisotropic` false (roughplastic, as Mitsuba 3), alpha_u and alpha_v are refused.
MicrofacetDistribution microfacet_parameter(const SceneNode& node, bool anisotropic = true);
// The rows of the table above for a plugin's parameter table (plugin_registry.h); without
// alpha_u / alpha_v for an isotropic-only plugin.
std::vector<ParameterDoc> microfacet_parameter_docs(bool anisotropic);

}  // namespace spectra
