// Stanford PLY reader and writer (binary little endian, binary big endian and ASCII).
//
// Format reference: Greg Turk, "The PLY Polygon File Format" (1994), as distributed with the
// original ply.c, and Paul Bourke's summary at paulbourke.net/dataformats/ply/. A file is a text
// header (`ply`, `format`, `comment`/`obj_info`, `element NAME COUNT`, `property TYPE NAME`,
// `property list COUNT_TYPE ITEM_TYPE NAME`, `end_header`) followed by the elements in header
// order, each element's records holding its properties in header order.
//
// What is read (matching Mitsuba 3's `ply` shape, src/shapes/ply.cpp):
//   vertex: x y z (required), nx ny nz (all three, else no normals), and texture coordinates
//           named u v, texture_u texture_v or s t (first complete pair wins; not flipped, as in
//           Mitsuba). Any scalar type is accepted and converted to float.
//   face:   the list `vertex_indices` or `vertex_index` (any integral count and item type);
//           polygons are fan-triangulated, faces with fewer than three corners are dropped.
//   Every other scalar property of those two elements becomes a mesh attribute (ply_attributes.h,
//   Mitsuba's vertex_*/face_* attributes); other elements and lists are skipped.
//
// Untrusted counts are checked against the bytes the file actually has before anything is
// allocated: a binary record needs at least its fixed-size part, an ASCII record at least one
// character plus a separator per value. The whole file is read into memory first (after its size
// and magic are checked), and the binary vertex and face loops have fast paths for the layout
// Blender's exporters write (float properties, `list uchar int|uint`), so a million triangles
// take tens of milliseconds.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "shapes/ply_attributes.h"
#include "scene/file_bytes.h"
#include "spectra/shapes/mesh.h"

namespace spectra {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& reason) { fail_file("PLY file", path, reason); }


// ---------------------------------------------------------------------------------------------
// Header

enum class PlyType : uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 0;
}

bool is_integral(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

// Names from Turk's specification plus the sized aliases of later writers (rply, Blender).
bool parse_type(std::string_view name, PlyType* t) {
  struct Entry { const char* name; PlyType type; };
  static const Entry kTypes[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},      {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},    {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},  {"int", PlyType::Int32},
      {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},    {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const Entry& e : kTypes) {
    if (name == e.name) {
      *t = e.type;
      return true;
    }
  }
  return false;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;  // item type for lists
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
  int find(std::string_view prop_name) const {
    for (size_t i = 0; i < properties.size(); ++i)
      if (properties[i].name == prop_name) return static_cast<int>(i);
    return -1;
  }
};

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  size_t body_offset = 0;
};

std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

// `limits` bound the element and property lines: the header is parsed before any count is
// checked against the body, and every element costs a pass of the body reader even when empty.
PlyHeader parse_header(const std::string& path, const std::vector<uint8_t>& bytes,
                       const InputLimits& limits) {
  const char* data = reinterpret_cast<const char*>(bytes.data());
  const std::string_view text(data, bytes.size());

  PlyHeader header;
  std::set<std::string, std::less<>> element_names;  // duplicates found in log time, not linear
  uint64_t property_count = 0;
  bool have_format = false;
  size_t pos = 0;
  for (size_t line_number = 1;; ++line_number) {
    if (pos >= text.size()) fail(path, "header is not terminated by 'end_header'");
    size_t eol = text.find('\n', pos);
    const bool last_line = eol == std::string_view::npos;
    if (last_line) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = last_line ? text.size() : eol + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const auto where = [&] { return "header line " + std::to_string(line_number) + ": "; };

    if (line_number == 1) {
      if (line != "ply") fail(path, where() + "first line must be 'ply'");
      continue;
    }
    const std::vector<std::string_view> tok = split_whitespace(line);
    if (tok.empty()) fail(path, where() + "empty header line");
    const std::string_view keyword = tok[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      if (tok.size() != 1) fail(path, where() + "unexpected text after 'end_header'");
      if (!have_format) fail(path, "header has no 'format' line");
      header.body_offset = pos;
      return header;
    }
    if (keyword == "format") {
      if (have_format) fail(path, where() + "second 'format' line");
      if (tok.size() != 3) fail(path, where() + "expected 'format <type> 1.0'");
      if (tok[1] == "ascii") header.format = PlyFormat::Ascii;
      else if (tok[1] == "binary_little_endian") header.format = PlyFormat::BinaryLittleEndian;
      else if (tok[1] == "binary_big_endian") header.format = PlyFormat::BinaryBigEndian;
      else fail(path, where() + "unknown format '" + std::string(tok[1]) + "'");
      if (tok[2] != "1.0")
        fail(path, where() + "unsupported version '" + std::string(tok[2]) + "'");
      have_format = true;
    } else if (keyword == "element") {
      if (tok.size() != 3) fail(path, where() + "expected 'element <name> <count>'");
      PlyElement element;
      element.name = std::string(tok[1]);
      const auto [ptr, ec] = std::from_chars(tok[2].data(), tok[2].data() + tok[2].size(),
                                             element.count);
      if (ec != std::errc() || ptr != tok[2].data() + tok[2].size())
        fail(path, where() + "invalid element count '" + std::string(tok[2]) + "'");
      if (!element_names.insert(element.name).second)
        fail(path, where() + "duplicate element '" + element.name + "'");
      if (header.elements.size() >= limits.max_ply_elements)
        fail(path, where() + "more than max_ply_elements = " +
                       std::to_string(limits.max_ply_elements) + " elements in the header");
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) fail(path, where() + "property before any element");
      if (++property_count > limits.max_ply_properties)
        fail(path, where() + "more than max_ply_properties = " +
                       std::to_string(limits.max_ply_properties) + " properties in the header");
      PlyProperty prop;
      if (tok.size() == 5 && tok[1] == "list") {
        prop.is_list = true;
        if (!parse_type(tok[2], &prop.count_type))
          fail(path, where() + "unknown type '" + std::string(tok[2]) + "'");
        if (!parse_type(tok[3], &prop.type))
          fail(path, where() + "unknown type '" + std::string(tok[3]) + "'");
        if (!is_integral(prop.count_type))
          fail(path, where() + "list count type must be an integer type");
        prop.name = std::string(tok[4]);
      } else if (tok.size() == 3 && tok[1] != "list") {
        if (!parse_type(tok[1], &prop.type))
          fail(path, where() + "unknown type '" + std::string(tok[1]) + "'");
        prop.name = std::string(tok[2]);
      } else {
        fail(path, where() + "expected 'property <type> <name>' or "
                             "'property list <count type> <item type> <name>'");
      }
      header.elements.back().properties.push_back(std::move(prop));
    } else {
      fail(path, where() + "unknown header keyword '" + std::string(keyword) + "'");
    }
  }
}

// What the loader takes from the vertex and face elements.
struct VertexBinding {
  int position[3] = {-1, -1, -1};
  int normal[3] = {-1, -1, -1};  // all three or none
  int uv[2] = {-1, -1};          // both or none
};

VertexBinding bind_vertex(const std::string& path, const PlyElement& vertex) {
  VertexBinding b;
  const auto scalar = [&](const char* name) {
    const int i = vertex.find(name);
    if (i >= 0 && vertex.properties[i].is_list)
      fail(path, std::string("vertex property '") + name + "' is a list, expected a scalar");
    return i;
  };
  const char* xyz[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    b.position[k] = scalar(xyz[k]);
    if (b.position[k] < 0)
      fail(path, std::string("vertex element has no '") + xyz[k] + "' property");
  }
  const int n[3] = {scalar("nx"), scalar("ny"), scalar("nz")};
  if (n[0] >= 0 && n[1] >= 0 && n[2] >= 0) std::copy(n, n + 3, b.normal);
  const char* uv_names[3][2] = {{"u", "v"}, {"texture_u", "texture_v"}, {"s", "t"}};
  for (const auto& names : uv_names) {
    const int u = scalar(names[0]), v = scalar(names[1]);
    if (u >= 0 && v >= 0) {
      b.uv[0] = u;
      b.uv[1] = v;
      break;
    }
  }
  return b;
}

int bind_face(const std::string& path, const PlyElement& face) {
  int i = face.find("vertex_indices");
  if (i < 0) i = face.find("vertex_index");
  if (i < 0) fail(path, "face element has no 'vertex_indices' or 'vertex_index' list");
  const PlyProperty& p = face.properties[i];
  if (!p.is_list) fail(path, "face property '" + p.name + "' must be a list");
  if (!is_integral(p.type))
    fail(path, "face property '" + p.name + "' has a non-integer item type");
  return i;
}

// An ASCII body of max_file_bytes can hold a value per two bytes, which decode to four or more:
// the arrays the header's counts ask for are bounded by the caller's budget before the body is
// read. A face gives at least one triangle (12 bytes of indices).
void check_declared_size(const std::string& path, const PlyElement& vertex,
                         const VertexBinding& binding, const PlyElement& face,
                         const InputLimits& limits, uint64_t attribute_bytes_per_vertex,
                         uint64_t attribute_bytes_per_face) {
  const uint64_t max_mesh_bytes = limits.max_mesh_bytes;
  const uint64_t vertex_bytes = sizeof(Vec3) + (binding.normal[0] >= 0 ? sizeof(Vec3) : 0) +
                                (binding.uv[0] >= 0 ? sizeof(Vec2) : 0) + attribute_bytes_per_vertex;
  // The vertex count is below 2^32 here; capping the face count at 2^58 keeps the sum in 64 bits
  // (the body check refuses such a count anyway).
  const uint64_t needed =
      vertex.count * vertex_bytes + std::min<uint64_t>(face.count, uint64_t(1) << 58) * (12 + attribute_bytes_per_face);
  if (needed > max_mesh_bytes)
    fail(path, "the header declares " + std::to_string(vertex.count) + " vertices and " +
                   std::to_string(face.count) + " faces (at least " + std::to_string(needed) +
                   " bytes once read), more than max_mesh_bytes = " +
                   std::to_string(max_mesh_bytes));
  if (const std::string excess = claim_scene_bytes(limits, needed, "the header's declared vertices and faces");
      !excess.empty())
    fail(path, excess);
}

std::string index_error(uint64_t face, int64_t index, size_t vertex_count) {
  return "face " + std::to_string(face) + " references vertex " + std::to_string(index) +
         ", out of range (the file has " + std::to_string(vertex_count) + " vertices)";
}

// Appends the fan (c0, c_k, c_k+1) of one polygon after validating each corner.
struct FanBuilder {
  std::vector<uint32_t>* indices;
  size_t vertex_count;
  uint32_t first = 0, previous = 0;
  uint64_t corner = 0;
  bool add(int64_t index) {  // false when out of range
    if (index < 0 || static_cast<uint64_t>(index) >= vertex_count) return false;
    const uint32_t i = static_cast<uint32_t>(index);
    if (corner == 0) first = i;
    else if (corner >= 2) indices->insert(indices->end(), {first, previous, i});
    previous = i;
    ++corner;
    return true;
  }
};

// ---------------------------------------------------------------------------------------------
// Binary body

constexpr bool kHostLittleEndian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

template <typename T, bool Swap>
inline T load(const uint8_t* p) {
  uint8_t b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (Swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

// Only called for integral types (checked when binding).
template <bool Swap>
int64_t load_integer(const uint8_t* p, PlyType t) {
  switch (t) {
    case PlyType::Int8: return load<int8_t, Swap>(p);
    case PlyType::UInt8: return load<uint8_t, Swap>(p);
    case PlyType::Int16: return load<int16_t, Swap>(p);
    case PlyType::UInt16: return load<uint16_t, Swap>(p);
    case PlyType::Int32: return load<int32_t, Swap>(p);
    case PlyType::UInt32: return load<uint32_t, Swap>(p);
    default: return -1;
  }
}

// Any type as a double; the integers (at most 32 bits) are exact in it.
template <bool Swap>
double load_real(const uint8_t* p, PlyType t) {
  if (t == PlyType::Float32) return load<float, Swap>(p);
  if (t == PlyType::Float64) return load<double, Swap>(p);
  return double(load_integer<Swap>(p, t));
}

class BinaryReader {
 public:
  BinaryReader(const std::string& path, const uint8_t* begin, const uint8_t* end, PlyAttributeSink* vertex_attributes,
               PlyAttributeSink* face_attributes)
      : path_(path), p_(begin), end_(end), vertex_attributes_(vertex_attributes), face_attributes_(face_attributes) {}

  template <bool Swap>
  void read_element(const PlyElement& e, bool is_vertex, bool is_face, TriangleMesh* mesh,
                    size_t vertex_count) {
    // Fixed-size part of one record: scalars plus list counts. It bounds the count below.
    size_t min_record = 0;
    bool has_list = false;
    for (const PlyProperty& p : e.properties) {
      min_record += p.is_list ? type_size(p.count_type) : type_size(p.type);
      has_list |= p.is_list;
    }
    if (e.count == 0 || min_record == 0) return;  // nothing stored
    if (e.count > remaining() / min_record)
      fail(path_, "element '" + e.name + "' declares " + std::to_string(e.count) +
                      " records, more than the " + std::to_string(remaining()) +
                      " remaining bytes can hold (truncated file?)");
    if (is_vertex) {
      read_vertices<Swap>(e, has_list, min_record, mesh);
    } else if (is_face) {
      read_faces<Swap>(e, mesh, vertex_count);
    } else if (!has_list) {
      p_ += e.count * min_record;
    } else {
      for (uint64_t r = 0; r < e.count; ++r)
        for (const PlyProperty& p : e.properties) skip_property<Swap>(e, p);
    }
  }

 private:
  size_t remaining() const { return static_cast<size_t>(end_ - p_); }
  void need(size_t bytes, const PlyElement& e) const {
    if (bytes > remaining())
      fail(path_, "unexpected end of file inside element '" + e.name + "' (truncated file?)");
  }

  template <bool Swap>
  void skip_property(const PlyElement& e, const PlyProperty& p) {
    if (!p.is_list) {
      need(type_size(p.type), e);
      p_ += type_size(p.type);
      return;
    }
    need(type_size(p.count_type), e);
    const int64_t n = load_integer<Swap>(p_, p.count_type);
    p_ += type_size(p.count_type);
    if (n < 0) fail(path_, "negative list length in element '" + e.name + "'");
    const uint64_t bytes = static_cast<uint64_t>(n) * type_size(p.type);
    need(bytes, e);
    p_ += bytes;
  }

  template <bool Swap>
  void read_vertices(const PlyElement& e, bool has_list, size_t stride, TriangleMesh* mesh) {
    const VertexBinding b = bind_vertex(path_, e);
    const size_t n = e.count;  // bounded by the file size above
    const bool normals = b.normal[0] >= 0, uvs = b.uv[0] >= 0;
    mesh->positions.resize(n);
    if (normals) mesh->normals.resize(n);
    if (uvs) mesh->uvs.resize(n);
    if (!has_list) {
      // Fixed stride: read the bound properties at precomputed offsets.
      std::vector<size_t> offset(e.properties.size());
      for (size_t i = 1; i < offset.size(); ++i)
        offset[i] = offset[i - 1] + type_size(e.properties[i - 1].type);
      int used[8];
      int count = 0;
      for (int k = 0; k < 3; ++k) used[count++] = b.position[k];
      if (normals) for (int k = 0; k < 3; ++k) used[count++] = b.normal[k];
      if (uvs) for (int k = 0; k < 2; ++k) used[count++] = b.uv[k];
      bool all_float = true;
      size_t off[8];
      PlyType type[8];
      for (int k = 0; k < count; ++k) {
        off[k] = offset[used[k]];
        type[k] = e.properties[used[k]].type;
        all_float &= type[k] == PlyType::Float32;
      }
      float v[8];
      for (size_t i = 0; i < n; ++i) {
        const uint8_t* rec = p_ + i * stride;
        if (all_float) {
          for (int k = 0; k < count; ++k) v[k] = load<float, Swap>(rec + off[k]);
        } else {
          for (int k = 0; k < count; ++k)
            v[k] = static_cast<float>(load_real<Swap>(rec + off[k], type[k]));
        }
        mesh->positions[i] = Vec3(v[0], v[1], v[2]);
        if (normals) mesh->normals[i] = Vec3(v[3], v[4], v[5]);
        if (uvs) mesh->uvs[i] = Vec2(v[normals ? 6 : 3], v[normals ? 7 : 4]);
      }
      PlyAttributeSink& attributes = *vertex_attributes_;
      if (!attributes.empty()) {
        attributes.reserve_records(n);
        for (size_t i = 0; i < n; ++i)
          for (size_t j = 0; j < e.properties.size(); ++j)
            if (attributes.wants(j))
              attributes.set(i, j, static_cast<float>(load_real<Swap>(p_ + i * stride + offset[j], e.properties[j].type)));
      }
      p_ += n * stride;
      return;
    }
    // Records with lists (rare in vertex elements): walk property by property.
    vertex_attributes_->reserve_records(n);
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = 0; j < e.properties.size(); ++j) {
        const PlyProperty& p = e.properties[j];
        if (p.is_list) {
          skip_property<Swap>(e, p);
          continue;
        }
        need(type_size(p.type), e);
        const float value = static_cast<float>(load_real<Swap>(p_, p.type));
        p_ += type_size(p.type);
        if (vertex_attributes_->wants(j)) vertex_attributes_->set(i, j, value);
        const int jj = static_cast<int>(j);
        for (int k = 0; k < 3; ++k) {
          if (jj == b.position[k]) mesh->positions[i][k] = value;
          if (normals && jj == b.normal[k]) mesh->normals[i][k] = value;
        }
        if (uvs && jj == b.uv[0]) mesh->uvs[i].x = value;
        if (uvs && jj == b.uv[1]) mesh->uvs[i].y = value;
      }
    }
  }

  template <bool Swap>
  void read_faces(const PlyElement& e, TriangleMesh* mesh, size_t vertex_count) {
    const int list = bind_face(path_, e);
    const PlyProperty& lp = e.properties[list];
    std::vector<uint32_t>& out = mesh->indices;
    out.reserve(out.size() + 3 * static_cast<size_t>(e.count));
    // Blender's layout: the index list is the only property, `list uchar int|uint`.
    const bool fast = e.properties.size() == 1 && lp.count_type == PlyType::UInt8 &&
                      (lp.type == PlyType::Int32 || lp.type == PlyType::UInt32);
    const uint64_t max_index = lp.type == PlyType::Int32 ? 0x7fffffffu : 0xffffffffu;
    for (uint64_t f = 0; f < e.count; ++f) {
      if (fast) {
        need(1, e);
        const size_t corners = *p_;
        if (corners == 3 && remaining() >= 13) {
          const uint32_t a = load<uint32_t, Swap>(p_ + 1), b = load<uint32_t, Swap>(p_ + 5),
                         c = load<uint32_t, Swap>(p_ + 9);
          // Signed int32 indices that are negative read as > 0x7fffffff here.
          const uint64_t bad = std::max<uint64_t>({a, b, c});
          if (bad >= vertex_count || bad > max_index) {
            const uint32_t first_bad = (a >= vertex_count || a > max_index) ? a
                                       : (b >= vertex_count || b > max_index) ? b : c;
            const int64_t shown = lp.type == PlyType::Int32
                                      ? static_cast<int64_t>(static_cast<int32_t>(first_bad))
                                      : static_cast<int64_t>(first_bad);
            fail(path_, index_error(f, shown, vertex_count));
          }
          out.insert(out.end(), {a, b, c});
          p_ += 13;
          continue;
        }
      }
      const size_t triangles_before = out.size();
      for (size_t j = 0; j < e.properties.size(); ++j) {
        const PlyProperty& p = e.properties[j];
        if (face_attributes_->wants(j)) {
          need(type_size(p.type), e);
          face_attributes_->set_pending(j, static_cast<float>(load_real<Swap>(p_, p.type)));
          p_ += type_size(p.type);
          continue;
        }
        if (static_cast<int>(j) != list) {
          skip_property<Swap>(e, p);
          continue;
        }
        need(type_size(p.count_type), e);
        const int64_t corners = load_integer<Swap>(p_, p.count_type);
        p_ += type_size(p.count_type);
        if (corners < 0) fail(path_, "face " + std::to_string(f) + " has a negative corner count");
        const size_t item = type_size(p.type);
        need(static_cast<uint64_t>(corners) * item, e);
        FanBuilder fan{&out, vertex_count};
        for (int64_t k = 0; k < corners; ++k) {
          const int64_t index = load_integer<Swap>(p_, p.type);
          p_ += item;
          if (!fan.add(index)) fail(path_, index_error(f, index, vertex_count));
        }
      }
      if (!face_attributes_->empty()) face_attributes_->commit_face((out.size() - triangles_before) / 3);
    }
  }

  const std::string& path_;
  const uint8_t* p_;
  const uint8_t* end_;
  PlyAttributeSink* vertex_attributes_;
  PlyAttributeSink* face_attributes_;
};

// ---------------------------------------------------------------------------------------------
// ASCII body

class AsciiReader {
 public:
  AsciiReader(const std::string& path, const char* file_begin, const char* body, const char* end,
              PlyAttributeSink* vertex_attributes, PlyAttributeSink* face_attributes)
      : path_(path), file_begin_(file_begin), p_(body), end_(end), vertex_attributes_(vertex_attributes),
        face_attributes_(face_attributes) {}

  void read_element(const PlyElement& e, bool is_vertex, bool is_face, TriangleMesh* mesh,
                    size_t vertex_count) {
    if (e.count == 0 || e.properties.empty()) return;
    // Each value needs at least one character and a separator.
    const size_t max_values = (static_cast<size_t>(end_ - p_) + 1) / 2;
    if (e.count > max_values / e.properties.size())
      fail(path_, "element '" + e.name + "' declares " + std::to_string(e.count) +
                      " records, more than the rest of the file can hold (truncated file?)");
    if (is_vertex) read_vertices(e, mesh);
    else if (is_face) read_faces(e, mesh, vertex_count);
    else
      for (uint64_t r = 0; r < e.count; ++r)
        for (const PlyProperty& p : e.properties) skip_property(e, p);
  }

 private:
  [[noreturn]] void fail_here(const std::string& reason, const char* at) const {
    const size_t line = 1 + static_cast<size_t>(std::count(file_begin_, at, '\n'));
    fail(path_, "line " + std::to_string(line) + ": " + reason);
  }

  std::string_view token(const PlyElement& e) {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
    if (p_ == end_) fail_here("unexpected end of file inside element '" + e.name + "'", p_);
    const char* start = p_;
    while (p_ < end_ && *p_ != ' ' && *p_ != '\t' && *p_ != '\n' && *p_ != '\r') ++p_;
    return std::string_view(start, static_cast<size_t>(p_ - start));
  }

  // The next token as a T, all of it; `what` names T in the message.
  template <typename T>
  T parse_token(const PlyElement& e, const char* what) {
    std::string_view t = token(e);
    if (t.size() > 1 && t[0] == '+') t.remove_prefix(1);  // from_chars rejects a leading '+'
    T v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || ptr != t.data() + t.size())
      fail_here("invalid " + std::string(what) + " '" + std::string(t) + "' in element '" + e.name + "'", t.data());
    return v;
  }

  double real(const PlyElement& e) { return parse_token<double>(e, "number"); }
  int64_t integer(const PlyElement& e) { return parse_token<int64_t>(e, "integer"); }

  int64_t list_length(const PlyElement& e) {
    const char* at = p_;
    const int64_t n = integer(e);
    if (n < 0) fail_here("negative list length in element '" + e.name + "'", at);
    // Every item needs at least two more bytes: reject absurd lengths before looping.
    if (static_cast<uint64_t>(n) > static_cast<uint64_t>(end_ - p_) / 2 + 1)
      fail_here("list length " + std::to_string(n) + " exceeds the rest of the file", at);
    return n;
  }

  void skip_property(const PlyElement& e, const PlyProperty& p) {
    if (!p.is_list) {
      token(e);
      return;
    }
    const int64_t n = list_length(e);
    for (int64_t k = 0; k < n; ++k) token(e);
  }

  void read_vertices(const PlyElement& e, TriangleMesh* mesh) {
    const VertexBinding b = bind_vertex(path_, e);
    const size_t n = e.count;
    const bool normals = b.normal[0] >= 0, uvs = b.uv[0] >= 0;
    mesh->positions.resize(n);
    if (normals) mesh->normals.resize(n);
    if (uvs) mesh->uvs.resize(n);
    vertex_attributes_->reserve_records(n);
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = 0; j < e.properties.size(); ++j) {
        const PlyProperty& p = e.properties[j];
        if (p.is_list) {
          skip_property(e, p);
          continue;
        }
        const float value = static_cast<float>(real(e));
        if (vertex_attributes_->wants(j)) vertex_attributes_->set(i, j, value);
        const int jj = static_cast<int>(j);
        for (int k = 0; k < 3; ++k) {
          if (jj == b.position[k]) mesh->positions[i][k] = value;
          if (normals && jj == b.normal[k]) mesh->normals[i][k] = value;
        }
        if (uvs && jj == b.uv[0]) mesh->uvs[i].x = value;
        if (uvs && jj == b.uv[1]) mesh->uvs[i].y = value;
      }
    }
  }

  void read_faces(const PlyElement& e, TriangleMesh* mesh, size_t vertex_count) {
    const int list = bind_face(path_, e);
    mesh->indices.reserve(mesh->indices.size() + 3 * static_cast<size_t>(e.count));
    for (uint64_t f = 0; f < e.count; ++f) {
      const size_t triangles_before = mesh->indices.size();
      for (size_t j = 0; j < e.properties.size(); ++j) {
        const PlyProperty& p = e.properties[j];
        if (face_attributes_->wants(j)) {
          face_attributes_->set_pending(j, static_cast<float>(real(e)));
          continue;
        }
        if (static_cast<int>(j) != list) {
          skip_property(e, p);
          continue;
        }
        const int64_t corners = list_length(e);
        FanBuilder fan{&mesh->indices, vertex_count};
        for (int64_t k = 0; k < corners; ++k) {
          const char* at = p_;
          const int64_t index = integer(e);
          if (!fan.add(index)) fail_here(index_error(f, index, vertex_count), at);
        }
      }
      if (!face_attributes_->empty()) face_attributes_->commit_face((mesh->indices.size() - triangles_before) / 3);
    }
  }

  const std::string& path_;
  const char* file_begin_;
  const char* p_;
  const char* end_;
  PlyAttributeSink* vertex_attributes_;
  PlyAttributeSink* face_attributes_;
};

// Little-endian stores for write_ply, independent of the host byte order.
void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<uint8_t>(v >> (8 * k)));
}
void put_f32(std::vector<uint8_t>& out, float f) {
  uint32_t v;
  std::memcpy(&v, &f, 4);
  put_u32(out, v);
}

// The sink for `e`'s scalar properties other than those at `used` (indices, −1 for none).
PlyAttributeSink attribute_sink(const PlyElement& e, const std::vector<int>& used) {
  std::vector<std::string> names;
  std::vector<bool> usable;
  for (size_t j = 0; j < e.properties.size(); ++j) {
    names.push_back(e.properties[j].name);
    usable.push_back(!e.properties[j].is_list && std::find(used.begin(), used.end(), int(j)) == used.end());
  }
  return PlyAttributeSink(e.name, names, usable);
}

}  // namespace

TriangleMesh load_ply(const std::string& path, const InputLimits& limits) {
  const std::vector<uint8_t> bytes = read_whole_file(
      path, {"PLY file", "ply", "not a PLY file (no 'ply' magic)"}, limits.max_file_bytes);
  const PlyHeader header = parse_header(path, bytes, limits);

  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  for (const PlyElement& e : header.elements) {
    if (e.name == "vertex") vertex = &e;
    if (e.name == "face") face = &e;
  }
  if (!vertex) fail(path, "no 'vertex' element");
  if (!face) fail(path, "no 'face' element: not a polygon mesh");
  const VertexBinding binding = bind_vertex(path, *vertex);  // a missing x/y/z before the body
  const int face_list = bind_face(path, *face);
  if (vertex->count > 0xffffffffull)
    fail(path, "more than 2^32-1 vertices cannot be indexed with 32-bit indices");
  std::vector<int> vertex_used(binding.position, binding.position + 3);
  for (int k = 0; k < 3; ++k) vertex_used.push_back(binding.normal[k]);
  for (int k = 0; k < 2; ++k) vertex_used.push_back(binding.uv[k]);
  PlyAttributeSink vertex_attributes = attribute_sink(*vertex, vertex_used);
  PlyAttributeSink face_attributes = attribute_sink(*face, {face_list});
  check_declared_size(path, *vertex, binding, *face, limits, vertex_attributes.floats_per_record() * sizeof(float),
                      face_attributes.floats_per_record() * sizeof(float));
  const size_t vertex_count = static_cast<size_t>(vertex->count);

  TriangleMesh mesh;
  if (header.format == PlyFormat::Ascii) {
    const char* text = reinterpret_cast<const char*>(bytes.data());
    AsciiReader reader(path, text, text + header.body_offset, text + bytes.size(), &vertex_attributes,
                       &face_attributes);
    for (const PlyElement& e : header.elements)
      reader.read_element(e, &e == vertex, &e == face, &mesh, vertex_count);
  } else {
    BinaryReader reader(path, bytes.data() + header.body_offset, bytes.data() + bytes.size(), &vertex_attributes,
                        &face_attributes);
    const bool swap = (header.format == PlyFormat::BinaryLittleEndian) != kHostLittleEndian;
    for (const PlyElement& e : header.elements) {
      if (swap) reader.read_element<true>(e, &e == vertex, &e == face, &mesh, vertex_count);
      else reader.read_element<false>(e, &e == vertex, &e == face, &mesh, vertex_count);
    }
  }

  for (size_t i = 0; i < mesh.positions.size(); ++i)
    if (!is_finite(mesh.positions[i]))
      fail(path, "vertex " + std::to_string(i) + " has a non-finite position");
  for (size_t i = 0; i < mesh.normals.size(); ++i)
    if (!is_finite(mesh.normals[i]))
      fail(path, "vertex " + std::to_string(i) + " has a non-finite normal");
  if (mesh.indices.empty()) fail(path, "the mesh has no triangles");
  vertex_attributes.move_into(mesh.attributes);
  face_attributes.move_into(mesh.attributes);
  for (const MeshAttribute& a : mesh.attributes)
    for (size_t i = 0; i < a.values.size(); ++i)
      if (!std::isfinite(a.values[i]))
        fail(path, "attribute '" + a.name + "' of " + (a.per_face ? "triangle " : "vertex ") +
                       std::to_string(i / size_t(a.channels)) + " is not finite");
  return mesh;
}

void write_ply(const std::string& path, const TriangleMesh& mesh) {
  const auto fail_write = [&](const std::string& reason) {
    throw std::runtime_error("write_ply \"" + path + "\": " + reason);
  };
  const size_t n = mesh.positions.size();
  const bool normals = !mesh.normals.empty(), uvs = !mesh.uvs.empty();
  if (normals && mesh.normals.size() != n) fail_write("normal count differs from vertex count");
  if (uvs && mesh.uvs.size() != n) fail_write("uv count differs from vertex count");
  if (mesh.indices.size() % 3 != 0) fail_write("index count is not a multiple of 3");
  for (uint32_t i : mesh.indices)
    if (i >= n) fail_write("index " + std::to_string(i) + " out of range");

  std::string head = "ply\nformat binary_little_endian 1.0\ncomment written by spectra\n";
  head += "element vertex " + std::to_string(n) + "\n";
  head += "property float x\nproperty float y\nproperty float z\n";
  if (normals) head += "property float nx\nproperty float ny\nproperty float nz\n";
  if (uvs) head += "property float u\nproperty float v\n";
  head += "element face " + std::to_string(mesh.triangle_count()) + "\n";
  head += "property list uchar uint vertex_indices\nend_header\n";

  std::vector<uint8_t> body;
  body.reserve(n * 4 * (3 + (normals ? 3 : 0) + (uvs ? 2 : 0)) + mesh.triangle_count() * 13);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) put_f32(body, mesh.positions[i][k]);
    if (normals) for (int k = 0; k < 3; ++k) put_f32(body, mesh.normals[i][k]);
    if (uvs) {
      put_f32(body, mesh.uvs[i].x);
      put_f32(body, mesh.uvs[i].y);
    }
  }
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    body.push_back(3);
    for (int k = 0; k < 3; ++k) put_u32(body, mesh.indices[3 * t + k]);
  }

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) fail_write(std::string("cannot open for writing: ") + std::strerror(errno));
  out.write(head.data(), static_cast<std::streamsize>(head.size()));
  out.write(reinterpret_cast<const char*>(body.data()), static_cast<std::streamsize>(body.size()));
  out.close();
  if (!out) fail_write("write error");
}

}  // namespace spectra
