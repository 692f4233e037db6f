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
#include <optional>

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
float shading_normal_correction(const SurfaceInteraction& si, Vec3 wo, Vec3 wi);

// Beer–Lambert attenuation of `p` along its last ray, which found `si` (or escaped), inside the
// absorbing medium it is in, if any. False when nothing is left.
bool attenuate_particle(Particle& p, const std::optional<SurfaceInteraction>& si, const SampledWavelengths& w);

// Moves `p` on from `si` (whose BSDF is `bsdf`, reached along −wo_world, wo in the shading
// frame) along a direction the BSDF samples, with the adjoint's corrections above and Russian
// roulette from path length rr_depth (the survival probability the throughput, at most 0.95).
// Draws the lobe number, the direction and, past rr_depth, the roulette number, in that order.
// False when the path ends there.
bool scatter_particle(const SurfaceInteraction& si, const Bsdf& bsdf, Vec3 wo_world, Vec3 wo, int rr_depth,
                      Sampler& sampler, SampledWavelengths& w, Particle& p, PathStats& stats);

}  // namespace spectra
