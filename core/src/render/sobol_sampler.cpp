// Owen-scrambled, shuffled and padded Sobol sampler, after B. Burley 2020, "Practical
// Hash-based Owen Scrambling", Journal of Computer Graphics Techniques 9(4), 1-20.
//
// Every get_2d() call draws from the first two Sobol dimensions (the van der Corput sequence
// and its Sobol partner, whose generator matrix is Pascal's triangle mod 2), which together form
// a (0,2)-sequence in base 2. Every get_1d() call draws from the van der Corput sequence alone.
// Higher dimensions are not taken from higher Sobol dimensions; instead each call ("dimension")
// gets its own randomisation, seeded by a hash of (seed, pixel, dimension):
//   1. the sample index is shuffled by a nested uniform (Owen) scramble of its bits, which
//      maps every aligned block of 2^k indices onto another aligned block of 2^k indices, so
//      the shuffled sequence is still a (0,2)-sequence (Burley section 4), and the shuffles of
//      different dimensions decorrelate them ("padding", Burley section 5);
//   2. each coordinate is Owen-scrambled (Owen 1995, "Randomly permuted (t,m,s)-nets and
//      (t,s)-sequences"), which keeps the net property and randomises the points (Burley
//      section 3).
// Both scrambles use Burley's construction: reverse the bits, apply the Laine-Karras
// permutation (Laine & Karras 2011, "Stratified Sampling for Stochastic Transparency"; the
// constants are those printed in Burley's paper), and reverse back. In the reversed domain that
// permutation changes each bit by a function of the less significant bits only, which after the
// reversal is exactly Owen's rule: digit k is flipped according to the digits before it.
//
// Any sample count works: a count that is not a power of two uses the first sample_count points,
// and every aligned power-of-two prefix of them stays stratified.
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

#include "scene/hash.h"
#include "spectra/render/sampler.h"
#include "spectra/scene/scene_error.h"

namespace spectra {

namespace {

uint32_t reverse_bits(uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

// Burley 2020, listing 2. Adding the seed only carries upwards, and x ^= x * even only mixes
// lower bits into higher ones, so output bit i is input bit i xor a function of bits < i.
uint32_t laine_karras_permutation(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

// Owen scramble of a 32-bit fixed-point value (most significant bit first).
uint32_t nested_uniform_scramble(uint32_t x, uint32_t seed) {
  return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

// Second Sobol dimension (primitive polynomial x + 1, direction numbers m_k = 1): the column
// for index bit k is the previous one xor itself shifted right by one, i.e. row k of Pascal's
// triangle mod 2 read from the top bit down.
uint32_t sobol_dimension_1(uint32_t index) {
  uint32_t x = 0;
  for (uint32_t v = 1u << 31; index != 0; index >>= 1, v ^= v >> 1)
    if (index & 1u) x ^= v;
  return x;
}

// The top 24 bits scaled by 2^-24: exact in a float, at most 1 - 2^-24, never 1.
float to_unit_float(uint32_t x) { return float(x >> 8) * 0x1p-24f; }

class SobolSampler final : public Sampler {
 public:
  SobolSampler(uint32_t sample_count, uint64_t seed) : Sampler(sample_count, seed) {}

  void start_pixel_sample(int px, int py, uint32_t sample_index) override {
    const uint64_t pixel = uint64_t(uint32_t(px)) | (uint64_t(uint32_t(py)) << 32);
    pixel_hash_ = mix64(mix64(seed_ + kGolden) ^ (pixel + 2 * kGolden));
    sample_index_ = sample_index;
    dimension_ = 0;
  }

  float get_1d() override {
    const uint64_t h = dimension_hash();
    dimension_ += 1;
    const uint32_t index = nested_uniform_scramble(sample_index_, uint32_t(h));
    // The van der Corput radical inverse is the bit reversal of the index.
    return to_unit_float(nested_uniform_scramble(reverse_bits(index), uint32_t(h >> 32)));
  }

  Vec2 get_2d() override {
    const uint64_t h = dimension_hash();
    const uint32_t seed_y = uint32_t(mix64(h));
    dimension_ += 2;
    const uint32_t index = nested_uniform_scramble(sample_index_, uint32_t(h));
    const uint32_t x = nested_uniform_scramble(reverse_bits(index), uint32_t(h >> 32));
    const uint32_t y = nested_uniform_scramble(sobol_dimension_1(index), seed_y);
    return {to_unit_float(x), to_unit_float(y)};
  }

  std::unique_ptr<Sampler> clone() const override { return std::make_unique<SobolSampler>(*this); }

  std::string to_string() const override {
    std::ostringstream s;
    s << "SobolSampler[sample_count=" << sample_count_ << ", seed=" << seed_
      << ", scramble=owen (Burley 2020)]";
    return s.str();
  }

 private:
  // Independent of the sample index, so all samples of a pixel share one scramble per
  // dimension: that is what makes the pixel's samples a single scrambled net.
  uint64_t dimension_hash() const {
    return mix64(pixel_hash_ ^ (uint64_t(dimension_) * kGolden + kGolden));
  }

  uint64_t pixel_hash_ = 0;
  uint32_t sample_index_ = 0;
  uint32_t dimension_ = 0;
};

}  // namespace

std::unique_ptr<Sampler> make_sobol_sampler(uint32_t sample_count, uint64_t seed) {
  if (sample_count == 0)
    throw SceneError("sampler 'sobol': 'sample_count' must be at least 1, got 0");
  return std::make_unique<SobolSampler>(sample_count, seed);
}

}  // namespace spectra
