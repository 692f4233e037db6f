#include "spectra/render/render.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <mutex>
#include <optional>

#include "render/render_tiles.h"
#include "spectra/render/film_tile_group.h"
#include "spectra/render/integrator.h"
#include "spectra/render/render_scene.h"

namespace spectra {

namespace {

struct Tile {
  int x0, y0, x1, y1;
};

std::vector<Tile> make_tiles(int width, int height, int size) {
  std::vector<Tile> tiles;
  for (int y = 0; y < height; y += size)
    for (int x = 0; x < width; x += size)
      tiles.push_back({x, y, std::min(x + size, width), std::min(y + size, height)});
  return tiles;
}

}  // namespace

RenderStats render_tiles(const RenderScene& scene, const RenderSettings& settings, std::deque<Film>& films,
                         Film* shared, const PacketIntegrand& integrand, const ProgressCallback& progress,
                         const CancelToken* cancel) {
  SamplerSettings sampler_settings = scene.sampler;
  if (settings.spp) sampler_settings.sample_count = settings.spp;
  if (settings.seed) sampler_settings.seed = *settings.seed;
  const std::unique_ptr<Sampler> prototype = make_sampler(sampler_settings);
  const uint32_t spp = sampler_settings.sample_count;
  const int tile_size = std::max(4, settings.tile_size);
  const int film_count = int(films.size());
  const std::vector<Tile> tiles = make_tiles(scene.film.width, scene.film.height, tile_size);

  RenderStats stats;
  stats.tiles_total = int(tiles.size());
  std::atomic<int> tiles_done{0};
  std::atomic<uint64_t> rays{0}, terminated{0}, samples{0};
  const auto start = std::chrono::steady_clock::now();

  const bool lens = scene.camera->needs_lens_sample();
  auto render_tile = [&](const Tile& t) {
    std::vector<FilmTile> point_tiles;
    point_tiles.reserve(films.size());
    for (Film& film : films) point_tiles.push_back(film.make_tile(t.x0, t.y0, t.x1, t.y1));
    FilmTileGroup film_tiles(std::move(point_tiles));
    std::optional<FilmTile> shared_tile;
    if (shared) shared_tile.emplace(shared->make_tile(t.x0, t.y0, t.x1, t.y1));
    // The tile's samples go to the integrator kRayPacketSize at a time, in the order (y, x, s),
    // each with its own sampler; the films receive them in that same order whatever the
    // packet size, so the image does not depend on it or on the thread count.
    std::unique_ptr<Sampler> samplers[kRayPacketSize];
    Sampler* lanes[kRayPacketSize];
    for (int i = 0; i < kRayPacketSize; ++i) lanes[i] = (samplers[i] = prototype->clone()).get();
    Vec2 film_pos[kRayPacketSize];
    SampledWavelengths w[kRayPacketSize];
    Ray camera_rays[kRayPacketSize];
    std::vector<SampledSpectrum> L(size_t(kRayPacketSize) * film_count);
    int count = 0;
    PathStats ps;
    const auto flush = [&] {
      bool same[kRayPacketSize] = {};
      integrand(camera_rays, w, lanes, count, L.data(), same, ps);
      for (int i = 0; i < count; ++i) {
        if (same[i] && shared_tile)
          shared_tile->add_sample(film_pos[i], L[size_t(i) * film_count], w[i]);
        else
          film_tiles.add_sample(film_pos[i], &L[size_t(i) * film_count], w[i]);
      }
      count = 0;
    };
    for (int y = t.y0; y < t.y1; ++y) {
      for (int x = t.x0; x < t.x1; ++x) {
        for (uint32_t s = 0; s < spp; ++s) {
          Sampler& sampler = *lanes[count];
          sampler.start_pixel_sample(x, y, s);
          const Vec2 jitter = sampler.get_2d();
          film_pos[count] = Vec2(float(x) + jitter.x, float(y) + jitter.y);
          w[count] = SampledWavelengths::sample(sampler.get_1d());
          // A lens sample only for a lens: a pinhole's streams stay as they were.
          const Vec2 u_lens = lens ? sampler.get_2d() : Vec2(0.5f, 0.5f);
          camera_rays[count] = scene.camera->generate_ray(film_pos[count], u_lens);
          if (++count == kRayPacketSize) flush();
        }
      }
    }
    if (count > 0) flush();
    samples += uint64_t(t.x1 - t.x0) * (t.y1 - t.y0) * spp;
    rays += ps.rays;
    terminated += ps.secondary_terminated;
    std::vector<FilmTile> done_tiles = std::move(film_tiles).release();
    for (int k = 0; k < film_count; ++k) films[k].merge(std::move(done_tiles[k]));
    if (shared_tile) shared->merge(std::move(*shared_tile));
    const int done = ++tiles_done;
    if (progress) progress(done, int(tiles.size()));
  };

  auto run = [&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, tiles.size(), 1),
                      [&](const tbb::blocked_range<size_t>& r) {
                        for (size_t i = r.begin(); i != r.end(); ++i) {
                          if (cancel && cancel->cancelled()) return;
                          render_tile(tiles[i]);
                        }
                      });
  };
  if (settings.threads > 0) {
    tbb::task_arena arena(settings.threads);
    arena.execute(run);
  } else {
    run();
  }

  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.samples = samples;
  stats.rays = rays;
  stats.secondary_terminated = terminated;
  stats.tiles_done = tiles_done;
  stats.cancelled = cancel && cancel->cancelled() && stats.tiles_done < stats.tiles_total;
  return stats;
}

RenderResult develop_result(const Film& film, const RenderStats& stats) {
  RenderResult result;
  result.image = film.develop();
  if (film.settings().spectral_bins > 0) result.spectral = film.develop_spectral();
  result.stats = stats;
  result.stats.invalid_samples = film.invalid_samples();
  return result;
}

RenderResult render(const RenderScene& scene, const RenderSettings& settings,
                    const ProgressCallback& progress, const CancelToken* cancel) {
  if (!scene.camera || !scene.integrator)
    throw std::invalid_argument("render: scene has no camera or integrator");
  const Integrator& integrator = *scene.integrator;
  if (RenderResult particles; integrator.render_image(scene, settings, progress, cancel, particles)) return particles;
  std::deque<Film> films;
  films.emplace_back(scene.film);
  const RenderStats stats = render_tiles(
      scene, settings, films, nullptr,
      [&](const Ray* rays, SampledWavelengths* w, Sampler* const* samplers, int count, SampledSpectrum* L, bool*,
          PathStats& ps) { integrator.Li_packet(scene, rays, w, samplers, count, L, ps); },
      progress, cancel);
  return develop_result(films[0], stats);
}

}  // namespace spectra
