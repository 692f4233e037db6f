#pragma once
// Triangle meshes from files: Wavefront OBJ (through tinyobjloader), PLY (binary little/big
// endian and ASCII), and Mitsuba's `serialized` format. Loaders only read; transforms and
// Embree are applied by the shape that owns the mesh.
#include <cstdint>
#include <string>
#include <vector>

#include "spectra/scene/input_limits.h"
#include "spectra/math/vector.h"

namespace spectra {

// Extra per-vertex or per-face data of a PLY file, as Mitsuba 3's PLY loader names it:
// properties `<base>_0`, `<base>_1`, … of the vertex (face) element become one attribute
// "vertex_<base>" ("face_<base>") of that many channels; any other property that the mesh does
// not use itself is an attribute of one channel named after it. The `mesh_attribute` texture
// reads them.
struct MeshAttribute {
  std::string name;  // "vertex_color", "face_weight", ...
  int channels = 1;
  bool per_face = false;
  std::vector<float> values;  // channels per vertex, or per triangle (a polygon's for each of its triangles)
};

struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;   // per vertex, empty when the file has none
  std::vector<Vec2> uvs;       // per vertex, empty when the file has none
  std::vector<uint32_t> indices;  // 3 per triangle; polygons are fan-triangulated
  // The file asks for flat shading (Mitsuba's .serialized flag): no vertex normals are made.
  bool face_normals = false;
  std::vector<MeshAttribute> attributes;
  size_t triangle_count() const { return indices.size() / 3; }
  const MeshAttribute* attribute(const std::string& name) const {
    for (const MeshAttribute& a : attributes)
      if (a.name == name) return &a;
    return nullptr;
  }
};

// Each throws std::runtime_error whose message names the file and the reason (missing, malformed,
// index out of range, unsupported property type, ...). They never crash on bad input.
// Conventions follow Mitsuba 3's obj, ply and serialized plugins: OBJ texture coordinates come
// back as (u, 1 - v) (Mitsuba's default flip_tex_coords), PLY and .serialized ones unchanged;
// OBJ vertices are the distinct (position, uv, normal) triples that faces use.
// `limits` (input_limits.h) bound the file size (checked, with the format's magic, before the
// file is read), the PLY header's elements and the bytes a .serialized shape declares.
TriangleMesh load_obj(const std::string& path, const InputLimits& limits = {});
TriangleMesh load_ply(const std::string& path, const InputLimits& limits = {});
// `shape_index` selects one mesh of a multi-mesh .serialized file. A shape flagged "use face
// normals" comes back without normals, as Mitsuba discards them.
TriangleMesh load_serialized(const std::string& path, int shape_index = 0,
                             const InputLimits& limits = {});

// Fills `normals` with angle-weighted vertex normals (Thürmer & Wüthrich 1998, "Computing Vertex
// Normals from Polygonal Facets", the weighting Mitsuba 3 uses for meshes without normals).
// Degenerate triangles contribute nothing; a vertex with no valid triangle gets +z.
void compute_vertex_normals(TriangleMesh& mesh);

// Writes binary little-endian PLY (positions, optional normals and uvs): used by benchmarks to
// generate large meshes and by tests.
void write_ply(const std::string& path, const TriangleMesh& mesh);

}  // namespace spectra
