#pragma once
// SceneDescription: a Mitsuba 3 XML scene parsed into a tree of plugin nodes, with `$name`
// defaults substituted, `include`s expanded and `ref`s resolved, but nothing built yet.
// Building a RenderScene from it (scene_builder.h) reads each parameter through the
// accessors below, which mark it used; `check_all_used()` then reports any parameter nobody read,
// naming its file:line, so a misspelt parameter is an error and never silently ignored.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spectra/scene/cancel_token.h"
#include "spectra/scene/input_limits.h"
#include "spectra/scene/scene_error.h"
#include "spectra/math/transform.h"
#include "spectra/math/vector.h"

namespace spectra {

enum class PropertyType { Float, Integer, Boolean, String, Point, Vector, Rgb, Spectrum, Transform };
const char* property_type_name(PropertyType t);

struct Property {
  std::string name;
  PropertyType type = PropertyType::Float;
  SourceLocation loc;
  double number = 0;       // Float, Integer
  bool boolean = false;    // Boolean
  std::string text;        // String (after $ substitution)
  Vec3 vec;                // Point, Vector, Rgb
  Transform transform;     // Transform
  // Spectrum: a uniform value when `wavelengths_nm` is empty, else (λ, value) pairs in
  // increasing λ, from `value="400:0.1, 500:0.2"` or a `filename` of such pairs.
  std::vector<double> wavelengths_nm, values;
  mutable bool used = false;
};

struct SceneNode {
  // "scene", "shape", "bsdf", "emitter", "sensor", "film", "sampler", "rfilter",
  // "integrator", "texture", "spectrum"
  std::string category;
  std::string type;  // plugin type, e.g. "diffuse"
  std::string id;    // the `id` attribute, may be empty
  std::string name;  // the `name` attribute: role in the parent (e.g. "reflectance"), may be empty
  SourceLocation loc;
  std::vector<Property> properties;
  // Nested plugins and resolved `ref`s, in document order. A node referenced twice is shared.
  std::vector<std::shared_ptr<SceneNode>> children;
  // Role of each child in this node, parallel to `children`: the `name` attribute of the nested
  // element or of the `<ref name=...>` (a shared node can play different roles), may be empty.
  std::vector<std::string> child_roles;
  // Scene folder (absolute): the folder of the main scene file, also for nodes from `include`d
  // files (as Mitsuba's file resolver does). Relative paths in this node resolve against it.
  std::string base_dir;
  // Folders added by `<path value="..."/>`, searched before base_dir, latest first (Mitsuba's
  // FileResolver::prepend order).
  std::vector<std::string> search_dirs;
  // The limits the scene was loaded with; the plugins that read files (meshes, bitmaps) obey them.
  InputLimits limits;
  // The folder no file of the scene may leave, symbolic links resolved: the loader's sandbox
  // folder, else the scene folder. get_path() refuses a file resolving outside it; empty (a
  // node not made by the loader) checks nothing.
  std::string root_dir;

  std::string describe() const;  // e.g. "bsdf 'diffuse' (id 'white')"

  // Accessors. Each marks what it reads as used. A present property of the wrong type throws
  // SceneError at the property's file:line naming it and the expected type.
  bool has(const std::string& name) const;  // does not mark used
  const Property* find(const std::string& name) const;
  double get_float(const std::string& name, double default_value) const;
  double get_float(const std::string& name) const;  // required: SceneError when missing
  int64_t get_int(const std::string& name, int64_t default_value) const;
  bool get_bool(const std::string& name, bool default_value) const;
  std::string get_string(const std::string& name, const std::string& default_value) const;
  std::string get_string(const std::string& name) const;
  Vec3 get_point(const std::string& name, Vec3 default_value) const;  // Point or Vector
  Transform get_transform(const std::string& name) const;              // identity when missing
  // A file path parameter, resolved against search_dirs then base_dir. SceneError when it is
  // absolute, leaves the folder it resolves in (a `..` climbing out), or the file does not exist.
  std::string get_path(const std::string& name) const;
  // The folders a relative file path resolves in, in search order: search_dirs, then base_dir.
  std::vector<std::string> file_dirs() const;

  // A nested plugin given with name="..." (e.g. <texture name="reflectance">), marked used.
  std::shared_ptr<SceneNode> child_named(const std::string& name) const;
  // All children of a category (e.g. every "bsdf"), marked used.
  std::vector<std::shared_ptr<SceneNode>> children_of(const std::string& category) const;

  // SceneError for the first property or child nobody read, searched depth first.
  void check_all_used() const;

  // The one way a plugin refuses its input: a SceneError at the file:line of `parameter` (the
  // property, else the nested plugin given for it, else this node), reading
  // "<describe()>: parameter '<parameter>': <message>". An empty `parameter` blames the node.
  [[noreturn]] void fail(const std::string& parameter, const std::string& message) const;
  // Runs a library call (a make_* factory, a file reader) whose refusal is about `parameter`:
  // its std::invalid_argument or std::runtime_error becomes fail(parameter, what()). A
  // SceneError (and Cancelled) passes through unchanged.
  template <typename F>
  auto with_parameter(const std::string& parameter, F&& f) const -> decltype(f());

  mutable bool used = false;
};

template <typename F>
auto SceneNode::with_parameter(const std::string& parameter, F&& f) const -> decltype(f()) {
  try {
    return f();
  } catch (const SceneError&) {
    throw;
  } catch (const Cancelled&) {
    throw;
  } catch (const std::invalid_argument& e) {
    fail(parameter, e.what());
  } catch (const std::runtime_error& e) {
    fail(parameter, e.what());
  }
}

struct SceneDescription {
  std::shared_ptr<SceneNode> root;  // category "scene"
  std::string path;                 // the main scene file
  // Every `<default name=... value=...>` after overrides, in declaration order, followed by
  // overrides that a `$name` uses without a `<default>`. A name declared again (here or in an
  // included file) keeps its first value, as in Mitsuba 3, with a warning.
  std::vector<std::pair<std::string, std::string>> parameters;
  std::vector<std::string> warnings;  // accepted-but-ignored legacy input, each with file:line
  // Absolute, lexically normal paths of the files the loader read besides the main scene file:
  // every `include`d XML file and every spectrum `filename`, in reading order. Files that plugins
  // read later (meshes) are listed by referenced_files() in scene_files.h.
  std::vector<std::string> files_read;
  InputLimits limits;  // as given to the loader; build_scene() reads files within them
};

// `overrides` are `-D name=value` pairs. An override whose name no `<default>` declares and no
// `$name` uses is a SceneError ("unknown parameter"). A `$name` with neither a default nor an
// override is a SceneError naming the file:line of its use.
//
// Files a scene may read: relative paths only, inside the folder of the main scene file, or
// inside a folder that the scene adds with `<path value="..."/>` (Mitsuba's resource path; it may
// name a sibling such as `../common`, as mitsuba-data's hello.xml does). When `sandbox_dir` is
// non-empty (the service sets it to a job's upload folder), the scene folder, every `<path>`
// folder and every included file must also lie inside it, so no scene can read other files.
// Every file the scene reads (includes, spectrum files, and through get_path meshes and images)
// must resolve, symbolic links followed, inside the sandbox or, without one, inside the scene
// folder: a `<path value="../common"/>` folder loads only under a sandbox that contains it.
// `limits` bound the XML expanded through includes and, through SceneDescription::limits, the
// files build_scene() reads (input_limits.h); going over one is a SceneError naming it.
SceneDescription load_scene_description(const std::string& path,
                                        const std::map<std::string, std::string>& overrides = {},
                                        const std::string& sandbox_dir = "",
                                        const InputLimits& limits = {});

// Same, from XML text in memory; `virtual_path` names it in errors and gives the base folder.
SceneDescription parse_scene_description(const std::string& xml_text,
                                         const std::string& virtual_path,
                                         const std::map<std::string, std::string>& overrides = {},
                                         const std::string& sandbox_dir = "",
                                         const InputLimits& limits = {});

}  // namespace spectra
