// The film plugins a scene may name, in the order the reference lists them. Each is defined in
// its own file (core/src/render/film_plugins.cpp); a new one is a declaration and an entry here (plugin_registry.h).
#include "spectra/scene/plugin_registry.h"

namespace spectra {

Plugin<FilmFactory> hdrfilm_plugin();

const PluginRegistry<FilmFactory>& film_plugins() {
  static const PluginRegistry<FilmFactory> registry("film", {
      hdrfilm_plugin()});
  return registry;
}

}  // namespace spectra
