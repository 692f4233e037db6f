#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "render/integrators/depth_parameters.h"
#include "render/integrators/light_sampling.h"
#include "render/integrators/packet_paths.h"
#include "render/integrators/path_terms.h"
#include "render/one_pass/one_pass_integrator.h"
#include "spectra/render/integrator.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/render/sampler.h"
#include "spectra/color/spectrum.h"

namespace spectra {

namespace {

class PathIntegrator final : public Integrator {
 public:
  PathIntegrator(int max_depth, int rr_depth, bool hide)
      : max_depth_(max_depth < 0 ? std::numeric_limits<int>::max() : max_depth),
        rr_depth_(rr_depth), hide_emitters_(hide) {}

  SampledSpectrum Li(const RenderScene& scene, const Ray& camera_ray, SampledWavelengths& w,
                     Sampler& sampler, PathStats& stats) const override {
    PathState path;
    path.ray = camera_ray;
    path.prev_p = camera_ray.o;
    return trace(scene, path, w, sampler, stats);
  }

  std::string to_string() const override {
    return "path(max_depth=" + (max_depth_ == std::numeric_limits<int>::max() ? std::string("-1") : std::to_string(max_depth_)) +
           ", rr_depth=" + std::to_string(rr_depth_) + ")";
  }

  std::unique_ptr<OnePassIntegrator> one_pass() const override {
    return make_one_pass_path_integrator(max_depth_ == std::numeric_limits<int>::max() ? -1 : max_depth_, rr_depth_,
                                         hide_emitters_);
  }


 private:
  // The state a path carries from vertex to vertex; a split copies it into each branch.
  struct PathState {
    Ray ray;
    SampledSpectrum beta{1.0f};
    float eta_scale = 1.0f;      // tracks radiance compression through refraction for RR
    float prev_bsdf_pdf = 0.0f;  // solid-angle pdf of the direction that led here
    bool prev_delta = true;      // the camera ray counts as a delta event (no MIS)
    Vec3 prev_p;
    // σa of the absorbing dielectric the path is inside, or null. Set when a transmission enters
    // a surface that declares interior absorption, cleared when one leaves such a surface; a
    // camera ray starts outside every medium. Nested absorbing media are not tracked (leaving
    // the inner one clears the state).
    const Spectrum* medium_sigma_a = nullptr;
    // `depth` counts segments traced so far: the camera ray is segment 1 (Mitsuba's max_depth).
    int depth = 1;
    bool may_split = true;  // a path splits at most once (Bsdf::split_delta_lobes), cost ≤ 2×
  };

  // Moves `p` along the sampled continuation `bs` from `si`; false when the path ends there.
  bool advance(PathState& p, const SurfaceInteraction& si, const Bsdf& bsdf, const BsdfSample& bs,
               const SampledSpectrum& weight, Sampler& sampler) const {
    p.beta *= weight;
    p.eta_scale *= bs.eta * bs.eta;
    if ((bs.lobe & (kBsdfDeltaTransmission | kBsdfGlossyTransmission)) && bsdf.interior_sigma_a())
      p.medium_sigma_a = cos_theta(bs.wo) < 0 ? bsdf.interior_sigma_a() : nullptr;
    p.prev_delta = (bs.lobe & kBsdfDelta) != 0;
    p.prev_bsdf_pdf = bs.pdf;
    p.prev_p = si.p;
    p.ray = si.spawn(si.shading.to_world(bs.wo));
    const float beta_max = p.beta.max_value();
    if (!(beta_max > 0)) return false;
    if (p.depth >= rr_depth_) {
      // Survival probability from the throughput with the refraction factor undone.
      const float q = std::min(beta_max * p.eta_scale, 0.95f);
      if (sampler.get_1d() >= q) return false;
      p.beta *= 1.0f / q;
    }
    ++p.depth;
    return true;
  }

  // Follows both delta lobes of `bsdf` at `si`, each with the weight f·|cos θo| (the sample's
  // weight times its discrete probability) and its own wavelengths. Returns their radiance for
  // `w`. A lobe the surface cannot take (none transmitted under total internal reflection) is
  // skipped: the other one then carries all the energy.
  SampledSpectrum split(const RenderScene& scene, const PathState& p, const SurfaceInteraction& si,
                        const Bsdf& bsdf, Vec3 wi, Vec2 u_dir, SampledWavelengths& w, Sampler& sampler,
                        PathStats& stats) const {
    SampledSpectrum L(0.0f);
    const DeltaLobes lobes = bsdf.sample_delta_lobes(si, wi, u_dir, w);
    for (const DeltaBranch& lobe : branches_of(lobes)) {
      SampledWavelengths wb = lobe.w;
      const std::optional<BsdfSample>& bs = lobe.sample;
      if (!bs || bs->lobe != lobe.lobe || !(bs->pdf > 0)) continue;
      if (!w.secondary_terminated() && wb.secondary_terminated()) ++stats.secondary_terminated;
      PathState branch = p;
      branch.may_split = false;
      if (!advance(branch, si, bsdf, *bs, bs->weight * bs->pdf, sampler)) continue;
      L += for_parent_wavelengths(trace(scene, branch, wb, sampler, stats), wb, w);
    }
    return L;
  }

  // A light sample prepared at a vertex: its contribution counts if the shadow ray is clear.
  struct PendingLight {
    Ray shadow_ray;
    SampledSpectrum Ld;
    bool pending = false;
  };

  // One vertex of path `p`, whose last ray found `si` (or nothing): adds the emission it sees
  // to L, prepares a light sample in `light` (computed with the vertex's throughput and
  // medium, so it stays valid when `p` moves on) and moves `p` along a sampled continuation.
  // Returns false when the path ends here (after its light sample, if any). The scalar and the
  // packet loop both trace with this one function, so they follow the same rules and draw the
  // same numbers in the same order from each path's sampler.
  bool shade(const RenderScene& scene, PathState& p, const std::optional<SurfaceInteraction>& si, SampledWavelengths& w,
             Sampler& sampler, PathStats& stats, SampledSpectrum& L, PendingLight& light) const {
    const float choice_pdf = emitter_choice_pdf(scene);
    if (p.medium_sigma_a) {
      p.beta *= transmittance(*p.medium_sigma_a, w, si ? norm(si->p - p.ray.o) : std::numeric_limits<float>::infinity());
      if (p.beta.is_black()) return false;
    }

    if (!si) {
      for (const Emitter* env : scene.environment_emitters()) {
        if (p.depth == 1 && hide_emitters_) break;
        const SampledSpectrum Le = env->eval_environment(p.ray.d, w);
        float weight = 1.0f;
        if (!p.prev_delta) weight = power_heuristic(p.prev_bsdf_pdf, env->pdf(p.prev_p, nullptr, p.ray.d) * choice_pdf);
        L += p.beta * Le * weight;
      }
      return false;
    }

    if (si->shape->emitter && !(p.depth == 1 && hide_emitters_)) {
      const SampledSpectrum Le = si->shape->emitter->eval_surface(*si, -p.ray.d, w);
      if (!Le.is_black()) {
        float weight = 1.0f;
        if (!p.prev_delta)
          weight = power_heuristic(p.prev_bsdf_pdf, si->shape->emitter->pdf(p.prev_p, &*si, p.ray.d) * choice_pdf);
        L += p.beta * Le * weight;
      }
    }

    if (p.depth >= max_depth_ || !si->shape->bsdf) return false;
    const Bsdf& bsdf = *si->shape->bsdf;
    const Vec3 wi = si->shading.to_local(-p.ray.d);

    // Next-event estimation: one more segment, so only while depth + 1 <= max_depth. The
    // numbers are drawn in a fixed order (light choice, light, lobe, direction) whatever
    // happens, so each keeps its sampler dimension.
    const float u_light_choice = sampler.get_1d();
    const Vec2 u_light = sampler.get_2d();
    const float u_lobe = sampler.get_1d();
    const Vec2 u_dir = sampler.get_2d();
    if (p.may_split && !bsdf.has_smooth() && bsdf.split_delta_lobes()) {
      // A delta-only surface has nothing to gain from a light sample.
      L += split(scene, p, *si, bsdf, wi, u_dir, w, sampler, stats);
      return false;
    }
    std::optional<ChosenEmitterSample> ls;
    Vec3 wo_light;
    if (bsdf.has_smooth()) {
      ls = sample_one_emitter(scene, si->p, u_light_choice, u_light, w);
      if (ls) wo_light = si->shading.to_local(ls->sample.wi);
    }
    const bool was_terminated = w.secondary_terminated();
    const BsdfVertex v = bsdf.eval_and_sample(*si, wi, ls ? &wo_light : nullptr, u_lobe, u_dir, w);
    if (ls && !v.f_light.is_black()) {
      ++stats.rays;
      const float weight = ls->sample.is_delta ? 1.0f : power_heuristic(ls->pdf, v.pdf_light);
      light.Ld = p.beta * v.f_light * ls->sample.radiance * (weight / ls->pdf);
      if (p.medium_sigma_a) light.Ld *= transmittance(*p.medium_sigma_a, w, ls->sample.dist);
      light.shadow_ray = shadow_ray(*si, ls->sample);
      light.pending = true;
    }

    const std::optional<BsdfSample>& bs = v.sample;
    if (!bs) return false;
    if (!was_terminated && w.secondary_terminated()) ++stats.secondary_terminated;
    return advance(p, *si, bsdf, *bs, bs->weight, sampler);
  }

  SampledSpectrum trace(const RenderScene& scene, PathState p, SampledWavelengths& w, Sampler& sampler,
                        PathStats& stats) const {
    SampledSpectrum L(0.0f);
    for (bool alive = true; alive;) {
      const auto si = scene.intersect(p.ray);
      ++stats.rays;
      PendingLight light;
      alive = shade(scene, p, si, w, sampler, stats, L, light);
      if (light.pending && !scene.occluded(light.shadow_ray)) L += light.Ld;
    }
    return L;
  }

 public:
  // The paths of a packet advance together, one vertex each per round, so that their rays and
  // their shadow rays are traced as Embree packets; each path's result is the one trace gives.
  void Li_packet(const RenderScene& scene, const Ray* camera_rays, SampledWavelengths* w, Sampler* const* samplers,
                 int count, SampledSpectrum* L, PathStats& stats) const override {
    PathState p[kRayPacketSize];
    Ray rays[kRayPacketSize];
    PendingLight lights[kRayPacketSize];
    for (int i = 0; i < count; ++i) {
      p[i].ray = rays[i] = camera_rays[i];
      p[i].prev_p = camera_rays[i].o;
      L[i] = SampledSpectrum(0.0f);
    }
    trace_packet(
        scene, count, rays, stats,
        [&](int i, const std::optional<SurfaceInteraction>& hit, Ray& next, std::optional<Ray>& shadow) {
          lights[i] = PendingLight();
          const bool alive = shade(scene, p[i], hit, w[i], *samplers[i], stats, L[i], lights[i]);
          next = p[i].ray;
          if (lights[i].pending) shadow = lights[i].shadow_ray;
          return alive;
        },
        [&](int i) { L[i] += lights[i].Ld; });
  }

 private:
  int max_depth_, rr_depth_;
  bool hide_emitters_;
};

}  // namespace

std::unique_ptr<Integrator> make_path_integrator(int max_depth, int rr_depth, bool hide_emitters) {
  return std::make_unique<PathIntegrator>(max_depth, rr_depth, hide_emitters);
}

Plugin<IntegratorFactory> path_integrator_plugin() {
  return {"path",
          [](const SceneNode& node) {
            const bool hide = node.get_bool("hide_emitters", false);
            const DepthParameters depth = read_depth_parameters(node);
            return make_path_integrator(depth.max_depth, depth.rr_depth, hide);
          },
          "Unidirectional path tracing with next-event estimation and MIS (power heuristic), Mitsuba 3's semantics.",
          {{"max_depth", "integer", "-1", "longest path in segments, the camera ray included; -1: no limit"},
           {"rr_depth", "integer", "5", "depth from which Russian roulette may end paths"},
           {"hide_emitters", "boolean", "false", "emitters seen directly by the camera appear black"}}};
}

}  // namespace spectra
