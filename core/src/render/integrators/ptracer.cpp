// `ptracer`: particle tracing, Mitsuba 3's integrator of that name (src/integrators/ptracer.cpp
// there) with its parameters. Each light path starts at an emitter chosen uniformly, and every
// vertex that can scatter into a direction of its choice (a surface with a smooth lobe, or the
// emitter itself) is joined to the camera (its pinhole, or a point of its lens) by a shadow ray and splats its contribution where it
// lands on the film (Veach 1997 §10.2, "light tracing"; pbrt-v4's BDPT with t = 1).
//
// Transport is of importance, not radiance, so the BSDF is used in its adjoint form at each
// scattering vertex (light_paths.h: Veach's η² and shading-normal corrections). At a connection
// the BSDF is evaluated with its own roles (camera side ωc, light side ωo), f(ωc, ωo)|ωo·ns|,
// which is the radiance BSDF and needs no η² correction; the geometry gives |ωc·ng| at the vertex
// and the shading-normal correction 1/|ωo·ng|.
//
// Hero wavelengths are carried throughout; a dispersive refraction terminates the secondaries as
// in the path integrator (the BSDF does that in its sample call). Each path has N = spp × pixels
// light paths' share; the film is scaled by pixels / paths traced (splat_film.h).
//
// `hide_emitters` follows Mitsuba: the emitter vertex's own connection to the camera (an emitter
// seen directly) is not made. An environment emitter's vertex is at infinity: its connection is a
// camera ray from a uniform film position that escapes (Mitsuba's sample_visible_emitters draws
// that direction by the emitter's light sampling instead, which rarely lands in a narrow view of
// a constant sky). A point light is never seen directly (as in `path`).
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "render/integrators/depth_parameters.h"
#include "render/integrators/light_paths.h"
#include "render/integrators/particle_blocks.h"
#include "render/integrators/path_terms.h"
#include "spectra/render/integrator.h"
#include "spectra/render/render_scene.h"
#include "spectra/render/sampler.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/scene/scene_error.h"

namespace spectra {

namespace {

// Where a block of light paths puts its splats, prepared by the film they are for.
struct Splats {
  const SplatFilm& film;
  std::vector<PreparedSplat>& list;
};

class ParticleTracer final : public Integrator {
 public:
  ParticleTracer(int max_depth, int rr_depth, bool hide, int samples_per_pass)
      : max_depth_(max_depth < 0 ? std::numeric_limits<int>::max() : max_depth), rr_depth_(rr_depth),
        hide_emitters_(hide), samples_per_pass_(samples_per_pass) {}

  SampledSpectrum Li(const RenderScene&, const Ray&, SampledWavelengths&, Sampler&, PathStats&) const override {
    throw std::logic_error("ptracer traces paths from the emitters and has no radiance along a camera ray");
  }

  std::string to_string() const override {
    return "ptracer(max_depth=" + depth_text(max_depth_) + ", rr_depth=" + std::to_string(rr_depth_) +
           ", samples_per_pass=" + std::to_string(samples_per_pass_) + ")";
  }

  bool render_image(const RenderScene& scene, const RenderSettings& settings, const ProgressCallback& progress,
                    const CancelToken* cancel, RenderResult& out) const override {
    if (!scene.camera) throw std::invalid_argument("render: scene has no camera");
    if (const std::optional<std::string> why = scene.camera->cannot_connect_reason())
      throw SceneError("the ptracer integrator joins light paths to the camera, and the " +
                       scene.camera->plugin_name() + " sensor cannot be joined to: " + *why +
                       "; render this scene with `path`");
    for (const auto& e : scene.emitters())
      if (!e->emits_particles())
        throw SceneError("the ptracer integrator needs emitters that emit particles, and " + e->to_string() +
                         " cannot; render this scene with `path`");
    SamplerSettings sampler_settings = scene.sampler;
    if (settings.spp) sampler_settings.sample_count = settings.spp;
    if (settings.seed) sampler_settings.seed = *settings.seed;
    const std::unique_ptr<Sampler> prototype = make_sampler(sampler_settings);
    const int width = scene.film.width, height = scene.film.height;
    const uint64_t pixels = uint64_t(width) * uint64_t(height);
    const uint64_t particles = uint64_t(sampler_settings.sample_count) * pixels;
    const uint64_t per_pass = samples_per_pass_ > 0 ? uint64_t(samples_per_pass_) * pixels : 0;
    const BoundingSphere sphere = bounding_sphere(scene);

    SplatFilm film(scene.film);
    const ParticleRunStats run = run_particle_blocks(
        scene.emitters().empty() ? 0 : particles, per_pass, settings.threads, film,
        [&](uint64_t first, uint64_t last, std::vector<PreparedSplat>& list, PathStats& stats) {
          Splats splats{film, list};
          const std::unique_ptr<Sampler> sampler = prototype->clone();
          for (uint64_t i = first; i < last; ++i) {
            const ParticleSamplerKey key = particle_sampler_key(i, width, height);
            sampler->start_pixel_sample(key.px, key.py, key.sample_index);
            trace(scene, sphere, *sampler, splats, stats);
          }
        },
        progress, cancel);
    const double scale = run.particles_done ? double(pixels) / double(run.particles_done) : 0.0;
    out.image = film.develop(scale);
    if (scene.film.spectral_bins > 0) out.spectral = film.develop_spectral(scale);
    out.stats = run.render;
    out.stats.invalid_samples = film.invalid_samples();
    return true;
  }

 private:
  static std::string depth_text(int d) { return d == std::numeric_limits<int>::max() ? "-1" : std::to_string(d); }

  // Adds the splat of `value` (already times the camera importance) seen along `shadow`, when the
  // value is worth a ray and the ray is clear. A value that is not finite is kept for the film
  // to count and drop.
  static void splat_if_visible(const RenderScene& scene, const Ray& shadow, const CameraConnection& c,
                               const SampledSpectrum& value, const SampledWavelengths& w, Splats& splats,
                               PathStats& stats) {
    if (value.is_finite() && value.is_black()) return;
    if (value.is_finite()) {
      ++stats.rays;
      if (scene.occluded(shadow)) return;
    }
    splats.list.push_back(splats.film.prepare({c.film_pos, value, w}));
  }

  // One light path: its emitter vertex, then the vertices it finds.
  void trace(const RenderScene& scene, const BoundingSphere& sphere, Sampler& sampler, Splats& splats,
             PathStats& stats) const {
    SampledWavelengths w = SampledWavelengths::sample(sampler.get_1d());
    const auto& emitters = scene.emitters();
    const size_t n = emitters.size();
    const Emitter& emitter = *emitters[std::min(size_t(sampler.get_1d() * n), n - 1)];
    const float choice_pdf = 1.0f / float(n);
    const Vec2 u_pos = sampler.get_2d(), u_dir = sampler.get_2d(), u_visible = sampler.get_2d();
    const std::optional<EmittedRay> e = emitter.sample_emission(u_pos, u_dir, w, sphere);
    if (!hide_emitters_ && max_depth_ >= 1)
      connect_emitter(scene, emitter, e, u_visible, lens_sample(scene, sampler), choice_pdf, w, splats, stats);
    if (!e || max_depth_ < 2) return;

    Particle p;
    p.ray = e->ray;
    p.beta = e->weight * (1.0f / choice_pdf);
    while (true) {
      const std::optional<SurfaceInteraction> si = next_scattering_vertex(scene, p, w, stats);
      if (!si) return;
      const Bsdf& bsdf = *si->shape->bsdf;
      const Vec3 wo_world = -p.ray.d;
      const Vec3 wo = si->shading.to_local(wo_world);
      if (bsdf.has_smooth()) connect_vertex(scene, *si, bsdf, p, wo_world, wo, w, lens_sample(scene, sampler), splats, stats);
      // The next vertex's connection would make a path of segments + 2.
      if (p.segments + 2 > max_depth_) return;
      if (!scatter_particle(*si, bsdf, wo_world, wo, rr_depth_, sampler, w, p, stats)) return;
    }
  }

  // A point on the camera's lens, drawn only for a lens so that a pinhole's streams stay as they were.
  static Vec2 lens_sample(const RenderScene& scene, Sampler& sampler) {
    return scene.camera->needs_lens_sample() ? sampler.get_2d() : Vec2(0.5f, 0.5f);
  }

  // The light path so far, ending at `si` and turned towards the camera.
  void connect_vertex(const RenderScene& scene, const SurfaceInteraction& si, const Bsdf& bsdf, const Particle& p,
                      Vec3 wo_world, Vec3 wo, const SampledWavelengths& w, Vec2 u_lens, Splats& splats,
                      PathStats& stats) const {
    if (p.segments + 1 > max_depth_) return;
    const std::optional<CameraConnection> c = scene.camera->connect(si.p, u_lens);
    if (!c) return;
    const float cos_o_geo = std::fabs(dot(wo_world, si.n_geo));
    if (!(cos_o_geo > 0)) return;
    SampledWavelengths wc = w;
    const SampledSpectrum f = bsdf.eval(si, si.shading.to_local(c->wi), wo, wc);
    SampledSpectrum value = p.beta * f * (std::fabs(dot(c->wi, si.n_geo)) / cos_o_geo * c->importance);
    if (p.medium_sigma_a) value *= transmittance(*p.medium_sigma_a, wc, c->dist);
    splat_if_visible(scene, si.spawn_to(c->p_camera), *c, value, wc, splats, stats);
  }

  // The emitter seen directly: the light path of one segment.
  void connect_emitter(const RenderScene& scene, const Emitter& emitter, const std::optional<EmittedRay>& e,
                       Vec2 u_visible, Vec2 u_lens, float choice_pdf, const SampledWavelengths& w,
                       Splats& splats, PathStats& stats) const {
    const Camera& camera = *scene.camera;
    if (emitter.is_environment()) {
      // A ray from a uniform film position has the density We, so Le·We/pdf is Le: the camera's
      // own sampling, which finds a sky in a narrow view where the emitter's (uniform, for a
      // constant sky) would rarely land in the image. Mitsuba draws the direction by the
      // emitter's sampling instead.
      CameraConnection c;
      c.film_pos = Vec2(u_visible.x * float(scene.film.width), u_visible.y * float(scene.film.height));
      const Ray ray = camera.generate_ray(c.film_pos, u_lens);
      const SampledSpectrum value = emitter.eval_environment(ray.d, w) * (1.0f / choice_pdf);
      splat_if_visible(scene, ray, c, value, w, splats, stats);
      return;
    }
    if (!e || e->delta_position || e->delta_direction) return;
    const std::optional<CameraConnection> c = camera.connect(e->p, u_lens);
    if (!c) return;
    SurfaceInteraction at;
    at.p = e->p;
    at.n_geo = e->n;
    at.shading = Frame(e->n);
    at.uv = e->uv;
    const SampledSpectrum Le = emitter.eval_surface(at, c->wi, w);
    const SampledSpectrum value = Le * (std::fabs(dot(e->n, c->wi)) * c->importance / (e->pdf_pos * choice_pdf));
    splat_if_visible(scene, at.spawn_to(c->p_camera), *c, value, w, splats, stats);
  }

  int max_depth_, rr_depth_;
  bool hide_emitters_;
  int samples_per_pass_;
};

}  // namespace

std::unique_ptr<Integrator> make_ptracer_integrator(int max_depth, int rr_depth, bool hide_emitters,
                                                    int samples_per_pass) {
  return std::make_unique<ParticleTracer>(max_depth, rr_depth, hide_emitters, samples_per_pass);
}

Plugin<IntegratorFactory> ptracer_integrator_plugin() {
  return {"ptracer",
          [](const SceneNode& node) {
            const bool hide = node.get_bool("hide_emitters", false);
            const DepthParameters depth = read_depth_parameters(node);
            const int64_t per_pass = node.get_int("samples_per_pass", -1);
            constexpr int64_t kMax = std::numeric_limits<int>::max();
            if (per_pass < -1 || per_pass == 0 || per_pass > kMax)
              node.fail("samples_per_pass", "must be -1 (one pass) or lie in [1, " + std::to_string(kMax) +
                                                "], got " + std::to_string(per_pass));
            return make_ptracer_integrator(depth.max_depth, depth.rr_depth, hide, int(per_pass));
          },
          "Particle tracing from the emitters, each vertex joined to the camera (Mitsuba 3's ptracer): caustics on "
          "diffuse surfaces.",
          {{"max_depth", "integer", "-1", "longest path in segments, light to camera; -1: no limit"},
           {"rr_depth", "integer", "5", "path length from which Russian roulette may end paths"},
           {"hide_emitters", "boolean", "false", "emitters seen directly by the camera appear black"},
           {"samples_per_pass", "integer", "-1",
            "light paths per pixel in each pass; -1: one pass (the image does not depend on it)"}}};
}

}  // namespace spectra
