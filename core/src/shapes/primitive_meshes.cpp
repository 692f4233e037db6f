#include <utility>

#include "spectra/shapes/primitives.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

// Flat faces carry no vertex normals: the geometric normal is exact and costs nothing to
// interpolate.
TriangleMesh make_rectangle_mesh() {
  TriangleMesh m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 2, 3, 0};
  return m;
}

TriangleMesh make_cube_mesh() {
  TriangleMesh m;
  // Each face: outward normal n and two in-plane axes a, b with a × b = n.
  const Vec3 faces[6][3] = {
      {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
  };
  for (const auto& f : faces) {
    const Vec3 n = f[0], a = f[1], b = f[2];
    const uint32_t base = uint32_t(m.positions.size());
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      m.positions.push_back(n + a * c[0] + b * c[1]);
      m.uvs.push_back(Vec2(0.5f * (c[0] + 1), 0.5f * (c[1] + 1)));
    }
    for (uint32_t i : {0u, 1u, 2u, 2u, 3u, 0u}) m.indices.push_back(base + i);
  }
  return m;
}

TriangleMesh transform_mesh(TriangleMesh mesh, const Transform& to_world) {
  for (Vec3& p : mesh.positions) p = to_world.apply_point(p);
  for (Vec3& n : mesh.normals) {
    const Vec3 t = to_world.apply_normal(n);
    const float len = norm(t);
    n = len > 0 ? t / len : n;
  }
  // A mirroring transform reverses the winding; swap two corners so geometric normals
  // still agree with the (transformed) shading normals.
  if (to_world.determinant3() < 0)
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
  return mesh;
}

Plugin<ShapeFactory> cube_shape_plugin() {
  return {"cube",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<Shape> {
            const bool flip = node.get_bool("flip_normals", false);
            return make_mesh_shape(transform_mesh(make_cube_mesh(), node.get_transform("to_world")), flip, false,
                                   node.describe());
          },
          "The cube [-1, 1]³, normals pointing out, placed by to_world.",
          {{"to_world", "transform", "identity", "object to world"},
           {"flip_normals", "boolean", "false", "turn the normals around"}}};
}

}  // namespace spectra
