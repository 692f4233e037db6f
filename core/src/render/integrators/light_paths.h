#pragma once
// What the integrators whose paths start at the emitters (`ptracer`, `sppm`) share: the sphere
// that bounds the scene (environment emitters launch their particles from its disk), the state a
// particle carries, and its step through a scattering vertex in the adjoint form.
//
// Transport is of importance, not radiance, so the BSDF is used in its adjoint form
// (Veach 1997 ch. 5):
//  - The BSDFs sample a direction on the light side of a vertex given the camera side. A light
//    path knows its light side and samples the camera side, so it asks them with the roles swapped
//    and corrects what differs. Reflection is symmetric. Refraction is not: the radiance BSDF
//    scales by 1/η² for the relative index η = η_t/η_i it crosses (Veach §5.2, eq. 5.11; the
//    BSDFs' sample weight carries that factor), while importance crosses unscaled (the flux a
//    particle carries is only split by Fresnel), so the sample weight is multiplied by η².
//  - Shading normals make every BSDF non-symmetric (Veach §5.3, eq. 5.19; pbrt-v4's
//    CorrectShadingNormal): the BSDFs' cosine is the shading normal's, the geometry's is the
//    true one, so a light path's step from ωo (towards the light) to ωi gains
//    |ωo·ns| |ωi·ng| / (|ωo·ng| |ωi·ns|).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "render/integrators/path_terms.h"
#include "spectra/bsdfs/bsdf.h"
#include "spectra/color/spectrum.h"
#include "spectra/emitters/emitted_ray.h"
#include "spectra/render/integrator.h"
#include "spectra/render/render_scene.h"
#include "spectra/render/sampler.h"

namespace spectra {

// The bounding sphere of every shape, a little larger so that rays from its disk do not start on
// the outermost surface; radius 0 for a scene without shapes.
BoundingSphere bounding_sphere(const RenderScene& scene);

// What a light path carries from vertex to vertex.
struct Particle {
  Ray ray;
  SampledSpectrum beta;  // flux: the emitted weight over the choice pdf, times the scattering weights
  SampledSpectrum throughput{1.0f};  // the scattering weights alone, for Russian roulette
  const Spectrum* medium_sigma_a = nullptr;  // as PathState's in path.cpp
  int segments = 1;  // from the emitter to the vertex the ray will find
};

// Veach 1997 eq. 5.19 for the step from wo (towards the light) to wi (the sampled direction),
// both in world space; 0 where a direction grazes the true surface.
inline float shading_normal_correction(const SurfaceInteraction& si, Vec3 wo, Vec3 wi) {
  const float num = std::fabs(dot(wo, si.shading.n)) * std::fabs(dot(wi, si.n_geo));
  const float den = std::fabs(dot(wo, si.n_geo)) * std::fabs(dot(wi, si.shading.n));
  return den > 0 ? num / den : 0.0f;
}

// Beer–Lambert attenuation of `p` along its last ray, which found `si` (or escaped), inside the
// absorbing medium it is in, if any. False when nothing is left.
inline bool attenuate_particle(Particle& p, const std::optional<SurfaceInteraction>& si, const SampledWavelengths& w) {
  if (!p.medium_sigma_a) return true;
  p.beta *= transmittance(*p.medium_sigma_a, w, si ? norm(si->p - p.ray.o) : std::numeric_limits<float>::infinity());
  return !p.beta.is_black();
}

// The vertex the particle's ray finds next, when it is one that scatters: attenuates `p` by its
// medium on the way (attenuate_particle) and counts the ray; none when the particle escapes,
// is absorbed or meets a surface without a BSDF.
inline std::optional<SurfaceInteraction> next_scattering_vertex(const RenderScene& scene, Particle& p,
                                                              const SampledWavelengths& w, PathStats& stats) {
  std::optional<SurfaceInteraction> si = scene.intersect(p.ray);
  ++stats.rays;
  if (!attenuate_particle(p, si, w) || !si || !si->shape->bsdf) return std::nullopt;
  return si;
}

// Moves `p` on from `si` (whose BSDF is `bsdf`, reached along −wo_world, wo in the shading
// frame) along a direction the BSDF samples, with the adjoint's corrections above and Russian
// roulette from path length rr_depth (the survival probability the throughput, at most 0.95).
// Draws the lobe number, the direction and, past rr_depth, the roulette number, in that order.
// False when the path ends there.
// Inline, as the loop it came from in ptracer.cpp was: out of line the compiler contracts the
// flux products differently (-march=native), and ptracer's golden image would change in its last bits.
inline bool scatter_particle(const SurfaceInteraction& si, const Bsdf& bsdf, Vec3 wo_world, Vec3 wo, int rr_depth,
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
