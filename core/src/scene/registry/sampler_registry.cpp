// The sampler plugins a scene may name, in the order the reference lists them. Each is defined in
// its own file (core/src/render/sampler_plugins.cpp); a new one is a declaration and an entry here (plugin_registry.h).
#include "spectra/scene/plugin_registry.h"

namespace spectra {

Plugin<SamplerFactory> independent_sampler_plugin();
Plugin<SamplerFactory> sobol_sampler_plugin();

const PluginRegistry<SamplerFactory>& sampler_plugins() {
  static const PluginRegistry<SamplerFactory> registry("sampler", {
      independent_sampler_plugin(),
      sobol_sampler_plugin()});
  return registry;
}

}  // namespace spectra
