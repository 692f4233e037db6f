#pragma once
// Rays and the surface points they hit.
#include <algorithm>
#include <cmath>
#include <limits>

#include "spectra/math/vector.h"

namespace spectra {

class Shape;

// Rays traced together by RenderScene::intersect_packet and paths shaded together by
// Integrator::Li_packet: Embree's 8-wide packets, one AVX register per ray field.
constexpr int kRayPacketSize = 8;

struct Ray {
  Vec3 o, d;  // d need not be unit length only where stated
  float t_min = 0.0f;
  float t_max = std::numeric_limits<float>::infinity();
};

// Offset scale for spawning rays from a surface: large enough to escape the float error of the
// hit point, scaled by the point's magnitude (the same rule Mitsuba 3 uses, 1500·ε(float)).
constexpr float kRayEpsilon = 8.940697e-05f;
constexpr float kShadowEpsilon = 8.940697e-04f;

struct SurfaceInteraction {
  Vec3 p;        // world position
  Vec3 n_geo;    // geometric normal (unit, facing the side the shape calls front)
  Frame shading; // shading frame (n = smooth shading normal)
  Vec2 uv;
  float t = 0;
  const Shape* shape = nullptr;
  unsigned prim_index = 0;

  float offset_scale() const {
    return kRayEpsilon * (1.0f + std::max(std::fabs(p.x), std::max(std::fabs(p.y), std::fabs(p.z))));
  }
  // A ray leaving the surface in direction d (unit), offset to the side d points to.
  Ray spawn(Vec3 d) const {
    const float s = dot(d, n_geo) >= 0 ? 1.0f : -1.0f;
    Ray r;
    r.o = p + n_geo * (s * offset_scale());
    r.d = d;
    return r;
  }
  // A shadow ray towards the point `target` (not included). It is aimed from the offset origin,
  // not from p: aimed from p, it would pass the target by the offset, and where it meets the
  // target's surface at a grazing angle, cross that surface short of t_max and count as
  // occluded (a tilted light seen nearly edge-on lost most of its light samples).
  Ray spawn_to(Vec3 target) const {
    Ray r = spawn(target - p);
    const Vec3 d = target - r.o;
    const float dist = norm(d);
    if (!(dist > 0)) return Ray{r.o, n_geo, 0.0f, 0.0f};  // the target is the origin: nothing to test
    r.d = d / dist;
    r.t_max = dist * (1.0f - kShadowEpsilon);
    return r;
  }
};

}  // namespace spectra
