#pragma once
// PhotonGrid: the photons of one round of `sppm`'s photon pass in a hashed uniform grid, for the
// visible points to gather from. Cells are cubes of a given side; a cell's integer coordinates
// hash into a table of at least twice as many buckets as photons (the spatial hash of Teschner
// et al. 2003, the one pbrt-v4's SPPMIntegrator keeps its visible points in). The build is
// parallel (TBB) and deterministic: the photons are sorted by (bucket, photon number), so a
// query visits the same photons in the same order for any thread count.
//
// Memory is 8 bytes of key and one PhotonRecord per photon plus 8 bytes per bucket:
// bytes_for(n) bounds it before a caller commits to a round of n photons.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "spectra/color/sampled_spectrum.h"
#include "spectra/math/vector.h"

namespace spectra {

// A photon where it landed on a surface with a smooth lobe.
struct PhotonRecord {
  Vec3 p;                 // world position
  Vec3 wi;                // unit direction back towards where the photon came from
  SampledSpectrum beta;   // flux at the pass's wavelengths (light_paths.h's Particle::beta)
  uint32_t segments = 0;  // from the emitter to here
  bool terminated = false;  // its secondary wavelengths were dropped at a dispersive refraction
};

class PhotonGrid {
 public:
  // Replaces the grid's photons by `photons`, in cells of side `cell_side` (scene units, > 0).
  void build(std::vector<PhotonRecord> photons, float cell_side);

  // Calls visit(photon) for every photon within `radius` (≤ the cell side) of p, each once.
  template <class Visit>
  void for_each_within(Vec3 p, float radius, Visit&& visit) const;

  size_t size() const { return photons_.size(); }
  // Bytes the grid holds for n photons (its peak during a build).
  static size_t bytes_for(size_t n);

 private:
  struct Cell {
    int64_t x, y, z;
  };
  Cell cell_of(Vec3 p) const;
  uint32_t bucket_of(const Cell& c) const;

  float inv_side_ = 1;
  uint32_t bucket_mask_ = 0;
  std::vector<PhotonRecord> photons_;          // in (bucket, photon number) order
  std::vector<uint32_t> begin_, end_;          // per bucket, into photons_
};

template <class Visit>
void PhotonGrid::for_each_within(Vec3 p, float radius, Visit&& visit) const {
  if (photons_.empty()) return;
  const Cell lo = cell_of(p - Vec3(radius, radius, radius)), hi = cell_of(p + Vec3(radius, radius, radius));
  // At most 3 cells per axis; distinct cells may share a bucket, which must be read once.
  uint32_t buckets[27];
  int n = 0;
  for (int64_t z = lo.z; z <= hi.z && z <= lo.z + 2; ++z)
    for (int64_t y = lo.y; y <= hi.y && y <= lo.y + 2; ++y)
      for (int64_t x = lo.x; x <= hi.x && x <= lo.x + 2; ++x) {
        const uint32_t b = bucket_of({x, y, z});
        bool seen = false;
        for (int i = 0; i < n; ++i) seen = seen || buckets[i] == b;
        if (!seen) buckets[n++] = b;
      }
  const float r2 = radius * radius;
  for (int i = 0; i < n; ++i)
    for (uint32_t k = begin_[buckets[i]]; k < end_[buckets[i]]; ++k) {
      const PhotonRecord& photon = photons_[k];
      if (squared_norm(photon.p - p) <= r2) visit(photon);
    }
}

}  // namespace spectra
