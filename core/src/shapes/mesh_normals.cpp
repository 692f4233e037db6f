#include <cmath>

#include "spectra/shapes/mesh.h"

namespace spectra {

void compute_vertex_normals(TriangleMesh& mesh) {
  std::vector<double> sum(3 * mesh.positions.size(), 0.0);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t idx[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const Vec3 p[3] = {mesh.positions[idx[0]], mesh.positions[idx[1]], mesh.positions[idx[2]]};
    const Vec3 n = cross(p[1] - p[0], p[2] - p[0]);
    const float len = norm(n);
    if (!(len > 0)) continue;
    const Vec3 unit = n / len;
    for (int k = 0; k < 3; ++k) {
      // The triangle's interior angle at this corner is its weight.
      const Vec3 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
      const float l1 = norm(e1), l2 = norm(e2);
      if (!(l1 > 0 && l2 > 0)) continue;
      const double angle = std::acos(std::fmax(-1.0, std::fmin(1.0, double(dot(e1, e2)) / (double(l1) * l2))));
      for (int c = 0; c < 3; ++c) sum[3 * idx[k] + c] += angle * unit[c];
    }
  }
  mesh.normals.resize(mesh.positions.size());
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3 n{float(sum[3 * v]), float(sum[3 * v + 1]), float(sum[3 * v + 2])};
    const float len = norm(n);
    mesh.normals[v] = len > 0 ? n / len : Vec3(0, 0, 1);
  }
}

}  // namespace spectra
