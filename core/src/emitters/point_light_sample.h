#pragma once
// The geometry of a light sample towards a point light at `position` (point, spot): direction,
// distance, and a delta distribution's pdf of 1. None when the reference point is the light's.
// The caller sets the radiance (intensity / r², times its own falloff).
#include <cmath>
#include <optional>

#include "spectra/emitters/emitter.h"

namespace spectra {

inline std::optional<EmitterSample> point_light_sample(Vec3 position, Vec3 ref, float* inv_dist2) {
  const Vec3 d = position - ref;
  const float dist2 = squared_norm(d);
  if (!(dist2 > 0)) return std::nullopt;
  EmitterSample e;
  e.dist = std::sqrt(dist2);
  e.wi = d / e.dist;
  e.p = position;
  e.pdf = 1.0f;
  e.is_delta = true;
  *inv_dist2 = 1.0f / dist2;
  return e;
}

}  // namespace spectra
