#include "render/integrators/photon_grid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <cmath>
#include <stdexcept>

namespace spectra {

size_t PhotonGrid::bytes_for(size_t n) {
  size_t buckets = 1;
  while (buckets < 2 * n) buckets <<= 1;
  // The records twice (the caller's and the sorted copy), a key each, begin and end per bucket.
  return 2 * n * sizeof(PhotonRecord) + n * sizeof(uint64_t) + 2 * buckets * sizeof(uint32_t);
}

PhotonGrid::Cell PhotonGrid::cell_of(Vec3 p) const {
  return {int64_t(std::floor(double(p.x) * inv_side_)), int64_t(std::floor(double(p.y) * inv_side_)),
          int64_t(std::floor(double(p.z) * inv_side_))};
}

uint32_t PhotonGrid::bucket_of(const Cell& c) const {
  // Teschner et al. 2003's primes, on 64-bit coordinates folded to 32 bits.
  const uint64_t h = uint64_t(c.x) * 73856093u ^ uint64_t(c.y) * 19349663u ^ uint64_t(c.z) * 83492791u;
  return uint32_t(h ^ (h >> 32)) & bucket_mask_;
}

void PhotonGrid::build(std::vector<PhotonRecord> photons, float cell_side) {
  if (!(cell_side > 0) || !std::isfinite(cell_side)) throw std::invalid_argument("PhotonGrid: cell side must be > 0");
  if (photons.size() >= (size_t(1) << 31)) throw std::length_error("PhotonGrid: more than 2^31 photons in one grid");
  const size_t n = photons.size();
  inv_side_ = 1.0f / cell_side;
  size_t buckets = 1;
  while (buckets < 2 * n) buckets <<= 1;
  bucket_mask_ = uint32_t(buckets - 1);

  std::vector<uint64_t> keys(n);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) keys[i] = uint64_t(bucket_of(cell_of(photons[i].p))) << 32 | i;
  });
  // Keys are unique, so the order is the same whatever the sort's schedule.
  tbb::parallel_sort(keys.begin(), keys.end());

  begin_.assign(buckets, 0);
  end_.assign(buckets, 0);
  photons_.resize(n);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 4096), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) {
      const uint32_t b = uint32_t(keys[i] >> 32);
      photons_[i] = photons[uint32_t(keys[i])];
      if (i == 0 || uint32_t(keys[i - 1] >> 32) != b) begin_[b] = uint32_t(i);
      if (i + 1 == n || uint32_t(keys[i + 1] >> 32) != b) end_[b] = uint32_t(i + 1);
    }
  });
}

}  // namespace spectra
