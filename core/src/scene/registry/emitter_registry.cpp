// The emitter plugins a scene may name, in the order the reference lists them. Each is defined in
// its own file (core/src/emitters); a new one is a declaration and an entry here (plugin_registry.h).
#include "spectra/scene/plugin_registry.h"

namespace spectra {

Plugin<EmitterFactory> area_emitter_plugin();
Plugin<EmitterFactory> point_emitter_plugin();
Plugin<EmitterFactory> directional_emitter_plugin();
Plugin<EmitterFactory> spot_emitter_plugin();
Plugin<EmitterFactory> projector_emitter_plugin();
Plugin<EmitterFactory> constant_emitter_plugin();
Plugin<EmitterFactory> envmap_emitter_plugin();

const PluginRegistry<EmitterFactory>& emitter_plugins() {
  static const PluginRegistry<EmitterFactory> registry("emitter", {
      area_emitter_plugin(),
      point_emitter_plugin(),
      directional_emitter_plugin(),
      spot_emitter_plugin(),
      projector_emitter_plugin(),
      constant_emitter_plugin(),
      envmap_emitter_plugin()});
  return registry;
}

}  // namespace spectra
