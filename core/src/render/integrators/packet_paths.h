#pragma once
// The loop that advances up to kRayPacketSize paths together, one vertex each per round, so that
// their rays and their shadow rays are traced as Embree packets. Shared by the path integrator
// and its one-pass form; each path's result is the one its scalar loop gives.
#include <optional>

#include "spectra/render/integrator.h"
#include "spectra/render/render_scene.h"

namespace spectra {

// `rays[0..count)` hold the paths' first rays. shade(i, hit, next_ray, shadow_ray) shades path
// i at `hit` (empty: the ray escaped); it returns false when the path ends, sets `next_ray` to
// its next ray otherwise, and returns in `shadow_ray` the light sample's shadow ray, if any.
// unoccluded(i) adds path i's pending light sample, once its shadow ray is found clear.
template <class Shade, class Unoccluded>
void trace_packet(const RenderScene& scene, int count, Ray* rays, PathStats& stats, Shade&& shade, Unoccluded&& unoccluded) {
  Ray shadow_rays[kRayPacketSize];
  bool alive[kRayPacketSize] = {}, shadowed[kRayPacketSize] = {};
  std::optional<SurfaceInteraction> hits[kRayPacketSize];
  int alive_count = 0;
  for (int i = 0; i < count; ++i) alive[i] = true, ++alive_count;
  while (alive_count > 0) {
    scene.intersect_packet(rays, alive, hits);
    bool any_light = false, testing[kRayPacketSize] = {};
    for (int i = 0; i < count; ++i) {
      if (!alive[i]) continue;
      ++stats.rays;
      std::optional<Ray> shadow;
      alive[i] = shade(i, hits[i], rays[i], shadow);
      if (!alive[i]) --alive_count;
      if (shadow) {
        shadow_rays[i] = *shadow;
        testing[i] = any_light = true;
      }
    }
    if (!any_light) continue;
    scene.occluded_packet(shadow_rays, testing, shadowed);
    for (int i = 0; i < count; ++i)
      if (testing[i] && !shadowed[i]) unoccluded(i);
  }
}

}  // namespace spectra
