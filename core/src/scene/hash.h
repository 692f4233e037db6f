#pragma once
// Integer hashing for the samplers.
#include <cstdint>

namespace spectra {

// 64-bit finaliser of SplitMix64 (Steele, Lea & Flood 2014, "Fast Splittable Pseudorandom
// Number Generators", OOPSLA; constants from D. Stafford's "Mix13" variant). A bijection with
// full avalanche, so neighbouring pixels, sample indices and dimensions get unrelated values.
inline uint64_t mix64(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

// Golden-ratio increment of SplitMix64: separates the values fed to successive mix64 calls.
constexpr uint64_t kGolden = 0x9e3779b97f4a7c15ULL;

}  // namespace spectra
