// The sensor plugins a scene may name, in the order the reference lists them. Each is defined in
// its own file (core/src/render/*_sensor.cpp); a new one is a declaration and an entry here (plugin_registry.h).
#include "spectra/scene/plugin_registry.h"

namespace spectra {

Plugin<SensorFactory> perspective_sensor_plugin();
Plugin<SensorFactory> thinlens_sensor_plugin();
Plugin<SensorFactory> orthographic_sensor_plugin();

const PluginRegistry<SensorFactory>& sensor_plugins() {
  static const PluginRegistry<SensorFactory> registry("sensor", {
      perspective_sensor_plugin(),
      thinlens_sensor_plugin(),
      orthographic_sensor_plugin()});
  return registry;
}

}  // namespace spectra
