#pragma once
// Samplers give the uniform random numbers of one (pixel, sample index) path. Each is a pure
// function of (pixel, sample index, seed, dimension), so any tile can be rendered by any thread
// in any order and the image stays bit-identical.
#include <cstdint>
#include <memory>
#include <string>

#include "spectra/math/vector.h"

namespace spectra {

class Sampler {
 public:
  virtual ~Sampler() = default;
  // Starts the stream of numbers for one sample of one pixel (dimension 0).
  virtual void start_pixel_sample(int px, int py, uint32_t sample_index) = 0;
  virtual float get_1d() = 0;  // in [0, 1)
  virtual Vec2 get_2d() = 0;   // both in [0, 1)
  virtual std::unique_ptr<Sampler> clone() const = 0;
  virtual std::string to_string() const = 0;
  uint32_t sample_count() const { return sample_count_; }
  uint64_t seed() const { return seed_; }

 protected:
  Sampler(uint32_t sample_count, uint64_t seed) : sample_count_(sample_count), seed_(seed) {}
  uint32_t sample_count_;
  uint64_t seed_;
};

// Uniform hashed random numbers (PCG32 seeded from the pixel, sample index and seed).
std::unique_ptr<Sampler> make_independent_sampler(uint32_t sample_count, uint64_t seed);
// Owen-scrambled Sobol points (Burley 2020, "Practical Hash-based Owen Scrambling"), with the
// sample index shuffled per pixel and each dimension scrambled independently.
std::unique_ptr<Sampler> make_sobol_sampler(uint32_t sample_count, uint64_t seed);

}  // namespace spectra
