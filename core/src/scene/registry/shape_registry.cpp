// The shape plugins a scene may name, in the order the reference lists them. Each is defined in
// its own file (core/src/shapes); a new one is a declaration and an entry here (plugin_registry.h).
#include "spectra/scene/plugin_registry.h"

namespace spectra {

Plugin<ShapeFactory> obj_shape_plugin();
Plugin<ShapeFactory> ply_shape_plugin();
Plugin<ShapeFactory> serialized_shape_plugin();
Plugin<ShapeFactory> rectangle_shape_plugin();
Plugin<ShapeFactory> cube_shape_plugin();
Plugin<ShapeFactory> disk_shape_plugin();
Plugin<ShapeFactory> sphere_shape_plugin();
Plugin<ShapeFactory> cylinder_shape_plugin();
Plugin<ShapeFactory> shapegroup_shape_plugin();
Plugin<ShapeFactory> instance_shape_plugin();

const PluginRegistry<ShapeFactory>& shape_plugins() {
  static const PluginRegistry<ShapeFactory> registry("shape", {
      obj_shape_plugin(),
      ply_shape_plugin(),
      serialized_shape_plugin(),
      rectangle_shape_plugin(),
      cube_shape_plugin(),
      disk_shape_plugin(),
      sphere_shape_plugin(),
      cylinder_shape_plugin(),
      shapegroup_shape_plugin(),
      instance_shape_plugin()});
  return registry;
}

}  // namespace spectra
