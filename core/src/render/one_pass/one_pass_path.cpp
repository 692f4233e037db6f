// `path` for one-pass sweeps: PathIntegrator's transport (integrators/path.cpp: next-event
// estimation, MIS with the power heuristic, Russian roulette, the split at interference
// coatings, Beer–Lambert media), with one path serving every sweep point.
//
// Every sampling decision is made once per vertex, with a probability that does not depend on
// the point; each point k then carries its own throughput f_k / pdf:
// - A material that is the same at every point is sampled and evaluated once, as the path
//   integrator does, and its weight is common.
// - A material that varies is sampled from the mixture of the points' own samplers: point j is
//   chosen uniformly (from the lobe number, rescaled, so no sampler dimension moves) and its BSDF
//   sampled. The density is then pdf(ω) = (1/N) Σ_k pdf_k(ω), and for a delta lobe the
//   probability is (1/N) Σ_k P_k(lobe). Since each BSDF's own sampler reaches all of its support
//   (pdf_k > 0 wherever f_k > 0), the mixture is positive wherever any point's f is, so every
//   point's estimate is unbiased. MIS with light sampling uses the same mixture density.
// - Emitters are chosen uniformly and sampled by where they are, which the sweep does not change
//   (OnePassSweep checks it); each point evaluates its own radiance there.
// - Russian roulette uses the largest throughput over the points, so the decision is shared and
//   each point is divided by the same survival probability.
// With one point nothing varies and each line below reduces to PathIntegrator's, in the same
// order, so the image is bit-identical.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "render/integrators/light_sampling.h"
#include "render/integrators/packet_paths.h"
#include "render/integrators/path_terms.h"
#include "render/one_pass/one_pass_integrator.h"
#include "render/one_pass/sweep_points.h"
#include "spectra/render/sampler.h"

namespace spectra {

namespace {

class OnePassPathIntegrator final : public OnePassIntegrator {
 public:
  OnePassPathIntegrator(int max_depth, int rr_depth, bool hide)
      : max_depth_(max_depth < 0 ? std::numeric_limits<int>::max() : max_depth), rr_depth_(rr_depth),
        hide_emitters_(hide) {}

  void Li(const RenderScene& scene, const SweepPoints& points, const Ray& camera_ray, SampledWavelengths& w,
          Sampler& sampler, PathStats& stats, SampledSpectrum* L) const override {
    const int n = points.count();
    // Per thread and reused from sample to sample, as are the path's scratch buffers: a path
    // allocates nothing once the thread has rendered its first.
    thread_local std::vector<SampledSpectrum> beta;
    thread_local PathBuffers buffers;
    beta.assign(size_t(n), SampledSpectrum(1.0f));
    for (int k = 0; k < n; ++k) L[k] = SampledSpectrum(0.0f);
    bool varied = false;
    PathState path;
    path.ray = camera_ray;
    path.prev_p = camera_ray.o;
    path.beta = beta.data();
    path.varied = &varied;
    trace(scene, points, path, w, sampler, stats, L, buffers);
  }

 private:
  // PathIntegrator's PathState, with one throughput per point and the medium named by the shape
  // whose (per-point) BSDF declares it.
  struct PathState {
    Ray ray;
    SampledSpectrum* beta = nullptr;  // one per point
    float eta_scale = 1.0f;
    float prev_bsdf_pdf = 0.0f;
    bool prev_delta = true;
    Vec3 prev_p;
    int medium_shape = -1;
    int depth = 1;
    bool may_split = true;
    // Set once anything that differs between points has touched the path (or a branch of it):
    // until then every point's radiance is the same.
    bool* varied = nullptr;
  };

  // Per-point factors of one event: `common` when the material is the same at every point,
  // else factor[k].
  struct Weights {
    bool varies = false;
    SampledSpectrum common;
    std::vector<SampledSpectrum> per_point;
    const SampledSpectrum& operator[](int k) const { return varies ? per_point[size_t(k)] : common; }
  };

  static float max_throughput(const PathState& p, int n) {
    float m = p.beta[0].max_value();
    for (int k = 1; k < n; ++k) m = std::max(m, p.beta[k].max_value());
    return m;
  }

  bool advance(PathState& p, int n, const SurfaceInteraction& si, const Bsdf& bsdf, const BsdfSample& bs,
               const Weights& weight, int shape, Sampler& sampler) const {
    if (weight.varies) *p.varied = true;
    for (int k = 0; k < n; ++k) p.beta[k] *= weight[k];
    p.eta_scale *= bs.eta * bs.eta;
    if ((bs.lobe & (kBsdfDeltaTransmission | kBsdfGlossyTransmission)) && bsdf.interior_sigma_a())
      p.medium_shape = cos_theta(bs.wo) < 0 ? shape : -1;
    p.prev_delta = (bs.lobe & kBsdfDelta) != 0;
    p.prev_bsdf_pdf = bs.pdf;
    p.prev_p = si.p;
    p.ray = si.spawn(si.shading.to_world(bs.wo));
    const float beta_max = max_throughput(p, n);
    if (!(beta_max > 0)) return false;
    if (p.depth >= rr_depth_) {
      const float q = std::min(beta_max * p.eta_scale, 0.95f);
      if (sampler.get_1d() >= q) return false;
      for (int k = 0; k < n; ++k) p.beta[k] *= 1.0f / q;
    }
    ++p.depth;
    return true;
  }

  // The delta lobe `lobe` of every point's BSDF at `si`: the sample (of the first point that
  // has the lobe; they share its direction), and each point's value f·|cos θo| / δ in `value`
  // (0 where the point lacks the lobe). Returns no sample when no point has it.
  static std::optional<BsdfSample> delta_lobe(const SweepPoints& points, int shape, const SurfaceInteraction& si,
                                              Vec3 wi, unsigned lobe, Vec2 u_dir,
                                              SampledWavelengths& w, std::vector<SampledSpectrum>& value,
                                              float* mean_probability) {
    const int n = points.count();
    // Per thread, reused from vertex to vertex: nothing here calls back into delta_lobe.
    thread_local std::vector<std::optional<BsdfSample>> samples;
    thread_local std::vector<SampledWavelengths> sample_w;
    samples.resize(size_t(n));
    sample_w.resize(size_t(n));
    points.bsdf_points(shape).sample(si, wi, delta_lobe_u(lobe), u_dir, w, samples.data(), sample_w.data());
    std::optional<BsdfSample> first;
    SampledWavelengths first_w = w;
    double probability = 0;
    value.assign(size_t(n), SampledSpectrum(0.0f));
    for (int k = 0; k < n; ++k) {
      const std::optional<BsdfSample>& bs = samples[size_t(k)];
      if (!bs || bs->lobe != lobe || !(bs->pdf > 0)) continue;
      value[size_t(k)] = bs->weight * bs->pdf;
      probability += bs->pdf;
      if (!first) first = bs, first_w = sample_w[size_t(k)];
    }
    if (mean_probability) *mean_probability = float(probability / n);
    if (first) w = first_w;
    return first;
  }

  // PathIntegrator::split for every point. Where the BSDF varies, each point evaluates both
  // lobes (Bsdf::sample_delta_lobes, for all points in one call) and its value goes to its own
  // branch throughput; the branch follows the first point that has the lobe (they share its
  // direction).
  void split(const RenderScene& scene, const SweepPoints& points, const PathState& p, const SurfaceInteraction& si,
             int shape, Vec3 wi, Vec2 u_dir, SampledWavelengths& w, Sampler& sampler, PathStats& stats,
             SampledSpectrum* L) const {
    const int n = points.count();
    const Bsdf& bsdf = *si.shape->bsdf;
    const bool varies = points.bsdf_varies(shape);
    // Per thread, reused from split to split: a branch never splits again (may_split), so
    // nothing below re-enters split on this thread.
    thread_local std::vector<DeltaLobes> lobes;
    thread_local std::vector<SampledSpectrum> branch_beta, branch_L, split_L;
    thread_local Weights weight;
    thread_local PathBuffers branch_buffers;
    if (varies) {
      lobes.resize(size_t(n));
      points.bsdf_points(shape).sample_delta_lobes(si, wi, u_dir, w, lobes.data());
    } else {
      lobes.assign(1, bsdf.sample_delta_lobes(si, wi, u_dir, w));
    }
    branch_beta.resize(size_t(n));
    branch_L.resize(size_t(n));
    split_L.assign(size_t(n), SampledSpectrum(0.0f));
    for (int b = 0; b < 2; ++b) {
      weight.varies = varies;
      if (varies) weight.per_point.assign(size_t(n), SampledSpectrum(0.0f));
      const BsdfSample* bs = nullptr;
      const SampledWavelengths* bw = nullptr;
      // The branch's lobe read in place (not through branches_of, whose array on the stack cost
      // a store-to-load round trip per point in this loop).
      const unsigned lobe_bit = b == 0 ? kBsdfDeltaReflection : kBsdfDeltaTransmission;
      for (size_t k = 0; k < lobes.size(); ++k) {
        const std::optional<BsdfSample>& sample = b == 0 ? lobes[k].reflection : lobes[k].transmission;
        if (!sample || sample->lobe != lobe_bit || !(sample->pdf > 0)) continue;
        const SampledSpectrum value = sample->weight * sample->pdf;
        if (varies) weight.per_point[k] = value;
        else weight.common = value;
        if (!bs) bs = &*sample, bw = b == 0 ? &lobes[k].reflection_w : &lobes[k].transmission_w;
      }
      if (!bs) continue;
      SampledWavelengths wb = *bw;
      if (!w.secondary_terminated() && wb.secondary_terminated()) ++stats.secondary_terminated;
      PathState branch = p;
      std::copy(p.beta, p.beta + n, branch_beta.begin());
      branch.beta = branch_beta.data();
      branch.may_split = false;
      if (!advance(branch, n, si, bsdf, *bs, weight, shape, sampler)) continue;
      for (int k = 0; k < n; ++k) branch_L[size_t(k)] = SampledSpectrum(0.0f);
      trace(scene, points, branch, wb, sampler, stats, branch_L.data(), branch_buffers);
      for (int k = 0; k < n; ++k) split_L[size_t(k)] += for_parent_wavelengths(branch_L[size_t(k)], wb, w);
    }
    // Added once both branches are summed, as PathIntegrator::shade adds split()'s result.
    for (int k = 0; k < n; ++k) L[k] += split_L[size_t(k)];
  }

  // Adds beta_k · Le_k · weight to each L_k, where `emitted(k)` is point k's radiance; an
  // emitter that does not vary is evaluated once.
  template <class Emitted>
  static void add_emission(const PathState& p, int n, bool varies, const Emitted& emitted, float weight,
                           SampledSpectrum* L) {
    if (!varies) {
      const SampledSpectrum Le = emitted(0);
      if (Le.is_black()) return;
      for (int k = 0; k < n; ++k) L[k] += p.beta[k] * Le * weight;
      return;
    }
    *p.varied = true;
    for (int k = 0; k < n; ++k) {
      const SampledSpectrum Le = emitted(k);
      if (!Le.is_black()) L[k] += p.beta[k] * Le * weight;
    }
  }

  // The attenuation of the medium the path is in over `t`, at each point.
  void attenuate(const SweepPoints& points, PathState& p, int n, const SampledWavelengths& w, float t) const {
    const int s = p.medium_shape;
    if (!points.bsdf_varies(s)) {
      const SampledSpectrum tr = transmittance(*points.bsdf(0, s).interior_sigma_a(), w, t);
      for (int k = 0; k < n; ++k) p.beta[k] *= tr;
      return;
    }
    *p.varied = true;
    for (int k = 0; k < n; ++k) p.beta[k] *= transmittance(*points.bsdf(k, s).interior_sigma_a(), w, t);
  }

  // A light sample prepared at a vertex, one contribution per point: they count if the shadow
  // ray is clear.
  struct PendingLight {
    Ray shadow_ray;
    std::vector<SampledSpectrum> Ld;
    bool pending = false;
  };

  // Scratch space of one path, kept between its vertices to avoid allocations and repeated work.
  struct Scratch {
    Weights bsdf_weight, light_f;
    std::vector<SampledSpectrum> light_radiance;
    // Emitter e's uniform radiance at point k (Emitter::uniform_radiance) at the path's
    // wavelengths, computed when first needed: a path keeps its wavelengths (terminating the
    // secondary ones changes their pdfs, not where they are).
    std::vector<SampledSpectrum> radiance;
    std::vector<signed char> radiance_known;  // 0 not yet, 1 known, -1 not uniform

    void start_path(const SweepPoints& points, const RenderScene& scene) {
      radiance_known.assign(scene.emitters().size() * size_t(points.count()), 0);
      radiance.resize(radiance_known.size());
    }
    const SampledSpectrum* uniform_radiance(const SweepPoints& points, int e, int k, const SampledWavelengths& w) {
      const size_t i = size_t(e) * size_t(points.count()) + size_t(k);
      if (radiance_known.size() <= i) return nullptr;
      if (radiance_known[i] == 0) {
        const auto r = points.emitter(k, e).uniform_radiance(w);
        radiance_known[i] = r ? 1 : -1;
        if (r) radiance[i] = *r;
      }
      return radiance_known[i] > 0 ? &radiance[i] : nullptr;
    }
  };

  // PathIntegrator::shade for every point: adds what the vertex sees to each L_k, prepares the
  // light sample in `light` and moves `p` on; false when the path ends here.
  bool shade(const RenderScene& scene, const SweepPoints& points, PathState& p, const std::optional<SurfaceInteraction>& si,
             SampledWavelengths& w, Sampler& sampler, PathStats& stats, SampledSpectrum* L, PendingLight& light,
             Scratch& scratch) const {
    const int n = points.count();
    const float choice_pdf = emitter_choice_pdf(scene);
    if (p.medium_shape >= 0) {
      attenuate(points, p, n, w, si ? norm(si->p - p.ray.o) : std::numeric_limits<float>::infinity());
      bool black = true;
      for (int k = 0; k < n && black; ++k) black = p.beta[k].is_black();
      if (black) return false;
    }

    if (!si) {
      for (const Emitter* env : scene.environment_emitters()) {
        if (p.depth == 1 && hide_emitters_) break;
        const int e = points.emitter_index(env);
        float weight = 1.0f;
        if (!p.prev_delta) weight = power_heuristic(p.prev_bsdf_pdf, env->pdf(p.prev_p, nullptr, p.ray.d) * choice_pdf);
        add_emission(p, n, points.emitter_varies(e),
                     [&](int k) { return points.emitter(k, e).eval_environment(p.ray.d, w); }, weight, L);
      }
      return false;
    }

    const int shape = points.shape_index(si->shape);
    if (si->shape->emitter && !(p.depth == 1 && hide_emitters_)) {
      const Emitter& emitter = *si->shape->emitter;
      float weight = 1.0f;
      if (!p.prev_delta) weight = power_heuristic(p.prev_bsdf_pdf, emitter.pdf(p.prev_p, &*si, p.ray.d) * choice_pdf);
      // Point 0's value says whether the surface emits this way at all (the side); where every
      // point's emitter is uniform, the others take their cached radiance.
      const SampledSpectrum Le0 = emitter.eval_surface(*si, -p.ray.d, w);
      const int e = points.shape_emitter_varies(shape) ? points.emitter_index(&emitter) : -1;
      add_emission(p, n, e >= 0,
                   [&](int k) {
                     if (k == 0 || Le0.is_black()) return Le0;
                     if (const SampledSpectrum* r = scratch.uniform_radiance(points, e, k, w)) return *r;
                     return points.shape_emitter(k, shape).eval_surface(*si, -p.ray.d, w);
                   },
                   weight, L);
    }

    if (p.depth >= max_depth_ || !si->shape->bsdf) return false;
    const Bsdf& bsdf = *si->shape->bsdf;
    const bool varies = points.bsdf_varies(shape);
    const Vec3 wi = si->shading.to_local(-p.ray.d);

    const float u_light_choice = sampler.get_1d();
    const Vec2 u_light = sampler.get_2d();
    const float u_lobe = sampler.get_1d();
    const Vec2 u_dir = sampler.get_2d();
    if (p.may_split && !bsdf.has_smooth() && bsdf.split_delta_lobes()) {
      if (varies) *p.varied = true;
      split(scene, points, p, *si, shape, wi, u_dir, w, sampler, stats, L);
      return false;
    }
    std::optional<ChosenEmitterSample> ls;
    Vec3 wo_light;
    if (bsdf.has_smooth()) {
      ls = sample_one_emitter(scene, si->p, u_light_choice, u_light, w);
      if (ls) wo_light = si->shading.to_local(ls->sample.wi);
    }
    const bool was_terminated = w.secondary_terminated();
    Weights& light_f = scratch.light_f;
    Weights& bsdf_weight = scratch.bsdf_weight;
    std::optional<BsdfSample> bs;
    float pdf_light = 0;
    bool light_black = true;
    if (!varies) {
      const BsdfVertex v = bsdf.eval_and_sample(*si, wi, ls ? &wo_light : nullptr, u_lobe, u_dir, w);
      light_f.varies = false;
      light_f.common = v.f_light;
      light_black = v.f_light.is_black();
      pdf_light = v.pdf_light;
      bs = v.sample;
      if (bs) bsdf_weight.varies = false, bsdf_weight.common = bs->weight;
    } else {
      *p.varied = true;
      bs = sample_mixture(points, shape, *si, wi, ls ? &wo_light : nullptr, u_lobe, u_dir, w, light_f, &pdf_light,
                          bsdf_weight);
      for (int k = 0; k < n && light_black; ++k) light_black = light_f[k].is_black();
    }

    if (ls && !light_black) {
      ++stats.rays;
      const float weight = ls->sample.is_delta ? 1.0f : power_heuristic(ls->pdf, pdf_light);
      const int e = int(ls->index);
      const bool emitter_varies = points.emitter_varies(e);
      if (emitter_varies || light_f.varies || (p.medium_shape >= 0 && points.bsdf_varies(p.medium_shape)))
        *p.varied = true;
      scratch.light_radiance.resize(size_t(n));
      for (int k = 0; k < n; ++k) {
        SampledSpectrum radiance = ls->sample.radiance;
        if (emitter_varies && k > 0) {
          if (const SampledSpectrum* r = scratch.uniform_radiance(points, e, k, w)) {
            radiance = *r;
          } else {
            const auto s = points.emitter(k, e).sample(si->p, u_light, w);
            radiance = s ? s->radiance : SampledSpectrum(0.0f);
          }
        }
        scratch.light_radiance[size_t(k)] = radiance;
      }
      light.Ld.resize(size_t(n));
      for (int k = 0; k < n; ++k) {
        SampledSpectrum Ld = p.beta[k] * light_f[k] * scratch.light_radiance[size_t(k)] * (weight / ls->pdf);
        if (p.medium_shape >= 0) {
          const Bsdf& medium = points.bsdf(points.bsdf_varies(p.medium_shape) ? k : 0, p.medium_shape);
          Ld *= transmittance(*medium.interior_sigma_a(), w, ls->sample.dist);
        }
        light.Ld[size_t(k)] = Ld;
      }
      light.shadow_ray = shadow_ray(*si, ls->sample);
      light.pending = true;
    }

    if (!bs) return false;
    if (!was_terminated && w.secondary_terminated()) ++stats.secondary_terminated;
    return advance(p, n, *si, bsdf, *bs, bsdf_weight, shape, sampler);
  }

  // What trace() keeps between the vertices of one path, owned by its caller so that it can be
  // reused from path to path.
  struct PathBuffers {
    Scratch scratch;
    PendingLight light;
  };

  void trace(const RenderScene& scene, const SweepPoints& points, PathState& p, SampledWavelengths& w, Sampler& sampler,
             PathStats& stats, SampledSpectrum* L, PathBuffers& buffers) const {
    const int n = points.count();
    Scratch& scratch = buffers.scratch;
    scratch.start_path(points, scene);
    PendingLight& light = buffers.light;
    for (bool alive = true; alive;) {
      const auto si = scene.intersect(p.ray);
      ++stats.rays;
      light.pending = false;
      alive = shade(scene, points, p, si, w, sampler, stats, L, light, scratch);
      if (light.pending && !scene.occluded(light.shadow_ray))
        for (int k = 0; k < n; ++k) L[k] += light.Ld[size_t(k)];
    }
  }

 public:
  // PathIntegrator::Li_packet for every point: the paths of a packet advance together, so that
  // their rays and shadow rays are traced as Embree packets, exactly as the path integrator
  // traces them.
  void Li_packet(const RenderScene& scene, const SweepPoints& points, const Ray* camera_rays, SampledWavelengths* w,
                 Sampler* const* samplers, int count, SampledSpectrum* L, bool* same, PathStats& stats) const override {
    const int n = points.count();
    bool varied[kRayPacketSize] = {};
    // Per thread, reused from packet to packet (see Li).
    thread_local std::vector<SampledSpectrum> beta;
    thread_local PendingLight lights[kRayPacketSize];
    thread_local Scratch scratch[kRayPacketSize];
    beta.assign(size_t(kRayPacketSize) * n, SampledSpectrum(1.0f));
    PathState p[kRayPacketSize];
    Ray rays[kRayPacketSize];
    for (int i = 0; i < count; ++i) {
      p[i].ray = rays[i] = camera_rays[i];
      p[i].prev_p = camera_rays[i].o;
      p[i].beta = beta.data() + size_t(i) * n;
      p[i].varied = &varied[i];
      scratch[i].start_path(points, scene);
      for (int k = 0; k < n; ++k) L[size_t(i) * n + k] = SampledSpectrum(0.0f);
    }
    trace_packet(
        scene, count, rays, stats,
        [&](int i, const std::optional<SurfaceInteraction>& hit, Ray& next, std::optional<Ray>& shadow) {
          lights[i].pending = false;
          const bool alive =
              shade(scene, points, p[i], hit, w[i], *samplers[i], stats, L + size_t(i) * n, lights[i], scratch[i]);
          next = p[i].ray;
          if (lights[i].pending) shadow = lights[i].shadow_ray;
          return alive;
        },
        [&](int i) {
          for (int k = 0; k < n; ++k) L[size_t(i) * n + k] += lights[i].Ld[size_t(k)];
        });
    for (int i = 0; i < count; ++i) same[i] = !varied[i];
  }

 private:
  // Samples the mixture of the points' BSDFs at a varying material (see the top of this file),
  // and evaluates every point towards the light sample `wo_light` (when given) into `light_f`,
  // with the mixture's density there in `pdf_light`. Returns the continuation, its mixture pdf
  // in its `pdf`, and each point's f_k·|cos θo| / pdf in `weight`.
  static std::optional<BsdfSample> sample_mixture(const SweepPoints& points, int shape, const SurfaceInteraction& si,
                                                  Vec3 wi, const Vec3* wo_light, float u_lobe, Vec2 u_dir,
                                                  SampledWavelengths& w, Weights& light_f, float* pdf_light,
                                                  Weights& weight) {
    const int n = points.count();
    const int j = std::min(int(u_lobe * float(n)), n - 1);
    const float u_j = std::min(u_lobe * float(n) - float(j), 1.0f - 0x1p-24f);
    SampledWavelengths wj = w;
    std::optional<BsdfSample> bs = points.bsdf(j, shape).sample(si, wi, u_j, u_dir, wj);
    // The light sample is evaluated with the path's wavelengths as they were, as the path
    // integrator does (eval_and_sample evaluates before it samples).
    light_f.varies = true;
    light_f.per_point.assign(size_t(n), SampledSpectrum(0.0f));
    // Per thread, reused from vertex to vertex; summed in the order of the points.
    thread_local std::vector<float> pdfs;
    pdfs.resize(size_t(n));
    const auto mean_pdf = [&] {
      double pdf_sum = 0;
      for (int k = 0; k < n; ++k) pdf_sum += pdfs[size_t(k)];
      return float(pdf_sum / n);
    };
    if (wo_light) {
      points.bsdf_points(shape).eval_pdf(si, wi, *wo_light, w, light_f.per_point.data(), pdfs.data());
      *pdf_light = mean_pdf();
    }
    w = wj;
    weight.varies = true;
    if (!bs) return std::nullopt;
    if (bs->lobe & kBsdfDelta) {
      float probability = 0;
      SampledWavelengths wd = w;
      if (!delta_lobe(points, shape, si, wi, bs->lobe, u_dir, wd, weight.per_point, &probability) || !(probability > 0))
        return std::nullopt;
      for (SampledSpectrum& v : weight.per_point) v *= 1.0f / probability;
      bs->pdf = probability;
      return bs;
    }
    weight.per_point.assign(size_t(n), SampledSpectrum(0.0f));
    points.bsdf_points(shape).eval_pdf(si, wi, bs->wo, w, weight.per_point.data(), pdfs.data());
    const float pdf = mean_pdf();
    if (!(pdf > 0)) return std::nullopt;
    for (SampledSpectrum& v : weight.per_point) v *= 1.0f / pdf;
    bs->pdf = pdf;
    return bs;
  }

  int max_depth_, rr_depth_;
  bool hide_emitters_;
};

}  // namespace

std::unique_ptr<OnePassIntegrator> make_one_pass_path_integrator(int max_depth, int rr_depth, bool hide_emitters) {
  return std::make_unique<OnePassPathIntegrator>(max_depth, rr_depth, hide_emitters);
}

}  // namespace spectra
