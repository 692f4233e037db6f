#include "textures/texture_node.h"

#include "spectra/scene/plugin_registry.h"

namespace spectra {

std::shared_ptr<const Texture> build_texture_node(const SceneNode& node, TextureRole role) {
  return texture_plugins().build(node, role);
}

}  // namespace spectra
