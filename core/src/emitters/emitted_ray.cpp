#include "spectra/emitters/emitted_ray.h"

#include "spectra/emitters/emitter.h"
#include "spectra/math/warp.h"

namespace spectra {

std::optional<EmittedRay> emit_from_environment(const std::optional<EmitterSample>& sampled, Vec2 u_disk,
                                                const BoundingSphere& scene) {
  if (!sampled || !(sampled->pdf > 0) || !(scene.radius > 0)) return std::nullopt;
  const EmitterSample& toward_light = *sampled;
  // A disk of the sphere's radius, centred on the sphere's tangent plane on the light's side,
  // covers every ray of direction −wi that can meet the scene (pbrt-v4 §12.5.1).
  const Frame frame(toward_light.wi);
  const Vec2 d = warp::square_to_uniform_disk_concentric(u_disk);
  EmittedRay e;
  e.p = scene.center + (toward_light.wi + frame.s * d.x + frame.t * d.y) * scene.radius;
  e.ray.o = e.p;
  e.ray.d = -toward_light.wi;
  e.pdf_pos = 1.0f / (kPi * scene.radius * scene.radius);
  e.pdf_dir = toward_light.pdf;
  e.weight = toward_light.radiance * (1.0f / (e.pdf_pos * e.pdf_dir));
  return e;
}

}  // namespace spectra
