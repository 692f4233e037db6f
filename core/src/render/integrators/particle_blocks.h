#pragma once
// The work loop of an integrator whose paths start at the lights: light paths numbered 0..N−1
// are traced in blocks of fixed size on TBB worker threads, each block collecting its splats in
// its own list, and the lists are added to the film in block order. A path's numbers come from
// its number alone (particle_sampler_key), so the image is bit-identical for any thread count.
// Progress is reported per finished block; cancellation is checked before each block starts.
#include <cstdint>
#include <functional>
#include <vector>

#include "spectra/render/integrator.h"
#include "spectra/render/render.h"
#include "spectra/render/splat_film.h"

namespace spectra {

// Light paths per block: enough to amortise a task, few enough to balance two threads on a
// small image.
constexpr uint64_t kParticlesPerBlock = 1024;

// Traces light paths [first, last), appending their splats (prepared with the film's prepare()).
using ParticleBlock = std::function<void(uint64_t first, uint64_t last, std::vector<PreparedSplat>& splats, PathStats& stats)>;

struct ParticleRunStats {
  RenderStats render;      // samples: light paths traced; tiles: blocks
  uint64_t particles_done = 0;
};

// Runs `particles` light paths in passes of `per_pass` (0: one pass), on `threads` threads (0:
// all), into `film`.
ParticleRunStats run_particle_blocks(uint64_t particles, uint64_t per_pass, int threads, SplatFilm& film,
                                     const ParticleBlock& trace, const ProgressCallback& progress,
                                     const CancelToken* cancel);

// The sampler key of light path `index` on a width × height film: the pixel and sample index a
// camera sample with the same number would use, so that each (pixel, sample) stream is used once.
struct ParticleSamplerKey {
  int px, py;
  uint32_t sample_index;
};
ParticleSamplerKey particle_sampler_key(uint64_t index, int width, int height);

}  // namespace spectra
