#include "render/integrators/light_paths.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/integrators/path_terms.h"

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

float shading_normal_correction(const SurfaceInteraction& si, Vec3 wo, Vec3 wi) {
  const float num = std::fabs(dot(wo, si.shading.n)) * std::fabs(dot(wi, si.n_geo));
  const float den = std::fabs(dot(wo, si.n_geo)) * std::fabs(dot(wi, si.shading.n));
  return den > 0 ? num / den : 0.0f;
}

bool attenuate_particle(Particle& p, const std::optional<SurfaceInteraction>& si, const SampledWavelengths& w) {
  if (!p.medium_sigma_a) return true;
  p.beta *= transmittance(*p.medium_sigma_a, w, si ? norm(si->p - p.ray.o) : std::numeric_limits<float>::infinity());
  return !p.beta.is_black();
}

bool scatter_particle(const SurfaceInteraction& si, const Bsdf& bsdf, Vec3 wo_world, Vec3 wo, int rr_depth,
                      Sampler& sampler, SampledWavelengths& w, Particle& p, PathStats& stats) {
  const float u_lobe = sampler.get_1d();
  const Vec2 u2 = sampler.get_2d();
  const bool was_terminated = w.secondary_terminated();
  const std::optional<BsdfSample> bs = bsdf.sample(si, wo, u_lobe, u2, w);
  if (!bs || !(bs->pdf > 0)) return false;
  if (!was_terminated && w.secondary_terminated()) ++stats.secondary_terminated;
  const Vec3 wi_world = si.shading.to_world(bs->wo);
  SampledSpectrum weight = bs->weight;
  if (bs->lobe & (kBsdfDeltaTransmission | kBsdfGlossyTransmission | kBsdfDiffuseTransmission))
    weight *= bs->eta * bs->eta;
  weight *= shading_normal_correction(si, wo_world, wi_world);
  p.beta *= weight;
  p.throughput *= weight;
  if ((bs->lobe & (kBsdfDeltaTransmission | kBsdfGlossyTransmission)) && bsdf.interior_sigma_a())
    p.medium_sigma_a = cos_theta(bs->wo) < 0 ? bsdf.interior_sigma_a() : nullptr;
  p.ray = si.spawn(wi_world);
  ++p.segments;
  const float q_max = p.throughput.max_value();
  if (!(q_max > 0)) return false;
  if (p.segments + 1 > rr_depth) {
    const float q = std::min(q_max, 0.95f);
    if (sampler.get_1d() >= q) return false;
    p.beta *= 1.0f / q;
    p.throughput *= 1.0f / q;
  }
  return true;
}

}  // namespace spectra
