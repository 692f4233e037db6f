#pragma once
// Attribute and value reading for the Mitsuba 3 XML loader (private to core/src/scene).
// XmlReader owns the `$name` parameter table, because every attribute read goes through
// substitution; the Loader in xml_parser.cpp derives from it and adds the tree, includes and
// references.
#include <map>
#include <set>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "scene/parameter_table.h"
#include "scene/scene_text.h"
#include "spectra/scene/scene_description.h"

namespace spectra::scene {

// One parsed XML file. Kept alive for the whole load, since pugixml nodes point into it.
struct SourceFile {
  std::string display;      // path as the user would name it, used in messages
  std::string dir_abs;      // its folder, absolute and lexically normal
  std::string dir_display;  // its folder as displayed
  std::string text;
  LineIndex lines{std::string_view()};
  pugi::xml_document doc;
  bool legacy = false;  // version < 2.0.0: camelCase names
  std::string version;
};

inline SourceLocation loc_of(const SourceFile& f, const pugi::xml_node& n) {
  return SourceLocation{f.display, f.lines.line_of(n.offset_debug())};
}

bool is_transform_op(const std::string& tag);

// Whole file as text; SceneError at `where` when missing, unreadable or over 512 MiB.
std::string read_text_file(const std::string& path, const SourceLocation& where,
                           const std::string& what);

class XmlReader {
 protected:
  // `$name` substitution: the longest declared name matching after the '$' wins (Mitsuba's
  // rule), using `known_` (overrides, then defaults in document order).
  std::string substitute(const SourceFile& f, const pugi::xml_node& n, const char* attr_name,
                         const std::string& raw);
  static bool has_attr(const pugi::xml_node& n, const char* name);
  std::string attr(const SourceFile& f, const pugi::xml_node& n, const char* name);
  std::string required_attr(const SourceFile& f, const pugi::xml_node& n, const char* name,
                            const std::string& what);
  // SceneError naming the first attribute not in `allowed` (a misspelt attribute is an error).
  static void check_attributes(const SourceFile& f, const pugi::xml_node& n,
                               std::initializer_list<const char*> allowed);
  static void no_children(const SourceFile& f, const pugi::xml_node& n, const std::string& what);
  // The `name` of a property or nested object, upgraded for pre-2.0 scenes.
  std::string read_name(const SourceFile& f, const pugi::xml_node& n, const SceneNode& parent,
                        bool required, const std::string& what);

  double number(const SourceFile& f, const pugi::xml_node& n, const std::string& token,
                const std::string& what);
  // "x, y, z", or (allow_broadcast) one value for all three (Mitsuba's expand_value_to_xyz).
  Vec3 triple(const SourceFile& f, const pugi::xml_node& n, const std::string& text,
              const std::string& what, bool allow_broadcast);
  // x/y/z attributes, or `value` (1 or 3 numbers). Missing components take `fill`; with
  // `require_all`, all three must be given.
  Vec3 xyz(const SourceFile& f, const pugi::xml_node& n, const std::string& what, float fill,
           bool require_all);

  // Value of a float/integer/boolean/string/point/vector/rgb/color/spectrum element into `p`
  // (whose name and loc are set). Spectrum files resolve in `file_dirs`.
  void read_property_value(const SourceFile& f, const pugi::xml_node& x, const std::string& tag,
                           const std::string& what, const std::vector<std::string>& file_dirs,
                           Property& p);
  // The children of a <transform>: each operation left-multiplies the transform so far, so
  // operations apply in the order written.
  Transform read_transform_ops(const SourceFile& f, const pugi::xml_node& x,
                               const std::string& what);

  // The folder no file may leave, symbolic links resolved (scene_paths.h require_inside_root).
  std::string root_dir_;
  ParameterTable known_;                // overrides and the defaults seen so far
  std::set<std::string> used_params_;         // names some `$name` used
  // Absolute paths of the files read besides the main scene (includes, spectrum files), in
  // reading order, so that a client can upload a scene with everything it needs.
  std::vector<std::string> files_read_;

 private:
  void parse_spectrum_value(const SourceFile& f, const pugi::xml_node& x, const std::string& text,
                            const std::string& what, Property& p);
  // A file of "wavelength value" lines; '#' starts a comment (Mitsuba's spectrum_from_file).
  void parse_spectrum_file(const SourceFile& f, const pugi::xml_node& x, const std::string& name,
                           const std::string& what, const std::vector<std::string>& dirs,
                           Property& p);
  static void check_spectrum_table(const SourceLocation& loc, const std::string& what,
                                   const Property& p);
  Transform transform_op(const SourceFile& f, const pugi::xml_node& c, const std::string& op,
                         const std::string& transform_what);
};

}  // namespace spectra::scene
