// Attribute and value reading for the Mitsuba 3 XML loader: `$name` substitution, attribute
// checks, and the parsing of property values and transform operations, each error naming
// file:line (see xml_parser.cpp for the loader itself).
#include "scene/xml_values.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "scene/scene_paths.h"

namespace spectra::scene {

namespace {

// A `$a$a$a` default chain grows geometrically; cap what one attribute may expand to.
constexpr std::size_t kMaxAttributeChars = std::size_t(1) << 20;
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(512) << 20;

}  // namespace

bool is_transform_op(const std::string& tag) {
  return tag == "translate" || tag == "rotate" || tag == "scale" || tag == "matrix" ||
         tag == "lookat";
}

std::string read_text_file(const std::string& path, const SourceLocation& where,
                           const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw SceneError(where, what + ": '" + path + "' does not exist or is not a file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size > kMaxFileBytes)
    throw SceneError(where, what + ": '" + path + "' is too large (limit 512 MiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(where, what + ": cannot open '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string XmlReader::substitute(const SourceFile& f, const pugi::xml_node& n,
                                  const char* attr_name, const std::string& raw) {
  if (raw.find('$') == std::string::npos) return raw;
  std::string out;
  std::size_t i = 0;
  while (i < raw.size()) {
    if (raw[i] != '$') {
      out += raw[i++];
      continue;
    }
    const ParameterTable::Entry* best = known_.longest_match(std::string_view(raw).substr(i + 1));
    if (!best) {
      std::size_t j = i + 1;
      while (j < raw.size() && (std::isalnum(static_cast<unsigned char>(raw[j])) ||
                                raw[j] == '_' || raw[j] == '-' || raw[j] == '.'))
        ++j;
      const std::string ident = raw.substr(i + 1, j - i - 1);
      if (ident.empty())
        throw SceneError(loc_of(f, n), "attribute '" + std::string(attr_name) + "': '" + raw +
                                           "' has a '$' not followed by a parameter name");
      throw SceneError(loc_of(f, n),
                       "parameter '$" + ident + "' (in attribute '" + attr_name +
                           "'): undefined; declare it with <default name=\"" + ident +
                           "\" value=\"...\"/> before its use, or pass -D " + ident + "=...");
    }
    used_params_.insert(best->first);
    out += best->second;
    i += 1 + best->first.size();
    if (out.size() > kMaxAttributeChars)
      throw SceneError(loc_of(f, n), "attribute '" + std::string(attr_name) +
                                         "': longer than 1 MiB after $ substitution");
  }
  return out;
}

bool XmlReader::has_attr(const pugi::xml_node& n, const char* name) {
  return bool(n.attribute(name));
}

std::string XmlReader::attr(const SourceFile& f, const pugi::xml_node& n, const char* name) {
  return substitute(f, n, name, n.attribute(name).value());
}

std::string XmlReader::required_attr(const SourceFile& f, const pugi::xml_node& n, const char* name,
                                     const std::string& what) {
  if (!n.attribute(name))
    throw SceneError(loc_of(f, n), what + ": missing attribute '" + name + "'");
  return attr(f, n, name);
}

void XmlReader::check_attributes(const SourceFile& f, const pugi::xml_node& n,
                                 std::initializer_list<const char*> allowed) {
  for (pugi::xml_attribute a : n.attributes()) {
    bool ok = false;
    for (const char* name : allowed) ok = ok || std::string(a.name()) == name;
    if (!ok) {
      std::string list;
      for (const char* name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
      throw SceneError(loc_of(f, n), "element '" + std::string(n.name()) +
                                         "': unexpected attribute '" + a.name() +
                                         "' (allowed: " + list + ")");
    }
  }
}

void XmlReader::no_children(const SourceFile& f, const pugi::xml_node& n, const std::string& what) {
  for (pugi::xml_node c : n.children()) {
    if (c.type() == pugi::node_element)
      throw SceneError(loc_of(f, c), "element '" + std::string(c.name()) + "': " + what +
                                         " cannot contain elements");
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata)
      throw SceneError(loc_of(f, c), what + ": unexpected text '" +
                                         std::string(c.value()).substr(0, 40) + "'");
  }
}

// The `name` of a property or nested object, upgraded for pre-2.0 scenes.
std::string XmlReader::read_name(const SourceFile& f, const pugi::xml_node& n,
                                 const SceneNode& parent, bool required, const std::string& what) {
  if (!n.attribute("name")) {
    if (required) throw SceneError(loc_of(f, n), what + ": missing attribute 'name'");
    return "";
  }
  std::string name = attr(f, n, "name");
  if (name.empty()) throw SceneError(loc_of(f, n), what + ": attribute 'name' is empty");
  if (f.legacy) {
    name = camel_to_snake(name);
    if (name == "diffuse_reflectance" && parent.category == "bsdf" && parent.type == "diffuse")
      name = "reflectance";
  }
  return name;
}

double XmlReader::number(const SourceFile& f, const pugi::xml_node& n, const std::string& token,
                         const std::string& what) {
  double v = 0;
  std::string reason;
  if (!parse_finite_double(token, v, reason))
    throw SceneError(loc_of(f, n), what + ": value '" + token + "' " + reason);
  return v;
}

// "x, y, z" or one value broadcast to all three (Mitsuba's expand_value_to_xyz).
Vec3 XmlReader::triple(const SourceFile& f, const pugi::xml_node& n, const std::string& text,
                       const std::string& what, bool allow_broadcast) {
  const std::vector<std::string> t = tokenize_list(text);
  if (t.size() == 1 && allow_broadcast) {
    const float v = float(number(f, n, t[0], what));
    return Vec3(v, v, v);
  }
  if (t.size() != 3)
    throw SceneError(loc_of(f, n), what + ": '" + text + "' must have " +
                                       (allow_broadcast ? "1 or 3" : "3") + " values");
  return Vec3(float(number(f, n, t[0], what)), float(number(f, n, t[1], what)),
              float(number(f, n, t[2], what)));
}

// x/y/z attributes, or `value` (1 or 3 numbers). Missing components take `fill`; with
// `require_all`, all three must be given.
Vec3 XmlReader::xyz(const SourceFile& f, const pugi::xml_node& n, const std::string& what,
                    float fill, bool require_all) {
  const bool any_xyz = has_attr(n, "x") || has_attr(n, "y") || has_attr(n, "z");
  if (has_attr(n, "value")) {
    if (any_xyz)
      throw SceneError(loc_of(f, n), what + ": give either 'value' or 'x'/'y'/'z', not both");
    return triple(f, n, attr(f, n, "value"), what, true);
  }
  if (!any_xyz)
    throw SceneError(loc_of(f, n), what + ": missing attribute 'value' or 'x'/'y'/'z'");
  Vec3 v(fill, fill, fill);
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (has_attr(n, names[i]))
      v[i] = float(number(f, n, attr(f, n, names[i]), what));
    else if (require_all)
      throw SceneError(loc_of(f, n), what + ": missing attribute '" + names[i] + "'");
  }
  return v;
}

void XmlReader::parse_spectrum_value(const SourceFile& f, const pugi::xml_node& x,
                                     const std::string& text, const std::string& what,
                                     Property& p) {
  const std::vector<std::string> tokens = tokenize_list(text);
  if (tokens.size() == 1 && tokens[0].find(':') == std::string::npos) {
    p.values = {number(f, x, tokens[0], what)};
    return;
  }
  for (const std::string& token : tokens) {
    const std::size_t colon = token.find(':');
    if (colon == std::string::npos || token.find(':', colon + 1) != std::string::npos)
      throw SceneError(loc_of(f, x), what + ": '" + token +
                                         "' is not a wavelength:value pair (e.g. 500:0.3)");
    p.wavelengths_nm.push_back(number(f, x, token.substr(0, colon), what));
    p.values.push_back(number(f, x, token.substr(colon + 1), what));
  }
  check_spectrum_table(loc_of(f, x), what, p);
}

// A file of "wavelength value" lines; '#' starts a comment (Mitsuba's spectrum_from_file).
void XmlReader::parse_spectrum_file(const SourceFile& f, const pugi::xml_node& x,
                                    const std::string& name, const std::string& what,
                                    const std::vector<std::string>& dirs, Property& p) {
  const std::string path = resolve_relative_file(name, dirs, loc_of(f, x), what, root_dir_);
  require_inside_root(path, root_dir_, loc_of(f, x), what, name);
  const std::string text = read_text_file(path, loc_of(f, x), what);
  files_read_.push_back(path);
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    const std::vector<std::string> t = tokenize_list(line);
    if (t.empty()) continue;
    const SourceLocation at{path, line_no};
    if (t.size() != 2)
      throw SceneError(at, "spectrum file of " + what +
                               ": expected 'wavelength value' on each line, got '" + line + "'");
    double v[2];
    for (int i = 0; i < 2; ++i) {
      std::string reason;
      if (!parse_finite_double(t[i], v[i], reason))
        throw SceneError(at, "spectrum file of " + what + ": '" + t[i] + "' " + reason);
    }
    p.wavelengths_nm.push_back(v[0]);
    p.values.push_back(v[1]);
  }
  check_spectrum_table(SourceLocation{path, 0}, what, p);
}

void XmlReader::check_spectrum_table(const SourceLocation& loc, const std::string& what,
                                     const Property& p) {
  if (p.wavelengths_nm.size() < 2)
    throw SceneError(loc, what + ": a tabulated spectrum needs at least two wavelength:value "
                                 "pairs");
  for (std::size_t i = 0; i < p.wavelengths_nm.size(); ++i) {
    if (p.wavelengths_nm[i] <= 0)
      throw SceneError(loc, what + ": wavelength " + std::to_string(p.wavelengths_nm[i]) +
                                " nm is not positive");
    if (i > 0 && p.wavelengths_nm[i] <= p.wavelengths_nm[i - 1])
      throw SceneError(loc, what + ": wavelengths must increase (" +
                                std::to_string(p.wavelengths_nm[i - 1]) + " nm is followed by " +
                                std::to_string(p.wavelengths_nm[i]) + " nm)");
  }
}

Transform XmlReader::transform_op(const SourceFile& f, const pugi::xml_node& c,
                                  const std::string& op, const std::string& transform_what) {
  const std::string what = op + " in " + transform_what;
  if (op == "translate") {
    check_attributes(f, c, {"x", "y", "z", "value"});
    return Transform::translate(xyz(f, c, what, 0.0f, false));
  }
  if (op == "scale") {
    check_attributes(f, c, {"x", "y", "z", "value"});
    const Vec3 s = xyz(f, c, what, 1.0f, false);
    if (s.x == 0 || s.y == 0 || s.z == 0)
      throw SceneError(loc_of(f, c), what + ": a scale factor of 0 flattens the object "
                                            "(the transform must be invertible)");
    return Transform::scale(s);
  }
  if (op == "rotate") {
    check_attributes(f, c, {"x", "y", "z", "value", "angle"});
    const Vec3 axis = xyz(f, c, what, 0.0f, false);
    if (axis.x == 0 && axis.y == 0 && axis.z == 0)
      throw SceneError(loc_of(f, c), what + ": the rotation axis is zero");
    const double angle_degrees = number(f, c, required_attr(f, c, "angle", what), what);
    return Transform::rotate(axis, angle_degrees);
  }
  if (op == "matrix") {
    check_attributes(f, c, {"value"});
    const std::string text = required_attr(f, c, "value", what);
    const std::vector<std::string> t = tokenize_list(text);
    if (t.size() != 16 && t.size() != 9)
      throw SceneError(loc_of(f, c), what + ": expected 16 or 9 values (row-major), got " +
                                         std::to_string(t.size()));
    const int n = t.size() == 16 ? 4 : 3;
    Transform::Matrix m{};
    for (int i = 0; i < 4; ++i) m[i][i] = 1.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m[i][j] = number(f, c, t[std::size_t(i * n + j)], what);
    return Transform(m);  // throws std::invalid_argument when singular
  }
  // lookat
  check_attributes(f, c, {"origin", "target", "up"});
  const Vec3 origin = triple(f, c, required_attr(f, c, "origin", what), what, false);
  const Vec3 target = triple(f, c, required_attr(f, c, "target", what), what, false);
  const Vec3 d(target.x - origin.x, target.y - origin.y, target.z - origin.z);
  const double d2 = double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z;
  if (!(d2 > 0)) throw SceneError(loc_of(f, c), what + ": origin and target coincide");
  Vec3 up;
  if (has_attr(c, "up")) {
    up = triple(f, c, attr(f, c, "up"), what, false);
  } else {
    // Mitsuba picks any vector perpendicular to the view direction when `up` is absent.
    const Vec3 a = std::fabs(d.x) < std::fabs(d.y)
                       ? (std::fabs(d.x) < std::fabs(d.z) ? Vec3(1, 0, 0) : Vec3(0, 0, 1))
                       : (std::fabs(d.y) < std::fabs(d.z) ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
    up = cross(d, a);
  }
  const Vec3 left = cross(up, d);
  const double l2 = double(left.x) * left.x + double(left.y) * left.y + double(left.z) * left.z;
  const double u2 = double(up.x) * up.x + double(up.y) * up.y + double(up.z) * up.z;
  if (!(l2 > 1e-12 * u2 * d2) || !(u2 > 0))
    throw SceneError(loc_of(f, c), what + ": 'up' is zero or parallel to the view direction");
  return Transform::look_at(origin, target, up);
}

void XmlReader::read_property_value(const SourceFile& f, const pugi::xml_node& x,
                                    const std::string& tag, const std::string& what,
                                    const std::vector<std::string>& file_dirs, Property& p) {
  no_children(f, x, what);
  if (tag == "float" || tag == "integer" || tag == "boolean" || tag == "string") {
    check_attributes(f, x, {"name", "value"});
    const std::string value = required_attr(f, x, "value", what);
    if (tag == "float") {
      p.type = PropertyType::Float;
      p.number = number(f, x, value, what);
    } else if (tag == "integer") {
      p.type = PropertyType::Integer;
      int64_t v = 0;
      std::string reason;
      if (!parse_integer(value, v, reason))
        throw SceneError(p.loc, what + ": value '" + value + "' " + reason);
      p.number = double(v);
    } else if (tag == "boolean") {
      p.type = PropertyType::Boolean;
      std::string lower;
      for (char c : value) lower += char(std::tolower(static_cast<unsigned char>(c)));
      if (lower != "true" && lower != "false")
        throw SceneError(p.loc, what + ": value '" + value + "' must be true or false");
      p.boolean = lower == "true";
    } else {
      p.type = PropertyType::String;
      p.text = value;
    }
  } else if (tag == "point" || tag == "vector") {
    check_attributes(f, x, {"name", "value", "x", "y", "z"});
    p.type = tag == "point" ? PropertyType::Point : PropertyType::Vector;
    p.vec = xyz(f, x, what, 0.0f, /*require_all=*/true);
  } else if (tag == "rgb" || tag == "color") {
    check_attributes(f, x, {"name", "value"});
    p.type = PropertyType::Rgb;
    p.vec = triple(f, x, required_attr(f, x, "value", what), what, true);
  } else {  // spectrum without `type`
    check_attributes(f, x, {"name", "value", "filename"});
    p.type = PropertyType::Spectrum;
    if (has_attr(x, "value") == has_attr(x, "filename"))
      throw SceneError(p.loc, what + ": give exactly one of 'value' or 'filename'");
    if (has_attr(x, "value"))
      parse_spectrum_value(f, x, attr(f, x, "value"), what, p);
    else
      parse_spectrum_file(f, x, attr(f, x, "filename"), what, file_dirs, p);
  }
}

Transform XmlReader::read_transform_ops(const SourceFile& f, const pugi::xml_node& x,
                                        const std::string& what) {
  Transform t;
  for (pugi::xml_node c : x.children()) {
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata)
      throw SceneError(loc_of(f, c), what + ": unexpected text '" +
                                         std::string(c.value()).substr(0, 40) + "'");
    if (c.type() != pugi::node_element) continue;
    std::string op = c.name();
    if (f.legacy && op == "lookAt") op = "lookat";
    if (!is_transform_op(op))
      throw SceneError(loc_of(f, c), "element '" + op + "' in " + what +
                                         ": only translate, rotate, scale, matrix and lookat "
                                         "may appear in a <transform>");
    no_children(f, c, op);
    try {
      t = transform_op(f, c, op, what) * t;
    } catch (const std::invalid_argument& e) {
      throw SceneError(loc_of(f, c), op + " in " + what + ": " + e.what());
    }
  }
  return t;
}

}  // namespace spectra::scene
