#include "bsdfs/fresnel_for_each.h"

#include <cstring>

namespace spectra {

namespace {

// Bit for bit, so that a shared evaluation gives each query exactly its own inputs.
bool same_inputs(const FresnelQuery& a, const FresnelQuery& b) {
  return std::memcmp(&a.cos_theta_i, &b.cos_theta_i, sizeof a.cos_theta_i) == 0 &&
         std::memcmp(&a.n_substrate, &b.n_substrate, sizeof a.n_substrate) == 0 &&
         std::memcmp(&a.k_substrate, &b.k_substrate, sizeof a.k_substrate) == 0 &&
         std::memcmp(&a.w, &b.w, sizeof a.w) == 0;
}

}  // namespace

void eval_fresnel_for_each(const FresnelQuery* queries, int n, const SurfaceInteraction& si, FresnelRT* out) {
  constexpr int kChunk = 32;
  const FresnelTerm* terms[kChunk];
  FresnelRT rt[kChunk];
  int index[kChunk];
  int m = 0;
  const FresnelQuery* lead = nullptr;
  const auto flush = [&] {
    lead->term->eval_for_each(terms, m, lead->cos_theta_i, lead->n_substrate, lead->k_substrate, lead->w, si, rt);
    for (int j = 0; j < m; ++j) out[index[j]] = rt[j];
    m = 0;
  };
  for (int k = 0; k < n; ++k) {
    const FresnelQuery& q = queries[k];
    if (!lead) lead = &q;
    if (!same_inputs(q, *lead)) {
      out[k] = q.term->eval(q.cos_theta_i, q.n_substrate, q.k_substrate, q.w, si);
      continue;
    }
    terms[m] = q.term;
    index[m++] = k;
    if (m == kChunk) flush();
  }
  if (m > 0) flush();
}

}  // namespace spectra
