#include "mesh_checks.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace spectra::fuzz {

namespace {

[[noreturn]] void violated(const char* what) {
  std::fprintf(stderr, "mesh contract violated: %s\n", what);
  std::abort();
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

void check_mesh(const TriangleMesh& mesh) {
  const size_t n = mesh.positions.size();
  if (mesh.indices.size() % 3 != 0) violated("index count is not a multiple of 3");
  for (uint32_t i : mesh.indices)
    if (i >= n) violated("index past the last vertex");
  if (!mesh.normals.empty() && mesh.normals.size() != n)
    violated("normals and positions differ in count");
  if (!mesh.uvs.empty() && mesh.uvs.size() != n) violated("uvs and positions differ in count");
  for (const Vec3& p : mesh.positions)
    if (!finite(p)) violated("a position is not finite");
  // What the mesh_attribute texture indexes: channels per vertex, or per triangle.
  for (const MeshAttribute& a : mesh.attributes) {
    if (a.channels < 1) violated("an attribute without channels");
    const size_t records = a.per_face ? mesh.triangle_count() : n;
    if (a.values.size() != records * size_t(a.channels)) violated("an attribute's size is not channels x records");
    for (float v : a.values)
      if (!std::isfinite(v)) violated("an attribute value is not finite");
  }
}

}  // namespace spectra::fuzz
