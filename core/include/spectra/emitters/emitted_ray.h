#pragma once
// A particle leaving an emitter: the first ray of a light path, for the integrators whose paths
// start at the lights (the particle tracer). This is Veach 1997 §10.2's emission sampling and
// pbrt-v4's Light::SampleLe: a point x₀ on the emitter with density pdf_pos (per unit area) and a
// direction ω₀ with density pdf_dir (per steradian), carrying
//   weight = Le(x₀, ω₀) |cos θ₀| / (pdf_pos · pdf_dir)
// per hero wavelength, in W·nm⁻¹ (power per unit wavelength). An environment emitter launches its
// particles from a disk of the scene's bounding-sphere radius facing the sampled direction, so
// that pdf_pos is per unit area of that disk and the cosine is 1 (pbrt-v4 UniformInfiniteLight).
#include <optional>

#include "spectra/color/sampled_spectrum.h"
#include "spectra/math/ray.h"

namespace spectra {

struct EmitterSample;

// The sphere that bounds every shape of the scene.
struct BoundingSphere {
  Vec3 center;
  float radius = 0;
};

struct EmittedRay {
  Ray ray;              // from x₀ (offset off the surface for area emitters), unit direction ω₀
  Vec3 p;               // x₀ itself
  Vec3 n;               // unit front normal at x₀ on an area emitter; zero elsewhere
  Vec2 uv;              // x₀'s surface uv on a textured area emitter (for its radiance); else 0
  SampledSpectrum weight;
  float pdf_pos = 0;    // per unit area; 1 for a delta position (a point light)
  float pdf_dir = 0;    // per steradian
  bool delta_position = false;
  // A single direction (a distant light): no camera sees the emitter itself, and pdf_dir is 1.
  bool delta_direction = false;
};

// The particle of an environment emitter whose direction towards the light was drawn by its own
// light sampling from the scene's centre (the density of a distant light's directions does not
// depend on the reference point) as `toward_light` (its wi, pdf and radiance), launched from
// `scene`'s bounding disk at u_disk. None when there is no such direction, the scene has no
// extent or the direction's pdf is 0.
std::optional<EmittedRay> emit_from_environment(const std::optional<EmitterSample>& toward_light, Vec2 u_disk,
                                                const BoundingSphere& scene);

}  // namespace spectra
