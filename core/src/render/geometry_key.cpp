// geometry_key() and material_keys(): see scene_builder.h. The keys are plain text so that a
// mismatch can be read.
#include <cstdio>
#include <string>

#include "spectra/render/scene_builder.h"

namespace spectra {

namespace {

// Materials and lights: rebuilt by rebuild_materials(), so left out of the key.
bool is_material(const std::string& category) { return category == "bsdf" || category == "emitter"; }

void append_number(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g,", v);
  out += buf;
}

void append_property(std::string& out, const Property& p) {
  out += p.name;
  out += ':';
  out += property_type_name(p.type);
  out += '=';
  switch (p.type) {
    case PropertyType::Float:
    case PropertyType::Integer: append_number(out, p.number); break;
    case PropertyType::Boolean: out += p.boolean ? "true" : "false"; break;
    case PropertyType::String: out += p.text; break;
    case PropertyType::Point:
    case PropertyType::Vector:
    case PropertyType::Rgb:
      append_number(out, p.vec.x), append_number(out, p.vec.y), append_number(out, p.vec.z);
      break;
    case PropertyType::Transform:
      for (const auto& row : p.transform.matrix())
        for (double v : row) append_number(out, v);
      break;
    case PropertyType::Spectrum:
      for (double v : p.wavelengths_nm) append_number(out, v);
      out += '|';
      for (double v : p.values) append_number(out, v);
      break;
  }
  out += ';';
}

// Appends `node`'s subtree. With `geometry_only`, BSDF and emitter subtrees are left out (and, at
// the root, the declarations that only they use).
void append_node(std::string& out, const SceneNode& node, bool is_root, bool geometry_only) {
  out += '<' + node.category + ' ' + node.type + " id=" + node.id + " name=" + node.name +
         " dir=" + node.base_dir;
  for (const std::string& d : node.search_dirs) out += " path=" + d;
  out += '>';
  for (const Property& p : node.properties) append_property(out, p);
  for (size_t i = 0; i < node.children.size(); ++i) {
    const SceneNode& child = *node.children[i];
    if (geometry_only && is_material(child.category)) continue;
    // A shapegroup's materials are built with it and shared by its instances: rebuild_materials
    // keeps the group, so they are part of the key (a sweep over them rebuilds the scene).
    // Declarations at scene level that only materials use.
    if (geometry_only && is_root && (child.category == "texture" || child.category == "spectrum")) continue;
    out += "role=" + (i < node.child_roles.size() ? node.child_roles[i] : std::string()) + ' ';
    append_node(out, child, false, geometry_only && node.type != "shapegroup");
  }
  out += "</>";
}

}  // namespace

std::string geometry_key(const SceneDescription& description) {
  std::string key;
  if (description.root) append_node(key, *description.root, true, true);
  return key;
}

MaterialKeys material_keys(const SceneDescription& description) {
  MaterialKeys keys;
  if (!description.root) return keys;
  // The walk of the Builder (scene_builder.cpp): one RenderScene shape per <shape> child of the root,
  // its area emitter and the scene-level emitters in document order.
  for (const auto& child : description.root->children) {
    if (child->category == "shape") {
      std::string bsdf, emitter;
      for (const auto& c : child->children) {
        if (c->category == "bsdf") append_node(bsdf, *c, false, false);
        if (c->category == "emitter") append_node(emitter, *c, false, false);
      }
      keys.shape_bsdfs.push_back(std::move(bsdf));
      if (!emitter.empty()) keys.emitters.push_back(emitter);
      keys.shape_emitters.push_back(std::move(emitter));
    } else if (child->category == "emitter" && !(child->type == "area" && !child->id.empty())) {
      std::string emitter;
      append_node(emitter, *child, false, false);
      keys.emitters.push_back(std::move(emitter));
    }
  }
  return keys;
}

}  // namespace spectra
