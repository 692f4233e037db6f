// Independent sampler: uniform pseudo-random numbers from PCG32 (M. E. O'Neill 2014, "PCG: A
// Family of Simple Fast Space-Efficient Statistically Good Algorithms for Random Number
// Generation", HMC-CS-2014-0905; the 64-bit-state "XSH RR" output function).
//
// Each (pixel, sample index, seed) gets its own generator: its initial state and its stream
// (the LCG increment) come from a strong 64-bit hash of the four values, so the numbers of a
// sample do not depend on which thread renders it or on what it rendered before.
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

#include "scene/hash.h"
#include "spectra/render/sampler.h"
#include "spectra/scene/scene_error.h"

namespace spectra {

namespace {

class Pcg32 {
 public:
  // O'Neill's pcg32_srandom: the stream selects one of 2^63 LCG increments (it must be odd).
  void seed(uint64_t initial_state, uint64_t stream) {
    state_ = 0;
    increment_ = (stream << 1) | 1u;
    next_uint();
    state_ += initial_state;
    next_uint();
  }

  uint32_t next_uint() {
    const uint64_t old = state_;
    // Knuth's MMIX LCG multiplier, the one PCG uses for 64-bit state.
    state_ = old * 6364136223846793005ULL + increment_;
    const uint32_t xorshifted = uint32_t(((old >> 18) ^ old) >> 27);
    const uint32_t rotation = uint32_t(old >> 59);
    return (xorshifted >> rotation) | (xorshifted << ((32u - rotation) & 31u));
  }

  // The top 24 bits scaled by 2^-24: every value is exact in a float and the largest is
  // 1 - 2^-24, so the result is never 1 (a plain u32 * 2^-32 would round up to 1).
  float next_float() { return float(next_uint() >> 8) * 0x1p-24f; }

 private:
  uint64_t state_ = 0;
  uint64_t increment_ = 1;
};

class IndependentSampler final : public Sampler {
 public:
  IndependentSampler(uint32_t sample_count, uint64_t seed) : Sampler(sample_count, seed) {}

  void start_pixel_sample(int px, int py, uint32_t sample_index) override {
    const uint64_t pixel = uint64_t(uint32_t(px)) | (uint64_t(uint32_t(py)) << 32);
    uint64_t h = mix64(seed_ + kGolden);
    h = mix64(h ^ (pixel + 2 * kGolden));
    h = mix64(h ^ (uint64_t(sample_index) + 3 * kGolden));
    rng_.seed(h, mix64(h + kGolden));
  }

  float get_1d() override { return rng_.next_float(); }

  Vec2 get_2d() override {
    // Two statements fix the order of the draws (argument evaluation order is unspecified).
    const float x = rng_.next_float();
    const float y = rng_.next_float();
    return {x, y};
  }

  std::unique_ptr<Sampler> clone() const override {
    return std::make_unique<IndependentSampler>(*this);
  }

  std::string to_string() const override {
    std::ostringstream s;
    s << "IndependentSampler[sample_count=" << sample_count_ << ", seed=" << seed_ << "]";
    return s.str();
  }

 private:
  Pcg32 rng_;
};

}  // namespace

std::unique_ptr<Sampler> make_independent_sampler(uint32_t sample_count, uint64_t seed) {
  if (sample_count == 0)
    throw SceneError("sampler 'independent': 'sample_count' must be at least 1, got 0");
  return std::make_unique<IndependentSampler>(sample_count, seed);
}

}  // namespace spectra
