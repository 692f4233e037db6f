#pragma once
// render(): the image of a scene, computed in tiles on TBB worker threads. Each tile draws its
// numbers from the scene's sampler, keyed by (pixel, sample index, seed), so the image is
// bit-identical for any thread count or tile order. Progress is reported per finished tile;
// cancellation is checked before each tile starts.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spectra/scene/cancel_token.h"
#include "spectra/render/image.h"

namespace spectra {

class RenderScene;

struct RenderSettings {
  uint32_t spp = 0;    // 0: the scene sampler's sample_count
  std::optional<uint64_t> seed;  // unset: the scene sampler's seed
  int threads = 0;     // 0: all cores
  // Pixels per tile side. 16 keeps the last tiles' imbalance between threads below 1%.
  int tile_size = 16;
};

struct RenderStats {
  double seconds = 0;               // wall clock of the render loop
  uint64_t samples = 0;             // camera samples taken
  uint64_t rays = 0;                // intersection + shadow rays
  int64_t invalid_samples = 0;      // NaN/Inf samples dropped before the film
  uint64_t secondary_terminated = 0;
  int tiles_done = 0, tiles_total = 0;
  bool cancelled = false;
  double msamples_per_second() const { return seconds > 0 ? samples / seconds * 1e-6 : 0; }
};

struct RenderResult {
  RgbImage image;
  std::vector<float> spectral;  // when the film has spectral bins
  RenderStats stats;
};

// Called from worker threads after each tile, with (tiles done, tiles total). Keep it cheap.
using ProgressCallback = std::function<void(int, int)>;

RenderResult render(const RenderScene& scene, const RenderSettings& settings,
                    const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

}  // namespace spectra
