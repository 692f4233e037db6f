// The texture plugins a scene may name, in the order the reference lists them. Each is defined in
// its own file (core/src/textures); a new one is a declaration and an entry here (plugin_registry.h).
#include "spectra/scene/plugin_registry.h"

namespace spectra {

Plugin<TextureFactory> checkerboard_texture_plugin();
Plugin<TextureFactory> bitmap_texture_plugin();
Plugin<TextureFactory> bubble_thickness_texture_plugin();
Plugin<TextureFactory> mesh_attribute_texture_plugin();

const PluginRegistry<TextureFactory>& texture_plugins() {
  static const PluginRegistry<TextureFactory> registry("texture", {
      checkerboard_texture_plugin(),
      bitmap_texture_plugin(),
      bubble_thickness_texture_plugin(),
      mesh_attribute_texture_plugin()});
  return registry;
}

}  // namespace spectra
