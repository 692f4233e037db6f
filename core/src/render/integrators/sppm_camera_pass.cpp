#include "render/integrators/sppm_camera_pass.h"

#include <algorithm>
#include <limits>

#include "render/integrators/light_sampling.h"
#include "render/integrators/path_terms.h"
#include "spectra/color/cie.h"

namespace spectra {

namespace {

constexpr unsigned kDiffuseLobes = kBsdfDiffuseReflection | kBsdfDiffuseTransmission;

// What the camera path carries from vertex to vertex.
struct CameraPath {
  Ray ray;
  SampledSpectrum beta{1.0f};
  SampledSpectrum L{0.0f};
  float eta_scale = 1;           // radiance compression through refraction, for Russian roulette
  float prev_bsdf_pdf = 0;       // of the direction that led here
  bool prev_delta = true;        // the camera ray counts as a delta event (no MIS)
  Vec3 prev_p;
  const Spectrum* medium_sigma_a = nullptr;  // as PathState's in path.cpp
};

// Emission arriving along the path's last ray, which found `si` or escaped.
void add_emission(const RenderScene& scene, const std::optional<SurfaceInteraction>& si, const SampledWavelengths& w,
                  CameraPath& c) {
  const float choice_pdf = emitter_choice_pdf(scene);
  if (!si) {
    for (const Emitter* env : scene.environment_emitters()) {
      const float weight =
          c.prev_delta ? 1.0f : power_heuristic(c.prev_bsdf_pdf, env->pdf(c.prev_p, nullptr, c.ray.d) * choice_pdf);
      c.L += c.beta * env->eval_environment(c.ray.d, w) * weight;
    }
    return;
  }
  if (!si->shape->emitter) return;
  const SampledSpectrum Le = si->shape->emitter->eval_surface(*si, -c.ray.d, w);
  if (Le.is_black()) return;
  const float weight = c.prev_delta ? 1.0f
                                    : power_heuristic(c.prev_bsdf_pdf,
                                                      si->shape->emitter->pdf(c.prev_p, &*si, c.ray.d) * choice_pdf);
  c.L += c.beta * Le * weight;
}

// One light sample at `si` with the BSDF value `f_light` towards it (MIS-weighted unless
// `full_weight`), added to c.L when its shadow ray is clear.
void add_light_sample(const RenderScene& scene, const SurfaceInteraction& si, const ChosenEmitterSample& ls,
                      const SampledSpectrum& f_light, float pdf_light, bool full_weight, const SampledWavelengths& w,
                      CameraPath& c, PathStats& stats) {
  if (f_light.is_black()) return;
  const float weight = full_weight || ls.sample.is_delta ? 1.0f : power_heuristic(ls.pdf, pdf_light);
  SampledSpectrum Ld = c.beta * f_light * ls.sample.radiance * (weight / ls.pdf);
  if (c.medium_sigma_a) Ld *= transmittance(*c.medium_sigma_a, w, ls.sample.dist);
  ++stats.rays;
  if (!scene.occluded(shadow_ray(si, ls.sample))) c.L += Ld;
}

}  // namespace

void trace_camera_path(const RenderScene& scene, const SppmParameters& params, Vec2 film_pos,
                       const SampledWavelengths& pass, Sampler& sampler, SppmPixel& pixel, PathStats& stats) {
  const int max_depth = params.max_depth < 0 ? std::numeric_limits<int>::max() : params.max_depth;
  SampledWavelengths w = pass;
  CameraPath c;
  // A lens point only for a lens, so that a pinhole's sampler streams stay as they were.
  c.ray = scene.camera->generate_ray(film_pos, scene.camera->needs_lens_sample() ? sampler.get_2d() : Vec2(0.5f, 0.5f));
  c.prev_p = c.ray.o;
  pixel.vp.bsdf = nullptr;
  float distance = 0;
  for (int depth = 1;; ++depth) {
    const std::optional<SurfaceInteraction> si = scene.intersect(c.ray);
    ++stats.rays;
    if (c.medium_sigma_a) {
      c.beta *= transmittance(*c.medium_sigma_a, w, si ? norm(si->p - c.ray.o) : std::numeric_limits<float>::infinity());
      if (c.beta.is_black()) break;
    }
    add_emission(scene, si, w, c);
    if (!si || depth >= max_depth || !si->shape->bsdf) break;
    distance += norm(si->p - c.ray.o);
    const Bsdf& bsdf = *si->shape->bsdf;
    const Vec3 wi = si->shading.to_local(-c.ray.d);
    // Drawn in a fixed order whatever happens, so that each keeps its sampler dimension.
    const float u_light_choice = sampler.get_1d();
    const Vec2 u_light = sampler.get_2d();
    const float u_lobe = sampler.get_1d();
    const Vec2 u_dir = sampler.get_2d();
    std::optional<ChosenEmitterSample> ls;
    Vec3 wo_light;
    if (bsdf.has_smooth()) {
      ls = sample_one_emitter(scene, si->p, u_light_choice, u_light, w);
      if (ls) wo_light = si->shading.to_local(ls->sample.wi);
    }
    if (bsdf.flags() & kDiffuseLobes) {
      if (ls) add_light_sample(scene, *si, *ls, bsdf.eval(*si, wi, wo_light, w), 0, true, w, c, stats);
      if (depth + 2 <= max_depth) pixel.vp = {*si, &bsdf, wi, c.beta, depth, distance, w.secondary_terminated()};
      break;
    }
    const bool was_terminated = w.secondary_terminated();
    const BsdfVertex v = bsdf.eval_and_sample(*si, wi, ls ? &wo_light : nullptr, u_lobe, u_dir, w);
    if (ls) add_light_sample(scene, *si, *ls, v.f_light, v.pdf_light, false, w, c, stats);
    const std::optional<BsdfSample>& bs = v.sample;
    if (!bs || !(bs->pdf > 0)) break;
    if (!was_terminated && w.secondary_terminated()) ++stats.secondary_terminated;
    c.beta *= bs->weight;
    c.eta_scale *= bs->eta * bs->eta;
    if ((bs->lobe & (kBsdfDeltaTransmission | kBsdfGlossyTransmission)) && bsdf.interior_sigma_a())
      c.medium_sigma_a = cos_theta(bs->wo) < 0 ? bsdf.interior_sigma_a() : nullptr;
    c.prev_delta = (bs->lobe & kBsdfDelta) != 0;
    c.prev_bsdf_pdf = bs->pdf;
    c.prev_p = si->p;
    c.ray = si->spawn(si->shading.to_world(bs->wo));
    const float beta_max = c.beta.max_value();
    if (!(beta_max > 0)) break;
    if (depth >= params.rr_depth) {
      const float q = std::min(beta_max * c.eta_scale, 0.95f);
      if (sampler.get_1d() >= q) break;
      c.beta *= 1.0f / q;
    }
  }
  const Vec3 xyz = cie::xyz_from_samples(c.L, w);
  if (is_finite(xyz))
    add_to(pixel.ld_pass, xyz);
  else
    ++pixel.invalid;
  // The visible point's throughput must be finite for its gathered flux to be.
  if (pixel.vp.bsdf && !pixel.vp.beta.is_finite()) {
    pixel.vp.bsdf = nullptr;
    ++pixel.invalid;
  }
}

}  // namespace spectra
