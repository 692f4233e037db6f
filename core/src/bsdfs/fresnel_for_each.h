#pragma once
// The coating terms (fresnel_term.h) of the points of a one-pass sweep at one vertex, each point
// with its own term and inputs, evaluated together where they ask the same thing: the BSDFs'
// batch calls (Bsdf::sample_for_each and its kin) go through here. Private to core/src/bsdfs.
#include <algorithm>

#include "spectra/optics/fresnel_term.h"

namespace spectra {

// One point's FresnelTerm::eval call.
struct FresnelQuery {
  const FresnelTerm* term = nullptr;
  float cos_theta_i = 0;
  SampledSpectrum n_substrate, k_substrate;
  SampledWavelengths w;
};

// out[k] = queries[k].term->eval(...), exactly. The queries that ask the first one's angle,
// substrate and wavelengths go to the first term's eval_for_each together (one thin-film setup
// for all their thicknesses); the others make their own calls.
void eval_fresnel_for_each(const FresnelQuery* queries, int n, const SurfaceInteraction& si, FresnelRT* out);

// The points [0, n), a chunk at a time so that nothing is allocated: query(k, q) fills point k's
// query and returns true, or returns false when the point asks none (another class of BSDF, or
// no coating at this direction); then, in the order of k, finish(k, f) gets the point's R and T
// (null when it asked none).
template <class Query, class Finish>
void for_each_fresnel(int n, const SurfaceInteraction& si, Query&& query, Finish&& finish) {
  constexpr int kChunk = 32;
  FresnelQuery queries[kChunk];
  FresnelRT rt[kChunk];
  int index[kChunk];
  for (int start = 0; start < n; start += kChunk) {
    const int end = std::min(n, start + kChunk);
    int m = 0;
    for (int k = start; k < end; ++k)
      if (query(k, queries[m])) index[m++] = k;
    eval_fresnel_for_each(queries, m, si, rt);
    for (int k = start, j = 0; k < end; ++k) finish(k, j < m && index[j] == k ? &rt[j++] : nullptr);
  }
}

}  // namespace spectra
