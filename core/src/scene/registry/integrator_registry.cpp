// The integrator plugins a scene may name, in the order the reference lists them. Each is defined in
// its own file (core/src/render/integrators); a new one is a declaration and an entry here (plugin_registry.h).
#include "spectra/scene/plugin_registry.h"

namespace spectra {

Plugin<IntegratorFactory> path_integrator_plugin();
Plugin<IntegratorFactory> direct_integrator_plugin();
Plugin<IntegratorFactory> ptracer_integrator_plugin();
Plugin<IntegratorFactory> sppm_integrator_plugin();
Plugin<IntegratorFactory> moment_integrator_plugin();

const PluginRegistry<IntegratorFactory>& integrator_plugins() {
  static const PluginRegistry<IntegratorFactory> registry("integrator", {
      path_integrator_plugin(),
      direct_integrator_plugin(),
      ptracer_integrator_plugin(),
      sppm_integrator_plugin(),
      moment_integrator_plugin()});
  return registry;
}

}  // namespace spectra
