// Wavefront OBJ loading through tinyobjloader (github.com/tinyobjloader/tinyobjloader, the Debian
// libtinyobjloader-dev build).
//
// Behaviour follows Mitsuba 3's `obj` shape (src/shapes/obj.cpp):
//   - every `o`/`g` group of the file goes into one mesh;
//   - polygons are fan-triangulated around their first corner (Mitsuba does the same, so the
//     triangle order matches its output; tinyobjloader's own quad splitting picks the shorter
//     diagonal instead, so we ask it not to triangulate);
//   - output vertices are the distinct (position, texcoord, normal) index triples, numbered in
//     order of first use, found with a hash map; vertices no face references are dropped;
//   - texture coordinates are flipped to (u, 1 - v): Mitsuba's `flip_tex_coords` defaults to true
//     "for consistence with the Mitsuba 1 behavior", since most OBJ files put v = 0 at the bottom
//     of the image while Mitsuba's bitmaps put it at the top.
// Normals (uvs) are kept only when every face corner has one; otherwise that attribute is dropped
// and the shape computes what it needs. `.mtl` files are not read: materials come from the scene.
//
// tinyobjloader is lenient with numbers ("v 1 x 2" reads x as 0, "v nan" as 0) and does not check
// face indices for int overflow, so mesh_obj_numbers.h checks both first, with line numbers. It
// reports problems such as faces with fewer than three corners only as warnings, which we ignore.
// Its errors are fatal, and indices are range-checked here.
#include <tiny_obj_loader.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "scene/file_bytes.h"
#include "shapes/mesh_obj_numbers.h"
#include "spectra/shapes/mesh.h"

namespace spectra {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& reason) { fail_file("OBJ file", path, reason); }

std::string first_line(const std::string& text) {
  std::string s = text.substr(0, text.find('\n'));
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

struct CornerKey {
  int position, texcoord, normal;  // -1 when the attribute is not used
  bool operator==(const CornerKey& o) const {
    return position == o.position && texcoord == o.texcoord && normal == o.normal;
  }
};

struct CornerHash {
  size_t operator()(const CornerKey& k) const {
    // Multiplicative mixing of the three indices (constants: 64-bit golden ratio and two odd
    // multipliers from splitmix64); collisions only cost a comparison.
    uint64_t h = static_cast<uint32_t>(k.position) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<uint32_t>(k.texcoord) * 0xBF58476D1CE4E5B9ull + (h >> 29);
    h ^= static_cast<uint32_t>(k.normal) * 0x94D049BB133111EBull + (h >> 31);
    return static_cast<size_t>(h ^ (h >> 32));
  }
};

}  // namespace

TriangleMesh load_obj(const std::string& path, const InputLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "file not found");
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a directory, not a file");
  // OBJ has no magic; the size is all that can be checked before tinyobjloader reads it all.
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) fail(path, "cannot determine the file size: " + ec.message());
  if (const std::string excess = file_size_excess(size, limits.max_file_bytes); !excess.empty())
    fail(path, excess);
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open: ") + std::strerror(errno));
  check_obj_numbers(path, in);
  in.clear();
  in.seekg(0);

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warnings, errors;
  // No material reader: `mtllib` lines are ignored. No triangulation: we fan-triangulate below.
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warnings, &errors, &in,
                                   /*readMatFn=*/nullptr, /*triangulate=*/false,
                                   /*default_vcols_fallback=*/false);
  if (!ok || !errors.empty())
    fail(path, errors.empty() ? "tinyobjloader could not parse the file" : first_line(errors));

  const size_t position_count = attrib.vertices.size() / 3;
  const size_t normal_count = attrib.normals.size() / 3;
  const size_t texcoord_count = attrib.texcoords.size() / 2;

  // Validate every corner, and decide which attributes every corner has.
  size_t corner_count = 0, triangle_count = 0;
  bool all_normals = true, all_texcoords = true;
  for (const tinyobj::shape_t& shape : shapes) {
    const tinyobj::mesh_t& m = shape.mesh;
    const std::string face_of =
        shape.name.empty() ? std::string("a face") : "a face of object '" + shape.name + "'";
    size_t corners = 0;
    for (unsigned char n : m.num_face_vertices) {
      corners += n;
      if (n >= 3) triangle_count += n - 2u;
    }
    // tinyobjloader stores corner counts as unsigned char, so a face with more than 255 corners
    // wraps around and the flattened index list no longer matches.
    if (corners != m.indices.size())
      fail(path, face_of + " has more than 255 corners");
    for (const tinyobj::index_t& idx : m.indices) {
      if (idx.vertex_index < 0 || static_cast<size_t>(idx.vertex_index) >= position_count)
        fail(path, face_of + " references vertex position " +
                       std::to_string(static_cast<long long>(idx.vertex_index) + 1) +
                       ", out of range (the file has " + std::to_string(position_count) + ")");
      if (idx.normal_index < -1 || (idx.normal_index >= 0 &&
                                    static_cast<size_t>(idx.normal_index) >= normal_count))
        fail(path, face_of + " references normal " +
                       std::to_string(static_cast<long long>(idx.normal_index) + 1) +
                       ", out of range (the file has " + std::to_string(normal_count) + ")");
      if (idx.texcoord_index < -1 || (idx.texcoord_index >= 0 &&
                                      static_cast<size_t>(idx.texcoord_index) >= texcoord_count))
        fail(path, face_of + " references texture coordinate " +
                       std::to_string(static_cast<long long>(idx.texcoord_index) + 1) +
                       ", out of range (the file has " + std::to_string(texcoord_count) + ")");
      all_normals &= idx.normal_index >= 0;
      all_texcoords &= idx.texcoord_index >= 0;
    }
    corner_count += corners;
  }
  if (triangle_count == 0) fail(path, "the file contains no faces");
  if (corner_count > 0xffffffffull)
    fail(path, "more than 2^32-1 face corners cannot be indexed with 32-bit indices");

  // At most one vertex per corner; tinyobjloader's own arrays are bounded by max_file_bytes.
  const uint64_t vertex_bytes = sizeof(Vec3) + (all_normals ? sizeof(Vec3) : 0) + (all_texcoords ? sizeof(Vec2) : 0);
  if (const std::string excess = claim_scene_bytes(limits, corner_count * vertex_bytes + triangle_count * 12,
                                                   "the mesh's vertex and index arrays");
      !excess.empty())
    fail(path, excess);

  TriangleMesh mesh;
  mesh.indices.reserve(3 * triangle_count);
  std::unordered_map<CornerKey, uint32_t, CornerHash> vertex_of;
  vertex_of.reserve(corner_count);
  std::vector<uint32_t> face;
  for (const tinyobj::shape_t& shape : shapes) {
    const tinyobj::mesh_t& m = shape.mesh;
    size_t offset = 0;
    for (unsigned char n : m.num_face_vertices) {
      face.clear();
      for (size_t k = 0; k < n; ++k) {
        const tinyobj::index_t& idx = m.indices[offset + k];
        const CornerKey key{idx.vertex_index, all_texcoords ? idx.texcoord_index : -1,
                            all_normals ? idx.normal_index : -1};
        const auto [it, inserted] =
            vertex_of.emplace(key, static_cast<uint32_t>(mesh.positions.size()));
        if (inserted) {
          const tinyobj::real_t* p = &attrib.vertices[3 * static_cast<size_t>(key.position)];
          const Vec3 position(static_cast<float>(p[0]), static_cast<float>(p[1]),
                              static_cast<float>(p[2]));
          if (!is_finite(position))
            fail(path, "vertex position " + std::to_string(key.position + 1) + " is not finite");
          mesh.positions.push_back(position);
          if (all_normals) {
            const tinyobj::real_t* q = &attrib.normals[3 * static_cast<size_t>(key.normal)];
            const Vec3 normal(static_cast<float>(q[0]), static_cast<float>(q[1]),
                              static_cast<float>(q[2]));
            if (!is_finite(normal))
              fail(path, "normal " + std::to_string(key.normal + 1) + " is not finite");
            mesh.normals.push_back(normal);
          }
          if (all_texcoords) {
            const tinyobj::real_t* t = &attrib.texcoords[2 * static_cast<size_t>(key.texcoord)];
            mesh.uvs.emplace_back(static_cast<float>(t[0]), 1.0f - static_cast<float>(t[1]));
          }
        }
        face.push_back(it->second);
      }
      for (size_t k = 1; k + 1 < face.size(); ++k)
        mesh.indices.insert(mesh.indices.end(), {face[0], face[k], face[k + 1]});
      offset += n;
    }
  }
  return mesh;
}

}  // namespace spectra
