#pragma once
// FresnelTerm: the hook by which a coating (a thin film, a multilayer stack) replaces the bare
// Fresnel term of a base BSDF (`dielectric`, `conductor`, `roughdielectric`, `roughconductor`).
//
// A base BSDF keeps its own geometry: the directions it reflects and refracts into, its microfacet
// distribution and its lobe structure. Only the power reflectance R(λ) and transmittance T(λ) of
// its interface are asked of the term. Parallel layers do not change the refraction direction:
// n sin θ is conserved through every layer (Snell's law at each parallel interface, Born & Wolf
// §1.6), so the transmitted direction depends only on the exterior and the substrate indices, which
// the base already knows. A coating can absorb (R + T < 1); the rest is absorbed in the layers.
//
// A base BSDF holds a null term for the bare interface and then runs its own inline Fresnel code,
// so a scene without a coating never pays for one ("model only what a scene needs",
// ARCHITECTURE.md). A base that holds a term must not use its own ext_ior: the coating's
// `ambient` index is the exterior medium.
#include <memory>
#include <string>
#include <vector>

#include "spectra/optics/ior.h"
#include "spectra/math/ray.h"
#include "spectra/color/sampled_spectrum.h"
#include "spectra/color/sampled_wavelengths.h"

namespace spectra {

// Unpolarised power reflectance and transmittance at each hero wavelength, in [0, 1] with
// R + T ≤ 1. T is the power that crosses into the substrate (for a conductor: the power absorbed
// by it).
struct FresnelRT {
  SampledSpectrum R, T;
};

class FresnelPoints;

class FresnelTerm {
 public:
  virtual ~FresnelTerm() = default;

  // The exterior medium: the base's refraction direction uses it instead of the base's ext_ior.
  virtual std::shared_ptr<const IorSpectrum> ambient_ior() const = 0;

  // R and T for light arriving at signed cos_theta_i (as fresnel.h: > 0 from the exterior, < 0
  // from inside the substrate, where the stack is seen in reverse order) on a substrate of complex
  // index n_substrate + i k_substrate at each hero wavelength (k = 0 for a dielectric; a substrate
  // with k > 0 is only seen from the exterior). `si` locates the hit, for textured thicknesses.
  virtual FresnelRT eval(float cos_theta_i, const SampledSpectrum& n_substrate,
                         const SampledSpectrum& k_substrate, const SampledWavelengths& w,
                         const SurfaceInteraction& si) const = 0;

  // eval() of each of terms[0], …, terms[n − 1] (this term among them) at the same angle,
  // substrate and wavelengths into out[k], exactly as each term's own call gives it: the terms of
  // the points of a one-pass sweep at one vertex (one_pass_sweep.h). The default makes the n
  // calls; a term whose points share most of the work (a thin film whose points differ only in
  // thickness) overrides it.
  virtual void eval_for_each(const FresnelTerm* const* terms, int n, float cos_theta_i,
                             const SampledSpectrum& n_substrate, const SampledSpectrum& k_substrate,
                             const SampledWavelengths& w, const SurfaceInteraction& si,
                             FresnelRT* out) const {
    for (int k = 0; k < n; ++k) out[k] = terms[k]->eval(cos_theta_i, n_substrate, k_substrate, w, si);
  }

  // The terms of one shape's points, prepared once before a one-pass sweep renders: a
  // FresnelPoints makes eval_for_each's call for terms[0..n) (copied) with exactly its results.
  // The default forwards to it; a term that would otherwise look at every term's object at
  // every vertex reads them here once instead.
  virtual std::unique_ptr<FresnelPoints> prepare_for_each(const FresnelTerm* const* terms, int n) const;

  virtual std::string to_string() const = 0;
};

class FresnelPoints {
 public:
  virtual ~FresnelPoints() = default;
  int count() const { return n_; }
  // FresnelTerm::eval_for_each of the prepared terms, into out[0..count()).
  virtual void eval(float cos_theta_i, const SampledSpectrum& n_substrate, const SampledSpectrum& k_substrate,
                    const SampledWavelengths& w, const SurfaceInteraction& si, FresnelRT* out) const = 0;

 protected:
  explicit FresnelPoints(int n) : n_(n) {}

 private:
  int n_;
};

// The default FresnelPoints: the lead's eval_for_each on the terms.
class ForwardingFresnelPoints final : public FresnelPoints {
 public:
  ForwardingFresnelPoints(const FresnelTerm* const* terms, int n) : FresnelPoints(n), terms_(terms, terms + n) {}
  void eval(float cos_theta_i, const SampledSpectrum& n_substrate, const SampledSpectrum& k_substrate,
            const SampledWavelengths& w, const SurfaceInteraction& si, FresnelRT* out) const override {
    terms_[0]->eval_for_each(terms_.data(), count(), cos_theta_i, n_substrate, k_substrate, w, si, out);
  }

 private:
  std::vector<const FresnelTerm*> terms_;
};

inline std::unique_ptr<FresnelPoints> FresnelTerm::prepare_for_each(const FresnelTerm* const* terms, int n) const {
  return std::make_unique<ForwardingFresnelPoints>(terms, n);
}

// The probability of choosing reflection over transmission, shared by every base so that a
// sample's pdf and the pdf() of the same direction agree. It is a defensive mixture (Hesterberg
// 1995, "Weighted average importance sampling and defensive mixture distributions") of the power
// ratio and an even choice,
//   P_r = ½ · R̄ / (R̄ + T̄) + ¼,
// with R̄, T̄ the means over the wavelengths still carried (pdf > 0). The mean rather than the hero
// wavelength's value: interference makes R vary several-fold across the spectrum, and R(λ)/P_r
// then stays bounded. The mixture rather than the bare ratio: a film reflects little (a soap film
// 2-15 %) but what it reflects carries the colour, usually of a bright sky against a dark
// background. With P_r = R̄ the reflected lobe gets one sample in ten and the image is a
// Bernoulli speckle; with the mixture no lobe gets fewer than a quarter of the samples, and each
// weight R(λ)/P_r, T(λ)/(1 − P_r) is at most 4 (bench/README.md measures the noise). Returns P_r in
// [0, 1] (exactly 0 or 1 when one lobe carries nothing, e.g. under total internal reflection);
// -1 when nothing is reflected or transmitted (the sample fails).
inline float reflect_probability(const FresnelRT& f, const SampledWavelengths& w) {
  float r = 0, t = 0;
  for (int i = 0; i < kNumWavelengths; ++i) {
    if (!(w.pdf(i) > 0)) continue;
    r += f.R[i];
    t += f.T[i];
  }
  if (!(r + t > 0)) return -1.0f;
  if (!(t > 0)) return 1.0f;
  if (!(r > 0)) return 0.0f;
  return 0.5f * r / (r + t) + 0.25f;
}

}  // namespace spectra
