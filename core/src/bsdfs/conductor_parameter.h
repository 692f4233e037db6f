#pragma once
// Reads the complex index of a metal from a scene node, shared by `conductor` and
// `roughconductor`, with Mitsuba 3's rules: `material` (Ag, Al, Au, Cu, named_conductor_index) or
// `eta`/`k` spectra (defaults 0 and 1), never both; `material="none"` or neither gives the ideal
// mirror, returned as {nullptr, nullptr}.
#include <string>
#include <vector>

#include "spectra/bsdfs/conductor.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/scene/scene_description.h"

namespace spectra {

// SceneError naming the node and the parameter on bad input (unknown material, material together
// with eta/k, a negative or non-finite n or k).
ConductorIndex conductor_index_parameter(const SceneNode& node);

// Throws std::invalid_argument unless eta and k are both null or both set, finite and
// non-negative over 360–830 nm, naming the offending parameter.
// `plugin`, when given, leads the message ("conductor: parameter 'k' ...").
void check_conductor_index(const ConductorIndex& index, const std::string& plugin = "");

// material, eta, k and specular_reflectance, for a plugin's parameter table (plugin_registry.h).
std::vector<ParameterDoc> conductor_index_docs();

}  // namespace spectra
