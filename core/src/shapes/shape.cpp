#include "spectra/shapes/shape.h"

#include <cmath>

namespace spectra {

std::optional<ShapeSample> Shape::sample_direction(Vec3 ref, Vec2 u) const {
  ShapeSample s = sample_position(u);
  const Vec3 d = s.p - ref;
  const float dist2 = squared_norm(d);
  if (dist2 == 0) return std::nullopt;
  const float cos_light = std::fabs(dot(s.n, d)) / std::sqrt(dist2);
  if (cos_light == 0) return std::nullopt;
  s.pdf *= dist2 / cos_light;
  return s;
}

float Shape::pdf_direction(Vec3 ref, const SurfaceInteraction& on_shape) const {
  const Vec3 d = on_shape.p - ref;
  const float dist2 = squared_norm(d);
  const float cos_light = std::fabs(dot(on_shape.n_geo, d)) / std::sqrt(dist2);
  if (cos_light == 0 || dist2 == 0) return 0.0f;
  return dist2 / (cos_light * surface_area());
}

void Shape::surface_at(const ShapeSample& s, SurfaceInteraction& si) const {
  si.p = s.p;
  si.n_geo = s.n;
  si.shading = Frame(s.n);
  si.uv = Vec2(0, 0);
  si.shape = this;
}

}  // namespace spectra

namespace spectra {

bool Shape::uv_derivatives(const SurfaceInteraction& si, Vec3& dp_du, Vec3& dp_dv) const {
  const TriangleMesh* m = mesh();
  if (!m || si.prim_index >= m->triangle_count()) return false;
  const uint32_t* idx = &m->indices[3 * size_t(si.prim_index)];
  const Vec3 dp1 = m->positions[idx[1]] - m->positions[idx[0]], dp2 = m->positions[idx[2]] - m->positions[idx[0]];
  // Without uvs a mesh's uv is the barycentric (b1, b2) (complete_hit): the edges themselves.
  if (m->uvs.empty()) {
    dp_du = dp1, dp_dv = dp2;
    return true;
  }
  // Solve dp1 = Δu1 ∂p/∂u + Δv1 ∂p/∂v, dp2 = Δu2 ∂p/∂u + Δv2 ∂p/∂v (pbrt-v4 §6.5.3).
  const Vec2 duv1 = m->uvs[idx[1]] - m->uvs[idx[0]], duv2 = m->uvs[idx[2]] - m->uvs[idx[0]];
  const float det = duv1.x * duv2.y - duv1.y * duv2.x;
  if (!(std::fabs(det) > 1e-12f)) return false;
  dp_du = (dp1 * duv2.y - dp2 * duv1.y) / det;
  dp_dv = (dp2 * duv1.x - dp1 * duv2.x) / det;
  return is_finite(dp_du) && is_finite(dp_dv);
}

}  // namespace spectra
