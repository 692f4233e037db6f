#include <algorithm>

#include "render/integrators/light_sampling.h"
#include "spectra/render/integrator.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/render/sampler.h"

namespace spectra {

namespace {

class DirectIntegrator final : public Integrator {
 public:
  DirectIntegrator(int emitter_samples, int bsdf_samples, bool hide)
      : emitter_samples_(emitter_samples), bsdf_samples_(bsdf_samples), hide_emitters_(hide) {}

  SampledSpectrum Li(const RenderScene& scene, const Ray& ray, SampledWavelengths& w, Sampler& sampler,
                     PathStats& stats) const override {
    SampledSpectrum L(0.0f);
    const auto si = scene.intersect(ray);
    ++stats.rays;
    if (!si) {
      if (!hide_emitters_)
        for (const Emitter* env : scene.environment_emitters()) L += env->eval_environment(ray.d, w);
      return L;
    }
    if (si->shape->emitter && !hide_emitters_) L += si->shape->emitter->eval_surface(*si, -ray.d, w);
    if (!si->shape->bsdf) return L;
    const Bsdf& bsdf = *si->shape->bsdf;
    const Vec3 wi = si->shading.to_local(-ray.d);
    const float choice_pdf = emitter_choice_pdf(scene);
    // Each strategy's samples count as `n` samples of it in the MIS weights (Veach's
    // multi-sample model).
    const float ne = float(emitter_samples_), nb = float(bsdf_samples_);

    for (int i = 0; i < emitter_samples_; ++i) {
      const float uc = sampler.get_1d();
      const Vec2 u = sampler.get_2d();
      if (!bsdf.has_smooth()) continue;
      auto ls = sample_one_emitter(scene, si->p, uc, u, w);
      if (!ls) continue;
      const Vec3 wo = si->shading.to_local(ls->sample.wi);
      const SampledSpectrum f = bsdf.eval(*si, wi, wo, w);
      if (f.is_black()) continue;
      ++stats.rays;
      if (scene.occluded(shadow_ray(*si, ls->sample))) continue;
      const float weight = ls->sample.is_delta
                               ? 1.0f
                               : power_heuristic(ne * ls->pdf, nb * bsdf.pdf(*si, wi, wo, w));
      L += f * ls->sample.radiance * (weight / (ls->pdf * ne));
    }

    for (int i = 0; i < bsdf_samples_; ++i) {
      const float ul = sampler.get_1d();
      const Vec2 u = sampler.get_2d();
      const auto bs = bsdf.sample(*si, wi, ul, u, w);
      if (!bs) continue;
      const Ray next = si->spawn(si->shading.to_world(bs->wo));
      const auto hit = scene.intersect(next);
      ++stats.rays;
      const bool delta = (bs->lobe & kBsdfDelta) != 0;
      if (!hit) {
        for (const Emitter* env : scene.environment_emitters()) {
          const float weight = delta ? 1.0f : power_heuristic(nb * bs->pdf, ne * env->pdf(si->p, nullptr, next.d) * choice_pdf);
          L += bs->weight * env->eval_environment(next.d, w) * (weight / nb);
        }
        continue;
      }
      if (!hit->shape->emitter) continue;
      const SampledSpectrum Le = hit->shape->emitter->eval_surface(*hit, -next.d, w);
      if (Le.is_black()) continue;
      const float weight =
          delta ? 1.0f
                : power_heuristic(nb * bs->pdf, ne * hit->shape->emitter->pdf(si->p, &*hit, next.d) * choice_pdf);
      L += bs->weight * Le * (weight / nb);
    }
    return L;
  }

  std::string to_string() const override {
    return "direct(emitter_samples=" + std::to_string(emitter_samples_) +
           ", bsdf_samples=" + std::to_string(bsdf_samples_) + ")";
  }

 private:
  int emitter_samples_, bsdf_samples_;
  bool hide_emitters_;
};

}  // namespace

std::unique_ptr<Integrator> make_direct_integrator(int emitter_samples, int bsdf_samples,
                                                   bool hide_emitters) {
  return std::make_unique<DirectIntegrator>(std::max(0, emitter_samples), std::max(0, bsdf_samples),
                                            hide_emitters);
}

Plugin<IntegratorFactory> direct_integrator_plugin() {
  return {"direct",
          [](const SceneNode& node) {
            const bool hide = node.get_bool("hide_emitters", false);
            const int64_t shading = node.get_int("shading_samples", 1);
            const int64_t es = node.get_int("emitter_samples", shading), bs = node.get_int("bsdf_samples", shading);
            if (es < 0 || bs < 0 || es > 1024 || bs > 1024) node.fail("", "sample counts must lie in [0, 1024]");
            return make_direct_integrator(int(es), int(bs), hide);
          },
          "Direct illumination only, by MIS of emitter and BSDF sampling.",
          {{"shading_samples", "integer", "1", "default of both counts below, in [0, 1024]"},
           {"emitter_samples", "integer", "shading_samples", "light samples per shading point, in [0, 1024]"},
           {"bsdf_samples", "integer", "shading_samples", "BSDF samples per shading point, in [0, 1024]"},
           {"hide_emitters", "boolean", "false", "emitters seen directly appear black"}}};
}

}  // namespace spectra
