#pragma once
// Internal: builds a `<texture>` scene node for the role of the parameter it is given to. The
// public entry points are reflectance_texture and float_texture (spectrum_property.h).
#include <memory>

#include "spectra/scene/plugin_registry.h"
#include "spectra/scene/scene_description.h"
#include "spectra/textures/texture.h"

namespace spectra {

// SceneError naming the node and parameter for an unknown plugin or bad parameters.
std::shared_ptr<const Texture> build_texture_node(const SceneNode& texture, TextureRole role);

}  // namespace spectra
