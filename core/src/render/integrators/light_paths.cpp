#include "render/integrators/light_paths.h"

namespace spectra {

BoundingSphere bounding_sphere(const RenderScene& scene) {
  Bounds3 b;
  for (const auto& shape : scene.shapes()) {
    const Bounds3 s = shape->bounds();
    b.expand(s.lo);
    b.expand(s.hi);
  }
  BoundingSphere sphere;
  if (scene.shapes().empty()) return sphere;
  sphere.center = (b.lo + b.hi) * 0.5f;
  sphere.radius = norm(b.hi - b.lo) * 0.5f * 1.001f + 1e-4f;
  return sphere;
}

}  // namespace spectra
