// The rfilter plugins a scene may name, in the order the reference lists them. Each is defined in
// its own file (core/src/render/rfilter_plugins.cpp); a new one is a declaration and an entry here (plugin_registry.h).
#include "spectra/scene/plugin_registry.h"

namespace spectra {

Plugin<RfilterFactory> box_rfilter_plugin();
Plugin<RfilterFactory> tent_rfilter_plugin();
Plugin<RfilterFactory> gaussian_rfilter_plugin();

const PluginRegistry<RfilterFactory>& rfilter_plugins() {
  static const PluginRegistry<RfilterFactory> registry("rfilter", {
      box_rfilter_plugin(),
      tent_rfilter_plugin(),
      gaussian_rfilter_plugin()});
  return registry;
}

}  // namespace spectra
