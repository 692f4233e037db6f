#include "render/integrators/particle_blocks.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>

namespace spectra {

namespace {

// Blocks traced before their splats are added to the film: bounds the splat lists' memory (a
// few MB) while giving every thread many blocks.
constexpr uint64_t kBlocksPerRound = 64;

}  // namespace

ParticleSamplerKey particle_sampler_key(uint64_t index, int width, int height) {
  const uint64_t pixels = uint64_t(width) * uint64_t(height);
  const uint64_t pixel = index % pixels;
  return {int(pixel % uint64_t(width)), int(pixel / uint64_t(width)), uint32_t(index / pixels)};
}

ParticleRunStats run_particle_blocks(uint64_t particles, uint64_t per_pass, int threads, SplatFilm& film,
                                     const ParticleBlock& trace, const ProgressCallback& progress,
                                     const CancelToken* cancel) {
  if (per_pass == 0 || per_pass > particles) per_pass = particles;
  // Blocks never straddle passes, so a pass is a whole number of blocks but its last.
  const uint64_t passes = per_pass ? (particles + per_pass - 1) / per_pass : 0;
  uint64_t total_blocks = 0;
  for (uint64_t p = 0; p < passes; ++p) {
    const uint64_t n = std::min(per_pass, particles - p * per_pass);
    total_blocks += (n + kParticlesPerBlock - 1) / kParticlesPerBlock;
  }

  ParticleRunStats out;
  out.render.tiles_total = int(std::min<uint64_t>(total_blocks, uint64_t(std::numeric_limits<int>::max())));
  std::atomic<int> blocks_done{0};
  std::atomic<uint64_t> rays{0}, terminated{0}, traced{0};
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::vector<PreparedSplat>> lists(kBlocksPerRound);
  std::vector<char> done(kBlocksPerRound);

  auto run = [&] {
    for (uint64_t pass = 0; pass < passes; ++pass) {
      const uint64_t pass_first = pass * per_pass, pass_last = std::min(particles, pass_first + per_pass);
      const uint64_t pass_blocks = (pass_last - pass_first + kParticlesPerBlock - 1) / kParticlesPerBlock;
      for (uint64_t round = 0; round < pass_blocks; round += kBlocksPerRound) {
        const uint64_t count = std::min(kBlocksPerRound, pass_blocks - round);
        tbb::parallel_for(tbb::blocked_range<uint64_t>(0, count, 1), [&](const tbb::blocked_range<uint64_t>& r) {
          for (uint64_t b = r.begin(); b != r.end(); ++b) {
            lists[b].clear();
            done[b] = 0;
            if (cancel && cancel->cancelled()) continue;
            const uint64_t first = pass_first + (round + b) * kParticlesPerBlock;
            const uint64_t last = std::min(pass_last, first + kParticlesPerBlock);
            PathStats ps;
            trace(first, last, lists[b], ps);
            rays += ps.rays;
            terminated += ps.secondary_terminated;
            traced += last - first;
            done[b] = 1;
            const int n = ++blocks_done;
            if (progress) progress(n, out.render.tiles_total);
          }
        });
        for (uint64_t b = 0; b < count; ++b)
          if (done[b])
            for (const PreparedSplat& s : lists[b]) film.add(s);
        if (cancel && cancel->cancelled()) return;
      }
    }
  };
  if (threads > 0) {
    tbb::task_arena arena(threads);
    arena.execute(run);
  } else {
    run();
  }

  out.render.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.particles_done = traced;
  out.render.samples = traced;
  out.render.rays = rays;
  out.render.secondary_terminated = terminated;
  out.render.tiles_done = blocks_done;
  out.render.cancelled = cancel && cancel->cancelled() && out.render.tiles_done < out.render.tiles_total;
  return out;
}

}  // namespace spectra
