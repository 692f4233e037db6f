#pragma once
// The state `sppm` keeps per pixel across its iterations (Hachisuka & Jensen 2009, §4; pbrt-v4's
// SPPMPixel), and its parameters. Colours are CIE XYZ in double: each iteration's wavelengths are
// turned into XYZ as soon as they are estimated (sppm.cpp explains why that is exact).
#include <array>
#include <cstdint>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/color/sampled_spectrum.h"
#include "spectra/math/ray.h"

namespace spectra {

struct SppmParameters {
  int64_t photons_per_iteration = -1;  // −1: one per pixel
  int64_t iterations = -1;             // −1: the sampler's sample count
  float initial_radius = 0;            // scene units; 0: derived per pixel (sppm.cpp)
  int max_depth = -1;                  // −1: no limit (path length in segments, light to camera)
  int rr_depth = 5;
  float alpha = 2.0f / 3.0f;
};

using Xyz = std::array<double, 3>;
inline void add_to(Xyz& sum, Vec3 xyz) {
  sum[0] += xyz.x;
  sum[1] += xyz.y;
  sum[2] += xyz.z;
}

// Where a camera path of this iteration ended on a surface that gathers photons.
struct VisiblePoint {
  SurfaceInteraction si;
  const Bsdf* bsdf = nullptr;  // null: the pixel has no visible point this iteration
  Vec3 wi;                     // towards the camera, shading frame
  SampledSpectrum beta;        // the camera path's throughput at the pass's wavelengths
  int depth = 0;               // camera segments from the pinhole to here
  float distance = 0;          // length of the camera path from the pinhole to here, scene units
  bool terminated = false;     // the camera path dropped its secondary wavelengths
};

struct SppmPixel {
  VisiblePoint vp;
  Xyz ld_pass{};        // emission and direct light the camera path saw, this iteration
  Xyz ld{};             // the same, summed over the finished iterations
  Xyz phi{};            // flux the visible point gathered this iteration
  Xyz tau{};            // accumulated flux, rescaled to the current radius
  double n = 0;         // accumulated photon count N
  uint64_t m = 0;       // photons gathered this iteration M
  float radius = 0;     // 0 until derived (initial_radius 0): at the first visible point
  int64_t invalid = 0;  // NaN/Inf contributions dropped this iteration
};

}  // namespace spectra
