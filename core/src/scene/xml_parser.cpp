// Mitsuba 3 XML scene loader: XML text → SceneDescription.
//
// Follows Mitsuba 3's own loader (mitsuba3 src/core/xml.cpp, and the "Scene file format" page of
// the Mitsuba 3 documentation) in what it accepts, and is stricter where Mitsuba is silent:
//  - `<default>` declares a parameter; `$name` in any attribute value is replaced by the longest
//    declared name that matches (Mitsuba's rule), using overrides (`-D`) and the defaults seen so
//    far in document order. An override nobody declares or uses is an error.
//  - `<include filename>` splices the children of the included `<scene>` (or its one root
//    element) into the including element. Names are relative to the including file; the file
//    must lie inside the scene folder or a `<path>` folder. Cycles and depth > 32 are errors, and
//    the expansions are bounded in number and in bytes (InputLimits).
//  - `<path value>` (scene level only) adds a resource folder, relative to the declaring file,
//    searched before the scene folder as Mitsuba's FileResolver::prepend does.
//  - `<ref id [name]>` may name an object declared earlier or later; `<alias id as>` names an
//    earlier one. Unknown ids, duplicate ids and reference cycles are errors.
//  - Scenes older than version 2.0.0 get Mitsuba's in-memory upgrade: camelCase names →
//    snake_case, `lookAt` → `lookat`, and `diffuse_reflectance` → `reflectance` in `diffuse`.
//  - Numbers are parsed strictly (whole attribute, finite); every error names file:line.
//  - Nesting (elements plus references) deeper than 256 levels is an error, so all later
//    recursive walks over the tree are bounded.
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <pugixml.hpp>

#include "scene/scene_paths.h"
#include "scene/xml_values.h"
#include "spectra/scene/scene_description.h"

namespace spectra {

namespace {

namespace fs = std::filesystem;
using scene::loc_of;
using scene::read_text_file;
using scene::SourceFile;

constexpr int kMaxNesting = 256;
constexpr int kMaxIncludeDepth = 32;
constexpr int kNewestMajorVersion = 3;

const std::set<std::string> kObjectTags = {"shape",      "bsdf",    "emitter", "sensor",
                                           "film",       "sampler", "rfilter", "integrator",
                                           "texture",    "medium",  "phase",   "volume"};
const std::set<std::string> kPropertyTags = {"float", "integer", "boolean", "string", "point",
                                             "vector", "rgb", "color", "spectrum"};

struct PendingRef {
  SceneNode* parent;
  std::size_t slot;
  std::string id;
  SourceLocation loc;
};

std::string join_display(const std::string& dir, const std::string& rel) {
  if (dir.empty()) return fs::path(rel).lexically_normal().string();
  return (fs::path(dir) / rel).lexically_normal().string();
}

std::string quote_list(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t i = 0; i < items.size() && i < 12; ++i) s += (i ? ", '" : "'") + items[i] + "'";
  if (items.size() > 12) s += ", ...";
  return s.empty() ? "none" : s;
}

class Loader : public scene::XmlReader {
 public:
  Loader(const std::map<std::string, std::string>& overrides, const std::string& sandbox_dir,
         const InputLimits& limits)
      : overrides_(overrides), limits_(limits) {
    for (const auto& kv : overrides) known_.set(kv.first, kv.second);
    if (!sandbox_dir.empty()) sandbox_ = scene::absolute_normal(sandbox_dir);
    if (!limits_.scene_bytes_claimed) limits_.scene_bytes_claimed = std::make_shared<std::atomic<uint64_t>>(0);
  }

  SceneDescription load(std::string text, const std::string& display_path) {
    SceneDescription desc;
    desc.path = display_path;
    main_dir_ = scene::absolute_normal(fs::path(display_path).parent_path().string().empty()
                                           ? std::string(".")
                                           : fs::path(display_path).parent_path().string());
    root_dir_ = scene::resolved(sandbox_.empty() ? main_dir_ : sandbox_);
    if (!sandbox_.empty())
      scene::require_inside_root(main_dir_, root_dir_, SourceLocation{display_path, 0},
                                 "scene folder", main_dir_);
    SourceFile& file = open_source(std::move(text), display_path, main_dir_,
                                   fs::path(display_path).parent_path().string(), SourceLocation{});
    const pugi::xml_node root_xml = single_root(file);
    if (std::string(root_xml.name()) != "scene")
      throw SceneError(loc_of(file, root_xml), "root element '" + std::string(root_xml.name()) +
                                                   "': a scene file must start with <scene>");
    check_attributes(file, root_xml, {"version"});
    if (!root_xml.attribute("version"))
      throw SceneError(loc_of(file, root_xml),
                       "element 'scene': missing attribute 'version' (e.g. version=\"3.0.0\")");
    read_version(file, root_xml);

    root_ = std::make_shared<SceneNode>();
    root_->category = "scene";
    root_->loc = loc_of(file, root_xml);
    root_->base_dir = main_dir_;
    all_nodes_.push_back(root_.get());
    include_stack_.push_back(scene::absolute_normal(display_path));
    parse_children(file, root_xml, *root_, 1);
    finish(desc);
    return desc;
  }

 private:
  // ---- sources and locations -------------------------------------------------------------

  SourceFile& open_source(std::string text, const std::string& display, const std::string& dir_abs,
                          const std::string& dir_display, const SourceLocation& included_at) {
    auto file = std::make_unique<SourceFile>();
    file->display = display;
    file->dir_abs = dir_abs;
    file->dir_display = dir_display;
    file->text = std::move(text);
    file->lines = scene::LineIndex(file->text);
    const pugi::xml_parse_result result = file->doc.load_buffer(
        file->text.data(), file->text.size(), pugi::parse_default, pugi::encoding_auto);
    if (!result) {
      SourceLocation at{display, file->lines.line_of(result.offset)};
      std::string msg = std::string("malformed XML: ") + result.description();
      if (included_at.line > 0) msg += " (included from " + included_at.to_string() + ")";
      throw SceneError(at, msg);
    }
    sources_.push_back(std::move(file));
    return *sources_.back();
  }

  pugi::xml_node single_root(const SourceFile& f) {
    pugi::xml_node root;
    for (pugi::xml_node n : f.doc.children()) {
      if (n.type() == pugi::node_pcdata || n.type() == pugi::node_cdata)
        throw SceneError(loc_of(f, n), "unexpected text outside the root element");
      if (n.type() != pugi::node_element) continue;
      if (root)
        throw SceneError(loc_of(f, n), "element '" + std::string(n.name()) +
                                           "': a second root element (a file has exactly one)");
      root = n;
    }
    if (!root) throw SceneError(SourceLocation{f.display, 1}, "no root element (empty file?)");
    return root;
  }

  void read_version(SourceFile& f, const pugi::xml_node& scene_xml) {
    const std::string v = attr(f, scene_xml, "version");
    int version[3];
    if (!scene::parse_version(v, version))
      throw SceneError(loc_of(f, scene_xml), "attribute 'version': '" + v +
                                                 "' is not a version number like 3.0.0");
    // Mitsuba 3 itself reads 3.x scenes; a later major version may change what the names mean,
    // so guessing would render something other than what its author wrote.
    if (version[0] > kNewestMajorVersion)
      throw SceneError(loc_of(f, scene_xml),
                       "attribute 'version': scene version " + v + " is newer than this loader "
                       "reads (versions 0.x to " + std::to_string(kNewestMajorVersion) + ".x)");
    f.version = v;
    f.legacy = version[0] < 2;
    if (f.legacy)
      warnings_.push_back(loc_of(f, scene_xml).to_string() + ": scene version " + v +
                          " predates Mitsuba 2: upgraded in memory (camelCase parameter names "
                          "to snake_case, lookAt to lookat)");
  }

  // ---- tree ------------------------------------------------------------------------------

  void check_role_free(const SourceFile& f, const pugi::xml_node& n, const SceneNode& parent,
                       const std::string& role) {
    if (role.empty()) return;
    for (const Property& p : parent.properties)
      if (p.name == role)
        throw SceneError(loc_of(f, n), "parameter '" + role + "' of " + parent.describe() +
                                           ": given twice (first at " + p.loc.to_string() + ")");
    for (std::size_t i = 0; i < parent.child_roles.size(); ++i)
      if (parent.child_roles[i] == role)
        throw SceneError(loc_of(f, n), "parameter '" + role + "' of " + parent.describe() +
                                           ": given twice");
  }

  void parse_children(const SourceFile& f, const pugi::xml_node& x, SceneNode& parent, int depth) {
    for (pugi::xml_node c : x.children()) {
      if (c.type() == pugi::node_element) {
        parse_element(f, c, parent, depth);
      } else if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
        throw SceneError(loc_of(f, c), "element '" + std::string(x.name()) +
                                           "': unexpected text '" +
                                           std::string(c.value()).substr(0, 40) + "'");
      }
    }
  }

  void parse_element(const SourceFile& f, const pugi::xml_node& x, SceneNode& parent, int depth) {
    std::string tag = x.name();
    if (depth > kMaxNesting)
      throw SceneError(loc_of(f, x), "element '" + tag + "': nested deeper than " +
                                         std::to_string(kMaxNesting) + " levels");
    if (f.legacy && tag == "lookAt") tag = "lookat";
    if (kObjectTags.count(tag) || (tag == "spectrum" && has_attr(x, "type"))) {
      parse_object(f, x, tag, parent, depth);
    } else if (kPropertyTags.count(tag)) {
      parse_property(f, x, tag, parent);
    } else if (tag == "transform") {
      parse_transform(f, x, parent);
    } else if (tag == "ref") {
      parse_ref(f, x, parent);
    } else if (tag == "include") {
      parse_include(f, x, parent, depth);
    } else if (tag == "default") {
      parse_default(f, x, parent);
    } else if (tag == "path") {
      parse_path(f, x, parent);
    } else if (tag == "alias") {
      parse_alias(f, x, parent);
    } else if (scene::is_transform_op(tag)) {
      throw SceneError(loc_of(f, x), "element '" + tag +
                                         "': transform operations belong inside a <transform>");
    } else if (tag == "scene") {
      throw SceneError(loc_of(f, x),
                       "element 'scene': a <scene> cannot be nested (use <include> instead)");
    } else {
      throw SceneError(loc_of(f, x),
                       "element '" + tag +
                           "': unknown element (expected a plugin such as shape, bsdf, emitter, "
                           "sensor, or a property such as float, rgb, transform, ref)");
    }
  }

  void parse_object(const SourceFile& f, const pugi::xml_node& x, const std::string& tag,
                    SceneNode& parent, int depth) {
    check_attributes(f, x, {"type", "id", "name"});
    auto node = std::make_shared<SceneNode>();
    node->category = tag;
    node->loc = loc_of(f, x);
    node->type = required_attr(f, x, "type", "element '" + tag + "'");
    if (node->type.empty())
      throw SceneError(node->loc, "element '" + tag + "': attribute 'type' is empty");
    node->id = attr(f, x, "id");
    if (has_attr(x, "id") && node->id.empty())
      throw SceneError(node->loc, node->describe() + ": attribute 'id' is empty");
    node->name = read_name(f, x, parent, false, node->describe());
    node->base_dir = main_dir_;
    check_role_free(f, x, parent, node->name);
    if (!node->id.empty()) declare_id(node->id, node, node->loc);
    all_nodes_.push_back(node.get());
    parse_children(f, x, *node, depth + 1);
    parent.children.push_back(node);
    parent.child_roles.push_back(node->name);
  }

  void declare_id(const std::string& id, const std::shared_ptr<SceneNode>& node,
                  const SourceLocation& loc) {
    const auto it = ids_.find(id);
    if (it != ids_.end())
      throw SceneError(loc, "id '" + id + "': declared twice (first at " +
                                id_locs_[id].to_string() + ")");
    ids_.emplace(id, node);
    id_locs_[id] = loc;
  }

  void parse_property(const SourceFile& f, const pugi::xml_node& x, const std::string& tag,
                      SceneNode& parent) {
    Property p;
    p.loc = loc_of(f, x);
    p.name = read_name(f, x, parent, true, "element '" + tag + "'");
    const std::string what = tag + " '" + p.name + "'";
    check_role_free(f, x, parent, p.name);
    std::vector<std::string> file_dirs = search_dirs_;
    file_dirs.push_back(main_dir_);
    read_property_value(f, x, tag, what, file_dirs, p);
    parent.properties.push_back(std::move(p));
  }

  // Each operation left-multiplies the transform so far: ops apply in the order written.
  void parse_transform(const SourceFile& f, const pugi::xml_node& x, SceneNode& parent) {
    check_attributes(f, x, {"name"});
    Property p;
    p.loc = loc_of(f, x);
    p.name = read_name(f, x, parent, true, "element 'transform'");
    p.type = PropertyType::Transform;
    const std::string what = "transform '" + p.name + "'";
    check_role_free(f, x, parent, p.name);
    p.transform = read_transform_ops(f, x, what);
    parent.properties.push_back(std::move(p));
  }

  void parse_ref(const SourceFile& f, const pugi::xml_node& x, SceneNode& parent) {
    check_attributes(f, x, {"id", "name"});
    no_children(f, x, "ref");
    const std::string id = required_attr(f, x, "id", "element 'ref'");
    if (id.empty()) throw SceneError(loc_of(f, x), "element 'ref': attribute 'id' is empty");
    if (&parent == root_.get())
      throw SceneError(loc_of(f, x), "ref '" + id +
                                         "': a <ref> belongs inside the object that uses it, "
                                         "not at scene level");
    const std::string role = read_name(f, x, parent, false, "ref '" + id + "'");
    check_role_free(f, x, parent, role);
    pending_.push_back(PendingRef{&parent, parent.children.size(), id, loc_of(f, x)});
    parent.children.push_back(nullptr);  // filled in finish(), once every id is known
    parent.child_roles.push_back(role);
  }

  void parse_alias(const SourceFile& f, const pugi::xml_node& x, SceneNode& parent) {
    check_attributes(f, x, {"id", "as"});
    no_children(f, x, "alias");
    if (parent.category != "scene")
      throw SceneError(loc_of(f, x), "element 'alias': allowed only at scene level");
    const std::string id = required_attr(f, x, "id", "element 'alias'");
    const std::string as = required_attr(f, x, "as", "element 'alias'");
    const auto it = ids_.find(id);
    if (it == ids_.end())
      throw SceneError(loc_of(f, x), "alias '" + as + "': id '" + id +
                                         "' is not declared before the alias");
    if (as.empty()) throw SceneError(loc_of(f, x), "alias: attribute 'as' is empty");
    const std::shared_ptr<SceneNode> target = it->second;
    declare_id(as, target, loc_of(f, x));
  }

  void parse_default(const SourceFile& f, const pugi::xml_node& x, SceneNode& parent) {
    check_attributes(f, x, {"name", "value"});
    no_children(f, x, "default");
    if (parent.category != "scene")
      throw SceneError(loc_of(f, x), "element 'default': allowed only at scene level");
    const std::string name = required_attr(f, x, "name", "element 'default'");
    if (name.empty())
      throw SceneError(loc_of(f, x), "element 'default': attribute 'name' is empty");
    if (name.find('$') != std::string::npos)  // no `$` use could name it (parameter_table.h)
      throw SceneError(loc_of(f, x), "default '" + name + "': a parameter name cannot hold '$'");
    const std::string value = required_attr(f, x, "value", "default '" + name + "'");
    // Declared again, in this file or an included one: the first value stands, as in Mitsuba 3
    // (its parser adds a default only when no earlier one has the name), so a fragment can
    // carry defaults of its own that the including scene overrides by declaring them first.
    const auto seen = default_locs_.find(name);
    if (seen != default_locs_.end()) {
      warnings_.push_back(loc_of(f, x).to_string() + ": default '" + name + "' declared again (first at " +
                          seen->second.to_string() + "): the first value is kept, as in Mitsuba 3");
      return;
    }
    default_locs_[name] = loc_of(f, x);
    const auto o = overrides_.find(name);
    const std::string effective = o != overrides_.end() ? o->second : value;
    known_.set(name, effective);
    parameters_.emplace_back(name, effective);
  }

  void parse_path(const SourceFile& f, const pugi::xml_node& x, SceneNode& parent) {
    check_attributes(f, x, {"value"});
    no_children(f, x, "path");
    if (&parent != root_.get())
      throw SceneError(loc_of(f, x), "element 'path': allowed only as a child of <scene>");
    const std::string value = required_attr(f, x, "value", "element 'path'");
    const fs::path rel(value);
    if (value.empty() || rel.is_absolute() || rel.has_root_name() || rel.has_root_directory())
      throw SceneError(loc_of(f, x), "path '" + value +
                                         "': must be a folder relative to the scene file");
    const std::string dir = (fs::path(f.dir_abs) / rel).lexically_normal().string();
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
      throw SceneError(loc_of(f, x), "path '" + value + "': folder '" + dir + "' not found");
    // Without a sandbox the folder may lie outside the scene folder (mitsuba-data's
    // `../common`): each file read through it is refused then, by name, and
    // referenced_files() can still list it for `spectra submit` to explain.
    if (!sandbox_.empty()) scene::require_inside_root(dir, root_dir_, loc_of(f, x), "element 'path'", value);
    search_dirs_.insert(search_dirs_.begin(), dir);
  }

  void parse_include(const SourceFile& f, const pugi::xml_node& x, SceneNode& parent, int depth) {
    check_attributes(f, x, {"filename"});
    no_children(f, x, "include");
    const SourceLocation at = loc_of(f, x);
    const std::string name = required_attr(f, x, "filename", "element 'include'");
    const std::string what = "include '" + name + "'";
    const fs::path rel(name);
    if (name.empty() || rel.is_absolute() || rel.has_root_name() || rel.has_root_directory())
      throw SceneError(at, what + ": must be a path relative to the including file");
    // Relative to the including file first (what one expects of a fragment), then to the
    // resource folders and the scene folder (Mitsuba resolves includes with its FileResolver).
    std::vector<std::string> dirs = {f.dir_abs};
    for (const std::string& d : search_dirs_) dirs.push_back(d);
    dirs.push_back(main_dir_);
    std::string path, display;
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      const std::string candidate = (fs::path(dirs[i]) / rel).lexically_normal().string();
      bool inside = scene::is_inside(candidate, main_dir_);
      for (const std::string& d : search_dirs_) inside = inside || scene::is_inside(candidate, d);
      if (!inside) {
        if (i == 0)
          throw SceneError(at, what + ": leaves the scene folder; included files must stay "
                                      "inside the folder of the scene (or of a <path> folder)");
        continue;
      }
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec)) {
        path = candidate;
        display = i == 0 ? join_display(f.dir_display, name) : candidate;
        break;
      }
    }
    if (path.empty()) throw SceneError(at, what + ": file not found (looked in " + dirs[0] + ")");
    scene::require_inside_root(path, root_dir_, at, what, name);
    for (const std::string& open : include_stack_)
      if (open == path) {
        std::string chain;
        for (const std::string& s : include_stack_)
          chain += fs::path(s).filename().string() + " -> ";
        throw SceneError(at, what + ": include cycle (" + chain +
                                 fs::path(path).filename().string() + ")");
      }
    if (int(include_stack_.size()) > kMaxIncludeDepth)
      throw SceneError(at, what + ": includes nested deeper than " +
                               std::to_string(kMaxIncludeDepth) + " files");

    // A diamond (file k includes file k+1 twice) doubles the document per level while its text
    // stays tiny: bound what the expansion parses, before reading the file.
    if (++included_files_ > limits_.max_included_files)
      throw SceneError(at, what + ": more than max_included_files = " +
                               std::to_string(limits_.max_included_files) +
                               " <include> expansions in one scene (each use of a file counts)");
    SourceFile& inc = open_source(read_xml(path, at, what), display,
                                  fs::path(path).parent_path().string(),
                                  fs::path(display).parent_path().string(), at);
    include_stack_.push_back(path);
    files_read_.push_back(path);
    try {
      const pugi::xml_node root = single_root(inc);
      if (std::string(root.name()) == "scene") {
        check_attributes(inc, root, {"version"});
        if (has_attr(root, "version")) read_version(inc, root);
        parse_children(inc, root, parent, depth);
      } else {
        parse_element(inc, root, parent, depth);
      }
    } catch (const SceneError& e) {
      throw SceneError(std::string(e.what()) + " (included from " + at.to_string() + ")");
    }
    include_stack_.pop_back();
  }

  // Counted before the file is read, so an oversized file costs nothing.
 public:
  std::string read_xml(const std::string& path, const SourceLocation& at, const std::string& what) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec) count_xml_bytes(size, at, what);
    return read_text_file(path, at, what);
  }

  void count_xml_bytes(std::uintmax_t bytes, const SourceLocation& at, const std::string& what) {
    xml_bytes_ += bytes;
    if (xml_bytes_ > limits_.max_xml_bytes)
      throw SceneError(at, what + ": the scene's XML, counting every include expansion, exceeds "
                               "max_xml_bytes = " + std::to_string(limits_.max_xml_bytes) +
                               " bytes");
  }

 private:
  // ---- after the whole document ----------------------------------------------------------

  void finish(SceneDescription& desc) {
    std::vector<std::shared_ptr<SceneNode>> targets(pending_.size());
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      const auto it = ids_.find(pending_[i].id);
      if (it == ids_.end()) {
        std::vector<std::string> known;
        for (const auto& kv : ids_) known.push_back(kv.first);
        throw SceneError(pending_[i].loc, "ref '" + pending_[i].id +
                                              "': no object declares this id (declared ids: " +
                                              quote_list(known) + ")");
      }
      targets[i] = it->second;
    }
    check_graph(targets);
    for (std::size_t i = 0; i < pending_.size(); ++i)
      pending_[i].parent->children[pending_[i].slot] = targets[i];
    for (SceneNode* n : all_nodes_) {
      n->search_dirs = search_dirs_;
      n->limits = limits_;
      n->root_dir = root_dir_;
    }

    for (const auto& kv : overrides_) {
      if (default_locs_.count(kv.first) || used_params_.count(kv.first)) continue;
      std::vector<std::string> names;
      for (const auto& p : parameters_) names.push_back(p.first);
      throw SceneError(SourceLocation{desc.path, 0},
                       "unknown parameter '" + kv.first +
                           "': the scene declares no <default name=\"" + kv.first +
                           "\"> and uses no $" + kv.first + " (its parameters: " +
                           quote_list(names) + ")");
    }
    desc.parameters = parameters_;
    for (const auto& kv : overrides_)
      if (!default_locs_.count(kv.first)) desc.parameters.emplace_back(kv.first, kv.second);
    desc.warnings = warnings_;
    desc.files_read = files_read_;
    desc.limits = limits_;
    desc.root = root_;
  }

  // Before any `ref` is linked: reject reference cycles (a node containing itself would leak
  // and hang every walk) and graphs deeper than kMaxNesting. Iterative, so no input can
  // overflow the stack here.
  void check_graph(const std::vector<std::shared_ptr<SceneNode>>& targets) {
    std::map<const SceneNode*, int> index;
    for (std::size_t i = 0; i < all_nodes_.size(); ++i) index[all_nodes_[i]] = int(i);
    std::map<std::pair<const SceneNode*, std::size_t>, int> ref_at;
    for (std::size_t i = 0; i < pending_.size(); ++i)
      ref_at[{pending_[i].parent, pending_[i].slot}] = int(i);
    struct Edge {
      int to;
      int ref;  // index into pending_, or -1 for a nested element
    };
    std::vector<std::vector<Edge>> edges(all_nodes_.size());
    for (std::size_t v = 0; v < all_nodes_.size(); ++v) {
      const SceneNode* n = all_nodes_[v];
      for (std::size_t s = 0; s < n->children.size(); ++s) {
        if (n->children[s]) {
          edges[v].push_back({index.at(n->children[s].get()), -1});
        } else {
          const int r = ref_at.at({n, s});
          edges[v].push_back({index.at(targets[std::size_t(r)].get()), r});
        }
      }
    }
    std::vector<int> state(all_nodes_.size(), 0), height(all_nodes_.size(), 0);
    std::vector<std::pair<int, std::size_t>> stack = {{0, 0}};
    state[0] = 1;
    while (!stack.empty()) {
      auto& [v, next] = stack.back();
      if (next < edges[std::size_t(v)].size()) {
        const Edge e = edges[std::size_t(v)][next++];
        if (state[std::size_t(e.to)] == 1) {
          const PendingRef& r = pending_[std::size_t(e.ref)];
          throw SceneError(r.loc, "ref '" + r.id + "': reference cycle (" +
                                      all_nodes_[std::size_t(e.to)]->describe() +
                                      " would contain itself)");
        }
        if (state[std::size_t(e.to)] == 0) {
          state[std::size_t(e.to)] = 1;
          stack.push_back({e.to, 0});
        }
        continue;
      }
      int h = 1;
      for (const Edge& e : edges[std::size_t(v)]) h = std::max(h, 1 + height[std::size_t(e.to)]);
      if (h > kMaxNesting)
        throw SceneError(all_nodes_[std::size_t(v)]->loc,
                         all_nodes_[std::size_t(v)]->describe() +
                             ": objects and references nest deeper than " +
                             std::to_string(kMaxNesting) + " levels");
      height[std::size_t(v)] = h;
      state[std::size_t(v)] = 2;
      stack.pop_back();
    }
  }

  std::map<std::string, std::string> overrides_;
  InputLimits limits_;
  std::uintmax_t xml_bytes_ = 0;
  uint32_t included_files_ = 0;
  std::map<std::string, SourceLocation> default_locs_;
  std::vector<std::pair<std::string, std::string>> parameters_;
  std::vector<std::string> warnings_;
  std::string sandbox_, main_dir_;
  std::vector<std::string> search_dirs_;
  std::vector<std::string> include_stack_;
  std::vector<std::unique_ptr<SourceFile>> sources_;
  std::shared_ptr<SceneNode> root_;
  std::vector<SceneNode*> all_nodes_;
  std::map<std::string, std::shared_ptr<SceneNode>> ids_;
  std::map<std::string, SourceLocation> id_locs_;
  std::vector<PendingRef> pending_;
};

}  // namespace

SceneDescription load_scene_description(const std::string& path,
                                        const std::map<std::string, std::string>& overrides,
                                        const std::string& sandbox_dir,
                                        const InputLimits& limits) {
  Loader loader(overrides, sandbox_dir, limits);
  std::string text = loader.read_xml(path, SourceLocation{path, 0}, "scene file");
  return loader.load(std::move(text), path);
}

SceneDescription parse_scene_description(const std::string& xml_text,
                                         const std::string& virtual_path,
                                         const std::map<std::string, std::string>& overrides,
                                         const std::string& sandbox_dir,
                                         const InputLimits& limits) {
  Loader loader(overrides, sandbox_dir, limits);
  loader.count_xml_bytes(xml_text.size(), SourceLocation{virtual_path, 0}, "scene text");
  return loader.load(xml_text, virtual_path);
}

}  // namespace spectra
