// The spectrum plugins a scene may name, in the order the reference lists them. Each is defined in
// its own file (core/src/textures/spectrum_property.cpp); a new one is a declaration and an entry here (plugin_registry.h).
#include "spectra/scene/plugin_registry.h"

namespace spectra {

Plugin<SpectrumFactory> uniform_spectrum_plugin();
Plugin<SpectrumFactory> regular_spectrum_plugin();
Plugin<SpectrumFactory> irregular_spectrum_plugin();
Plugin<SpectrumFactory> d65_spectrum_plugin();
Plugin<SpectrumFactory> srgb_spectrum_plugin();
Plugin<SpectrumFactory> srgb_d65_spectrum_plugin();
Plugin<SpectrumFactory> blackbody_spectrum_plugin();

const PluginRegistry<SpectrumFactory>& spectrum_plugins() {
  static const PluginRegistry<SpectrumFactory> registry("spectrum", {
      uniform_spectrum_plugin(),
      regular_spectrum_plugin(),
      irregular_spectrum_plugin(),
      d65_spectrum_plugin(),
      srgb_spectrum_plugin(),
      srgb_d65_spectrum_plugin(),
      blackbody_spectrum_plugin()});
  return registry;
}

}  // namespace spectra
