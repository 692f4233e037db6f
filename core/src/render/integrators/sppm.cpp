// `sppm`: stochastic progressive photon mapping (Hachisuka & Jensen 2009, "Stochastic
// Progressive Photon Mapping"), as pbrt describes it (pbrt-v3, §16.2) and pbrt-v4's
// SPPMIntegrator does it (src/pbrt/cpu/integrators.cpp), with its parameters under this
// project's names (pbrt's photonsperiteration, radius; γ is our alpha). max_depth counts the
// whole path, light to camera, as `path` and `ptracer` do (pbrt's maxdepth bounds each side
// separately). It renders the light a camera sees on a diffuse surface through delta surfaces
// when that light itself came through delta surfaces: a caustic seen through glass or in a mirror
// (L S+ D S+ E), which `path` finds only by chance and `ptracer` never.
//
// Each iteration i:
//  1. Camera pass (sppm_camera_pass.h): one camera path per pixel, through delta (and glossy)
//     surfaces to a visible point on the first surface with a diffuse lobe, where it takes a
//     light sample. Emission and light samples go to the pixel's L_d.
//  2. Photon pass (sppm_photon_pass.h): photons_per_iteration photons from the emitters, in
//     rounds of at most kPhotonsPerRound; each round's records go into a hashed grid
//     (photon_grid.h) with cells of the largest radius, and every visible point gathers the
//     photons within its radius r: Φ += β_vp · f(ω_vp, ω_p) · Φ_p, M += 1.
//  3. Update (Hachisuka & Jensen's progressive radius reduction, pbrt-v3 §16.2): with α the
//     `alpha` parameter (pbrt's γ, fixed at 2/3 there),
//     N' = N + αM,  r' = r √(N'/(N + M)),  τ' = (τ + Φ) r'²/r².
// The pixel is L = L_d / I + τ / (N_e π r²) after I iterations of N_e = I · photons_per_iteration
// photons emitted. The bias of the density estimate vanishes as r → 0 while the variance stays
// bounded (α < 1), so the image converges to the right one (consistent, not unbiased). The bias
// is largest where the irradiance changes within a radius, as at a sharply focused caustic: the
// update assumes the photons it drops were spread evenly over the disk, and a disk that grazes
// the caustic keeps too much; it fades as the radii shrink. With α = 1 the radius stays and the
// density estimate only blurs, keeping the energy.
//
// Wavelengths. A photon's flux at λ can only be paired with a visible point's throughput at the
// same λ. As in pbrt-v4, every camera path and every photon of an iteration carries the same
// N = 4 hero wavelengths Λ_i (one sample of the visible-range density, stratified over the
// iterations by a base-3 radical inverse and rotated by the seed), so each deposit pairs them
// one for one: per iteration and pixel the estimate of L(λ_k) is exact in its spectral
// variable, and its colour
//   XYZ_i = (1/N) Σ_k x̄(λ_k) L_i(λ_k) / p(λ_k) / ∫ȳ
// is a linear function of it. Φ, τ and L_d are therefore kept as XYZ, each deposit turned into
// XYZ with the iteration's wavelengths; the update rescales them by r'²/r², which is linear too.
// The expectation over iterations of the hero set is the integral over λ, so the colour
// converges with the image. A dispersive refraction drops a path's secondary wavelengths
// (the hero keeps its pdf / N): a deposit where the photon or the visible point dropped them
// counts at the hero alone with that pdf (pbrt-v4's TerminateSecondary on the photon's
// wavelengths), which is the single-wavelength estimator at λ_0, unbiased over iterations.
// The density estimate is per unit true (geometric) area: a photon arriving along ω_p adds
// f(ω_vp, ω_p)|ω_p·n_s| / |ω_p·n_g| times its flux (Veach 1997 eq. 5.19), and only when the
// camera and photon segments together do not exceed max_depth.
//
// Not modelled: a BSDF with both a diffuse and a delta lobe (`plastic`'s smooth coat) gathers at
// its diffuse lobe only, so light its delta lobe would reflect is missed (pbrt-v4 keeps the
// emitters its delta lobe sees, and misses the rest too); the pixel filter is a box over the
// pixel (each camera ray is jittered within its pixel, as in pbrt-v4), whatever `rfilter` says;
// spectral bins are refused.
//
// Determinism: each camera path draws from the sampler stream of (pixel, iteration), each photon
// from that of its number (as ptracer's, under a seed of its own), each visible point sums its
// photons in the grid's fixed (bucket, photon number) order, so the image is bit-identical for any
// thread count. Cancellation (the service's time budget raises it too) is checked before each tile
// of the camera pass, each block of photons, each slice of the gather and each iteration; a
// cancelled render returns the iterations that finished. Deposits and colours that are NaN or
// infinite are dropped and counted in RenderStats::invalid_samples.
//
// Memory: the pixels' state (sppm_pixel.h) plus one round's photon grid, whose records Russian
// roulette and max_depth bound; a configuration whose estimate exceeds kMaxBytes is refused
// before rendering, naming the film size and the depths.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "render/integrators/depth_parameters.h"
#include "render/integrators/light_paths.h"
#include "render/integrators/particle_blocks.h"
#include "render/integrators/photon_grid.h"
#include "render/integrators/sppm_camera_pass.h"
#include "render/integrators/sppm_photon_pass.h"
#include "spectra/color/cie.h"
#include "spectra/render/integrator.h"
#include "spectra/render/render_scene.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/scene/scene_error.h"

namespace spectra {

namespace {

constexpr uint64_t kPhotonsPerRound = 1u << 17;
constexpr uint64_t kPhotonsPerBlock = 1024;
constexpr int kTileSide = 16;
constexpr uint64_t kMaxBytes = uint64_t(4) << 30;

uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// The wavelength number of iteration i: the base-3 radical inverse (as pbrt-v4's pass
// wavelengths), rotated by the seed so that seeds give independent renders.
float pass_wavelength_u(uint64_t iteration, uint64_t seed) {
  double inv = 0, f = 1.0 / 3.0;
  for (uint64_t n = iteration; n > 0; n /= 3, f /= 3) inv += double(n % 3) * f;
  const double u = inv + double(splitmix64(seed) >> 11) * 0x1p-53;
  return std::min(float(u - std::floor(u)), 1.0f - 0x1p-24f);
}

// How far apart the camera rays of neighbouring pixels at the film's centre (through the
// lens's centre) are at distance t: angle·t + offset, the angle between them in radians and the
// distance between their origins (an orthographic camera's rays are parallel).
struct PixelFootprint {
  float angle = 0, offset = 0;
  float at(float t) const { return angle * t + offset; }
};
PixelFootprint pixel_footprint(const RenderScene& scene) {
  const Camera& camera = *scene.camera;
  const float w = float(scene.film.width), h = float(scene.film.height);
  const Ray r0 = camera.generate_ray(Vec2(0.5f * w, 0.5f * h), Vec2(0.5f, 0.5f));
  const Ray r1 = camera.generate_ray(Vec2(0.5f * w + 1, 0.5f * h), Vec2(0.5f, 0.5f));
  return {std::acos(std::clamp(dot(normalize(r0.d), normalize(r1.d)), -1.0f, 1.0f)), norm(r1.o - r0.o)};
}

// The derived initial radius: two pixel footprints at the visible point's distance along its
// camera path, a few pixels wide in any scene's units (pbrt-v4 asks for a radius in scene units,
// which no default fits every scene). A pixel keeps the radius of its first visible point.
float derived_radius(const PixelFootprint& pixel, const VisiblePoint& vp) {
  const float r = 2.0f * pixel.at(vp.distance);
  return r > 0 && std::isfinite(r) ? r : 1e-4f * (1.0f + norm(vp.si.p));
}

// Records a photon path leaves, at most, for the memory estimate: Russian roulette (survival at
// most 0.95 from rr_depth) keeps the mean below rr_depth + 20.
uint64_t records_per_photon_bound(const SppmParameters& p) {
  const uint64_t rr = uint64_t(p.rr_depth) + 20;
  return p.max_depth < 0 ? rr : std::max<uint64_t>(1, std::min<uint64_t>(uint64_t(p.max_depth), rr));
}

// Gathers the round's photons near the pixel's visible point into its Φ and M.
void gather(const PhotonGrid& grid, const SppmParameters& params, const SampledWavelengths& pass,
            const cie::XyzFromSamples& all, const cie::XyzFromSamples& hero_only, SppmPixel& px) {
  const VisiblePoint& vp = px.vp;
  if (!vp.bsdf) return;
  const int64_t max_depth = params.max_depth < 0 ? std::numeric_limits<int64_t>::max() : params.max_depth;
  grid.for_each_within(vp.si.p, px.radius, [&](const PhotonRecord& photon) {
    if (int64_t(vp.depth) + int64_t(photon.segments) > max_depth) return;
    ++px.m;
    const float cos_geo = std::fabs(dot(photon.wi, vp.si.n_geo));
    if (!(cos_geo > 0)) return;
    SampledWavelengths w = pass;
    const SampledSpectrum f = vp.bsdf->eval(vp.si, vp.wi, vp.si.shading.to_local(photon.wi), w);
    const SampledSpectrum value = vp.beta * f * photon.beta * (1.0f / cos_geo);
    if (value.is_finite() && value.is_black()) return;
    const bool hero = vp.terminated || photon.terminated || w.secondary_terminated();
    const Vec3 xyz = (hero ? hero_only : all).xyz(value);
    if (is_finite(xyz))
      add_to(px.phi, xyz);
    else
      ++px.invalid;
  });
}

// Hachisuka & Jensen's update of N, r and τ from this iteration's M and Φ; L_d joins the sum.
void finish_iteration(SppmPixel& px, float alpha) {
  if (px.m > 0) {
    const double n_new = px.n + alpha * double(px.m);
    const double r_new = double(px.radius) * std::sqrt(n_new / (px.n + double(px.m)));
    const double scale = (r_new * r_new) / (double(px.radius) * double(px.radius));
    for (int c = 0; c < 3; ++c) px.tau[c] = (px.tau[c] + px.phi[c]) * scale;
    px.n = n_new;
    px.radius = float(r_new);
  }
  for (int c = 0; c < 3; ++c) px.ld[c] += px.ld_pass[c];
  px.ld_pass = px.phi = Xyz{};
  px.m = 0;
  px.vp.bsdf = nullptr;
}

// Reports progress in units of camera tiles and photon blocks, scaled into int.
class Progress {
 public:
  Progress(const ProgressCallback& callback, uint64_t total)
      : callback_(callback), scale_(total / uint64_t(std::numeric_limits<int>::max()) + 1), total_(total) {}
  void step() {
    const uint64_t done = ++done_;
    if (callback_) callback_(int(done / scale_), int(total_ / scale_));
  }
  int done() const { return int(done_ / scale_); }
  int total() const { return int(total_ / scale_); }

 private:
  const ProgressCallback& callback_;
  uint64_t scale_, total_;
  std::atomic<uint64_t> done_{0};
};

class SppmIntegrator final : public Integrator {
 public:
  explicit SppmIntegrator(const SppmParameters& p) : params_(p) {}

  SampledSpectrum Li(const RenderScene&, const Ray&, SampledWavelengths&, Sampler&, PathStats&) const override {
    throw std::logic_error("sppm renders whole iterations of camera and photon passes, not radiance along one ray");
  }

  std::string to_string() const override {
    return "sppm(photons_per_iteration=" + std::to_string(params_.photons_per_iteration) +
           ", iterations=" + std::to_string(params_.iterations) + ", initial_radius=" +
           std::to_string(params_.initial_radius) + ", max_depth=" + std::to_string(params_.max_depth) +
           ", rr_depth=" + std::to_string(params_.rr_depth) + ", alpha=" + std::to_string(params_.alpha) + ")";
  }

  bool render_image(const RenderScene& scene, const RenderSettings& settings, const ProgressCallback& progress,
                    const CancelToken* cancel, RenderResult& out) const override;

  // Each iteration traces a camera path per pixel and photons_per_iteration photon paths: an
  // explicit `iterations` or photon count is work that `--spp` does not set.
  uint64_t work_in_spp(uint64_t spp, uint64_t pixels) const override {
    const uint64_t iterations = params_.iterations < 0 ? spp : uint64_t(params_.iterations);
    const uint64_t photons = params_.photons_per_iteration < 0 ? pixels : uint64_t(params_.photons_per_iteration);
    const uint64_t per_pixel = 1 + (photons + std::max<uint64_t>(pixels, 1) - 1) / std::max<uint64_t>(pixels, 1);
    return iterations > UINT64_MAX / per_pixel ? UINT64_MAX : iterations * per_pixel;
  }

 private:
  void check_renderable(const RenderScene& scene, uint64_t pixels, uint64_t photons_per_iteration) const;

  SppmParameters params_;
};

void SppmIntegrator::check_renderable(const RenderScene& scene, uint64_t pixels, uint64_t per_iteration) const {
  if (!scene.camera) throw std::invalid_argument("render: scene has no camera");
  for (const auto& e : scene.emitters())
    if (!e->emits_particles())
      throw SceneError("the sppm integrator needs emitters that emit particles, and " + e->to_string() +
                       " cannot; render this scene with `path`");
  if (scene.film.spectral_bins > 0)
    throw SceneError("the sppm integrator writes no spectral bins (the film asks for " +
                     std::to_string(scene.film.spectral_bins) + "); render them with `path` or `ptracer`");
  const uint64_t round = std::min(per_iteration, kPhotonsPerRound);
  const uint64_t records = round * records_per_photon_bound(params_);
  const uint64_t pixel_bytes = pixels * sizeof(SppmPixel), grid_bytes = PhotonGrid::bytes_for(size_t(records));
  if (pixel_bytes + grid_bytes > kMaxBytes)
    throw SceneError("the sppm integrator would need about " + std::to_string(pixel_bytes >> 20) + " MiB for the " +
                     std::to_string(scene.film.width) + "x" + std::to_string(scene.film.height) +
                     " film's visible points and " + std::to_string(grid_bytes >> 20) +
                     " MiB for a photon grid of " + std::to_string(round) + " photons' records (max_depth and "
                     "rr_depth bound their number), more than its limit of " +
                     std::to_string(kMaxBytes >> 20) + " MiB; render fewer pixels or lower max_depth or rr_depth");
}

// One render: the pixels' state, the samplers and the counters, and the steps of an iteration.
class SppmRun {
 public:
  SppmRun(const RenderScene& scene, const SppmParameters& params, const ProgressCallback& progress,
          const CancelToken* cancel, uint64_t iterations, uint64_t per_iteration,
          const SamplerSettings& sampler_settings);
  // Runs the iterations (on the caller's task arena) until done or cancelled.
  void run();
  RenderResult result() const;

 private:
  bool cancelled() const { return cancel_ && cancel_->cancelled(); }
  void add_stats(const PathStats& ps) {
    rays_ += ps.rays;
    terminated_ += ps.secondary_terminated;
  }
  void camera_pass(uint64_t iteration, const SampledWavelengths& pass);
  // The largest radius of a pixel with a visible point, deriving those that start now; 0: none.
  float prepare_radii();
  void photon_round(uint64_t iteration, uint64_t first, uint64_t last, float cell_side, const SampledWavelengths& pass);
  std::vector<PhotonRecord> trace_photons(uint64_t iteration, uint64_t first, uint64_t last,
                                          const SampledWavelengths& pass);
  void finish();

  static uint64_t blocks_of(uint64_t photons) { return (photons + kPhotonsPerBlock - 1) / kPhotonsPerBlock; }

  const RenderScene& scene_;
  const SppmParameters& params_;
  const CancelToken* cancel_;
  const int width_, height_, tiles_x_;
  const uint64_t iterations_, per_iteration_, tiles_;
  const uint64_t seed_;
  const std::unique_ptr<Sampler> camera_prototype_, photon_prototype_;
  const BoundingSphere sphere_;
  const PixelFootprint footprint_;
  std::vector<SppmPixel> pixels_;
  Progress report_;
  std::atomic<uint64_t> rays_{0}, terminated_{0};
  uint64_t iterations_done_ = 0;
  int64_t invalid_ = 0;
  double seconds_ = 0;
};

SamplerSettings photon_sampler_settings(SamplerSettings s) {
  s.seed = splitmix64(s.seed ^ 0x5350504d);  // "SPPM": streams apart from the camera's
  return s;
}

uint64_t progress_units(uint64_t iterations, uint64_t tiles, uint64_t per_iteration) {
  uint64_t blocks = 0;
  for (uint64_t first = 0; first < per_iteration; first += kPhotonsPerRound)
    blocks += (std::min(kPhotonsPerRound, per_iteration - first) + kPhotonsPerBlock - 1) / kPhotonsPerBlock;
  return iterations * (tiles + blocks);
}

SppmRun::SppmRun(const RenderScene& scene, const SppmParameters& params, const ProgressCallback& progress,
                 const CancelToken* cancel, uint64_t iterations, uint64_t per_iteration,
                 const SamplerSettings& sampler_settings)
    : scene_(scene), params_(params), cancel_(cancel), width_(scene.film.width), height_(scene.film.height),
      tiles_x_((width_ + kTileSide - 1) / kTileSide), iterations_(iterations), per_iteration_(per_iteration),
      tiles_(uint64_t(tiles_x_) * uint64_t((height_ + kTileSide - 1) / kTileSide)), seed_(sampler_settings.seed),
      camera_prototype_(make_sampler(sampler_settings)),
      photon_prototype_(make_sampler(photon_sampler_settings(sampler_settings))), sphere_(bounding_sphere(scene)),
      footprint_(pixel_footprint(scene)), pixels_(uint64_t(width_) * uint64_t(height_)),
      report_(progress, progress_units(iterations, tiles_, per_iteration)) {
  for (SppmPixel& px : pixels_) px.radius = params.initial_radius;
}

void SppmRun::camera_pass(uint64_t iteration, const SampledWavelengths& pass) {
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, tiles_, 1), [&](const tbb::blocked_range<uint64_t>& r) {
    const std::unique_ptr<Sampler> sampler = camera_prototype_->clone();
    for (uint64_t t = r.begin(); t != r.end(); ++t) {
      if (cancelled()) return;
      const int x0 = int(t % uint64_t(tiles_x_)) * kTileSide, y0 = int(t / uint64_t(tiles_x_)) * kTileSide;
      PathStats ps;
      for (int y = y0; y < std::min(y0 + kTileSide, height_); ++y)
        for (int x = x0; x < std::min(x0 + kTileSide, width_); ++x) {
          sampler->start_pixel_sample(x, y, uint32_t(iteration));
          const Vec2 jitter = sampler->get_2d();
          trace_camera_path(scene_, params_, Vec2(float(x) + jitter.x, float(y) + jitter.y), pass, *sampler,
                            pixels_[size_t(y) * size_t(width_) + size_t(x)], ps);
        }
      add_stats(ps);
      report_.step();
    }
  });
}

float SppmRun::prepare_radii() {
  float max_radius = 0;
  for (SppmPixel& px : pixels_) {
    if (!px.vp.bsdf) continue;
    if (px.radius == 0) px.radius = derived_radius(footprint_, px.vp);
    max_radius = std::max(max_radius, px.radius);
  }
  return max_radius;
}

// Photons [first, last) of the iteration, traced in blocks, their records in block order.
std::vector<PhotonRecord> SppmRun::trace_photons(uint64_t iteration, uint64_t first, uint64_t last,
                                                 const SampledWavelengths& pass) {
  const uint64_t blocks = blocks_of(last - first);
  std::vector<std::vector<PhotonRecord>> lists(blocks);
  std::vector<int64_t> block_invalid(blocks, 0);
  tbb::parallel_for(tbb::blocked_range<uint64_t>(0, blocks, 1), [&](const tbb::blocked_range<uint64_t>& r) {
    const std::unique_ptr<Sampler> sampler = photon_prototype_->clone();
    for (uint64_t b = r.begin(); b != r.end(); ++b) {
      if (cancelled()) return;
      PathStats ps;
      const uint64_t begin = first + b * kPhotonsPerBlock, end = std::min(last, begin + kPhotonsPerBlock);
      for (uint64_t j = begin; j < end; ++j) {
        const ParticleSamplerKey key = particle_sampler_key(iteration * per_iteration_ + j, width_, height_);
        sampler->start_pixel_sample(key.px, key.py, key.sample_index);
        trace_photon(scene_, sphere_, params_, pass, *sampler, lists[b], block_invalid[b], ps);
      }
      add_stats(ps);
      report_.step();
    }
  });
  size_t count = 0;
  for (const auto& l : lists) count += l.size();
  std::vector<PhotonRecord> records;
  records.reserve(count);
  for (uint64_t b = 0; b < blocks; ++b) {
    records.insert(records.end(), lists[b].begin(), lists[b].end());
    std::vector<PhotonRecord>().swap(lists[b]);
    invalid_ += block_invalid[b];
  }
  return records;
}

void SppmRun::photon_round(uint64_t iteration, uint64_t first, uint64_t last, float cell_side,
                           const SampledWavelengths& pass) {
  std::vector<PhotonRecord> records = trace_photons(iteration, first, last, pass);
  if (cancelled()) return;
  PhotonGrid grid;
  grid.build(std::move(records), cell_side);
  SampledWavelengths hero = pass;
  hero.terminate_secondary();
  const cie::XyzFromSamples all(pass), hero_only(hero);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, pixels_.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
    if (cancelled()) return;
    for (size_t i = r.begin(); i != r.end(); ++i) gather(grid, params_, pass, all, hero_only, pixels_[i]);
  });
}

void SppmRun::finish() {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, pixels_.size(), 1024), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) finish_iteration(pixels_[i], params_.alpha);
  });
  for (SppmPixel& px : pixels_) {
    invalid_ += px.invalid;
    px.invalid = 0;
  }
  ++iterations_done_;
}

void SppmRun::run() {
  const auto start = std::chrono::steady_clock::now();
  for (uint64_t iteration = 0; iteration < iterations_ && !cancelled(); ++iteration) {
    const SampledWavelengths pass = SampledWavelengths::sample(pass_wavelength_u(iteration, seed_));
    camera_pass(iteration, pass);
    const float max_radius = prepare_radii();
    for (uint64_t first = 0; first < per_iteration_ && !cancelled(); first += kPhotonsPerRound) {
      const uint64_t last = std::min(per_iteration_, first + kPhotonsPerRound);
      if (max_radius > 0) {
        photon_round(iteration, first, last, max_radius, pass);
      } else {  // nothing gathers: the photons only count towards N_e
        for (uint64_t b = 0; b < blocks_of(last - first); ++b) report_.step();
      }
    }
    if (cancelled()) break;  // the unfinished iteration is dropped whole
    finish();
  }
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

RenderResult SppmRun::result() const {
  RenderResult out;
  out.image.width = width_;
  out.image.height = height_;
  out.image.pixels.assign(pixels_.size() * 3, 0.0f);
  if (iterations_done_ > 0) {
    const double emitted = double(iterations_done_) * double(per_iteration_);
    for (size_t i = 0; i < pixels_.size(); ++i) {
      const SppmPixel& px = pixels_[i];
      const double area = M_PI * double(px.radius) * double(px.radius);
      Vec3 xyz;
      for (int c = 0; c < 3; ++c)
        xyz[c] = float(px.ld[c] / double(iterations_done_) + (area > 0 ? px.tau[c] / (emitted * area) : 0.0));
      out.image.set(int(i % size_t(width_)), int(i / size_t(width_)), cie::xyz_to_linear_srgb(xyz));
    }
  }
  out.stats.seconds = seconds_;
  out.stats.samples = iterations_done_ * pixels_.size();
  out.stats.rays = rays_;
  out.stats.secondary_terminated = terminated_;
  out.stats.invalid_samples = invalid_;
  out.stats.tiles_done = report_.done();
  out.stats.tiles_total = report_.total();
  out.stats.cancelled = cancelled() && iterations_done_ < iterations_;
  return out;
}

bool SppmIntegrator::render_image(const RenderScene& scene, const RenderSettings& settings,
                                  const ProgressCallback& progress, const CancelToken* cancel,
                                  RenderResult& out) const {
  SamplerSettings sampler_settings = scene.sampler;
  if (settings.spp) sampler_settings.sample_count = settings.spp;
  if (settings.seed) sampler_settings.seed = *settings.seed;
  const uint64_t pixels = uint64_t(scene.film.width) * uint64_t(scene.film.height);
  const uint64_t iterations = params_.iterations > 0 ? uint64_t(params_.iterations) : sampler_settings.sample_count;
  const uint64_t per_iteration = params_.photons_per_iteration > 0 ? uint64_t(params_.photons_per_iteration) : pixels;
  check_renderable(scene, pixels, per_iteration);
  SppmRun sppm(scene, params_, progress, cancel, iterations, per_iteration, sampler_settings);
  if (settings.threads > 0) {
    tbb::task_arena arena(settings.threads);
    arena.execute([&] { sppm.run(); });
  } else {
    sppm.run();
  }
  out = sppm.result();
  return true;
}

// Reads a float parameter that must be finite.
float finite_float(const SceneNode& node, const std::string& name, double fallback) {
  const double v = node.get_float(name, fallback);
  if (!std::isfinite(v)) node.fail(name, "must be finite, got " + std::to_string(v));
  return float(v);
}

// Reads a count that is −1 (its default meaning) or in [1, 2^31 − 1].
int64_t count_or_default(const SceneNode& node, const std::string& name, const std::string& minus_one) {
  const int64_t v = node.get_int(name, -1);
  constexpr int64_t kMax = std::numeric_limits<int>::max();
  if (v == -1) return v;
  if (v < 1 || v > kMax)
    node.fail(name, "must be -1 (" + minus_one + ") or lie in [1, " + std::to_string(kMax) + "], got " +
                        std::to_string(v));
  return v;
}

}  // namespace

std::unique_ptr<Integrator> make_sppm_integrator(int64_t photons_per_iteration, int64_t iterations,
                                                 float initial_radius, int max_depth, int rr_depth, float alpha) {
  return std::make_unique<SppmIntegrator>(
      SppmParameters{photons_per_iteration, iterations, initial_radius, max_depth, rr_depth, alpha});
}

Plugin<IntegratorFactory> sppm_integrator_plugin() {
  return {"sppm",
          [](const SceneNode& node) {
            const int64_t photons = count_or_default(node, "photons_per_iteration", "one per pixel");
            const int64_t iterations = count_or_default(node, "iterations", "the sampler's sample_count");
            const float radius = finite_float(node, "initial_radius", 0.0);
            if (radius < 0)
              node.fail("initial_radius", "must be >= 0 (0: derived from the scene), got " + std::to_string(radius));
            const float alpha = finite_float(node, "alpha", 2.0 / 3.0);
            if (!(alpha > 0 && alpha <= 1))
              node.fail("alpha", "must lie in (0, 1], got " + std::to_string(alpha));
            const DepthParameters depth = read_depth_parameters(node);
            return make_sppm_integrator(photons, iterations, radius, depth.max_depth, depth.rr_depth, alpha);
          },
          "Stochastic progressive photon mapping (Hachisuka & Jensen 2009, as pbrt-v4's sppm): caustics seen "
          "through glass or in mirrors.",
          {{"photons_per_iteration", "integer", "-1", "photons traced per iteration; -1: one per pixel"},
           {"iterations", "integer", "-1",
            "camera and photon passes; -1: the sampler's sample_count (which --spp sets)"},
           {"initial_radius", "float", "0",
            "gather radius every pixel starts with, scene units; 0: two pixel footprints at the distance of the "
            "pixel's first visible point along its camera path"},
           {"max_depth", "integer", "-1", "longest path in segments, light to camera; -1: no limit"},
           {"rr_depth", "integer", "5", "path length from which Russian roulette may end camera paths and photons"},
           {"alpha", "float", "2/3", "fraction of each iteration's photons kept as the radius shrinks, in (0, 1]"}}};
}

}  // namespace spectra
