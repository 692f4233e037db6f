// SceneNode accessors: typed reads that mark what they read, and the unused-parameter check.
#include <set>
#include <vector>

#include "scene/scene_paths.h"
#include "spectra/scene/scene_description.h"

namespace spectra {

const char* property_type_name(PropertyType t) {
  switch (t) {
    case PropertyType::Float: return "float";
    case PropertyType::Integer: return "integer";
    case PropertyType::Boolean: return "boolean";
    case PropertyType::String: return "string";
    case PropertyType::Point: return "point";
    case PropertyType::Vector: return "vector";
    case PropertyType::Rgb: return "rgb";
    case PropertyType::Spectrum: return "spectrum";
    case PropertyType::Transform: return "transform";
  }
  return "unknown";
}

std::string SceneNode::describe() const {
  std::string s = category;
  if (!type.empty()) s += " '" + type + "'";
  if (!id.empty()) s += " (id '" + id + "')";
  return s;
}

namespace {

[[noreturn]] void wrong_type(const SceneNode& node, const Property& p, const char* expected) {
  throw SceneError(p.loc, "parameter '" + p.name + "' of " + node.describe() + ": expected " +
                              expected + ", got " + property_type_name(p.type));
}

}  // namespace

bool SceneNode::has(const std::string& n) const {
  for (const Property& p : properties)
    if (p.name == n) return true;
  return false;
}

const Property* SceneNode::find(const std::string& n) const {
  for (const Property& p : properties) {
    if (p.name == n) {
      p.used = true;
      return &p;
    }
  }
  return nullptr;
}

double SceneNode::get_float(const std::string& n, double default_value) const {
  const Property* p = find(n);
  if (!p) return default_value;
  // Mitsuba's Properties reads an integer as a float too ("fov" value="40" written as integer).
  if (p->type != PropertyType::Float && p->type != PropertyType::Integer)
    wrong_type(*this, *p, "a float");
  return p->number;
}

double SceneNode::get_float(const std::string& n) const {
  if (!has(n))
    throw SceneError(loc, describe() + ": missing required float parameter '" + n + "'");
  return get_float(n, 0.0);
}

int64_t SceneNode::get_int(const std::string& n, int64_t default_value) const {
  const Property* p = find(n);
  if (!p) return default_value;
  if (p->type != PropertyType::Integer) wrong_type(*this, *p, "an integer");
  return int64_t(p->number);
}

bool SceneNode::get_bool(const std::string& n, bool default_value) const {
  const Property* p = find(n);
  if (!p) return default_value;
  if (p->type != PropertyType::Boolean) wrong_type(*this, *p, "a boolean");
  return p->boolean;
}

std::string SceneNode::get_string(const std::string& n, const std::string& default_value) const {
  const Property* p = find(n);
  if (!p) return default_value;
  if (p->type != PropertyType::String) wrong_type(*this, *p, "a string");
  return p->text;
}

std::string SceneNode::get_string(const std::string& n) const {
  if (!has(n))
    throw SceneError(loc, describe() + ": missing required string parameter '" + n + "'");
  return get_string(n, "");
}

Vec3 SceneNode::get_point(const std::string& n, Vec3 default_value) const {
  const Property* p = find(n);
  if (!p) return default_value;
  if (p->type != PropertyType::Point && p->type != PropertyType::Vector)
    wrong_type(*this, *p, "a point or vector");
  return p->vec;
}

Transform SceneNode::get_transform(const std::string& n) const {
  const Property* p = find(n);
  if (!p) return Transform();
  if (p->type != PropertyType::Transform) wrong_type(*this, *p, "a transform");
  return p->transform;
}

std::string SceneNode::get_path(const std::string& n) const {
  const Property* p = find(n);
  if (!p) throw SceneError(loc, describe() + ": missing required file parameter '" + n + "'");
  if (p->type != PropertyType::String) wrong_type(*this, *p, "a string (a file path)");
  const std::string what = "parameter '" + n + "' of " + describe();
  const std::string path = scene::resolve_relative_file(p->text, file_dirs(), p->loc, what, root_dir);
  if (!root_dir.empty()) scene::require_inside_root(path, root_dir, p->loc, what, p->text);
  return path;
}

std::vector<std::string> SceneNode::file_dirs() const {
  std::vector<std::string> dirs = search_dirs;
  dirs.push_back(base_dir);
  return dirs;
}

std::shared_ptr<SceneNode> SceneNode::child_named(const std::string& n) const {
  for (std::size_t i = 0; i < children.size(); ++i) {
    const std::string& role = i < child_roles.size() ? child_roles[i] : children[i]->name;
    if (role == n) {
      children[i]->used = true;
      return children[i];
    }
  }
  return nullptr;
}

std::vector<std::shared_ptr<SceneNode>> SceneNode::children_of(const std::string& cat) const {
  std::vector<std::shared_ptr<SceneNode>> out;
  for (const auto& c : children) {
    if (c->category == cat) {
      c->used = true;
      out.push_back(c);
    }
  }
  return out;
}

namespace {

// Depth first in document order. Recursion is bounded: the loader rejects object graphs deeper
// than its nesting limit, and `visited` keeps shared nodes from being walked more than once.
void check_used(const SceneNode& node, std::set<const SceneNode*>& visited) {
  if (!visited.insert(&node).second) return;
  for (const Property& p : node.properties)
    if (!p.used)
      throw SceneError(p.loc, "unused parameter '" + p.name + "' in " + node.describe());
  for (std::size_t i = 0; i < node.children.size(); ++i) {
    const SceneNode& child = *node.children[i];
    if (!child.used) {
      // A top-level object with an id is a declaration for `ref`s: Mitsuba loads it and lets it
      // be, so an unreferenced one is not an error (cbox-spheres declares unused materials).
      if (node.category == "scene" && !child.id.empty()) continue;
      const std::string role = i < node.child_roles.size() ? node.child_roles[i] : child.name;
      throw SceneError(child.loc, "unused " + child.describe() +
                                      (role.empty() ? "" : " (as '" + role + "')") + " in " +
                                      node.describe() + ": nothing reads it");
    }
    check_used(child, visited);
  }
}

}  // namespace

void SceneNode::fail(const std::string& parameter, const std::string& message) const {
  if (parameter.empty()) throw SceneError(loc, describe() + ": " + message);
  SourceLocation where = loc;
  if (const Property* p = find(parameter)) where = p->loc;
  else if (auto child = child_named(parameter)) where = child->loc;
  throw SceneError(where, describe() + ": parameter '" + parameter + "': " + message);
}

void SceneNode::check_all_used() const {
  std::set<const SceneNode*> visited;
  check_used(*this, visited);
}

}  // namespace spectra
