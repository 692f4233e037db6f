#include "render/integrators/sppm_photon_pass.h"

#include <algorithm>
#include <limits>

#include "render/integrators/light_paths.h"

namespace spectra {

void trace_photon(const RenderScene& scene, const BoundingSphere& sphere, const SppmParameters& params,
                  const SampledWavelengths& pass, Sampler& sampler, std::vector<PhotonRecord>& out, int64_t& invalid,
                  PathStats& stats) {
  const int max_depth = params.max_depth < 0 ? std::numeric_limits<int>::max() : params.max_depth;
  const auto& emitters = scene.emitters();
  if (emitters.empty()) return;
  SampledWavelengths w = pass;
  const size_t n = emitters.size();
  const Emitter& emitter = *emitters[std::min(size_t(sampler.get_1d() * n), n - 1)];
  const Vec2 u_pos = sampler.get_2d(), u_dir = sampler.get_2d();
  // A gathered photon has at least two segments and its visible point one more.
  if (max_depth < 3) return;
  const std::optional<EmittedRay> e = emitter.sample_emission(u_pos, u_dir, w, sphere);
  if (!e) return;
  Particle p;
  p.ray = e->ray;
  p.beta = e->weight * float(n);
  while (true) {
    const std::optional<SurfaceInteraction> si = next_scattering_vertex(scene, p, w, stats);
    if (!si) return;
    const Bsdf& bsdf = *si->shape->bsdf;
    const Vec3 wo_world = -p.ray.d;
    if (bsdf.has_smooth() && p.segments >= 2) {
      if (p.beta.is_finite() && is_finite(si->p))
        out.push_back({si->p, wo_world, p.beta, uint32_t(std::min<int64_t>(p.segments, UINT32_MAX)),
                       w.secondary_terminated()});
      else
        ++invalid;
    }
    // The next vertex's record would make a path of segments + 2 with its visible point.
    if (p.segments + 2 > max_depth) return;
    if (!scatter_particle(*si, bsdf, wo_world, si->shading.to_local(wo_world), params.rr_depth, sampler, w, p, stats))
      return;
  }
}

}  // namespace spectra
