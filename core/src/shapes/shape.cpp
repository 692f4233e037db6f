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
