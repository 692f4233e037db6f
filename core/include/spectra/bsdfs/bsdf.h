#pragma once
// BSDF interface. Directions are in the local shading frame (normal +z), both pointing away
// from the surface: wi towards where the light path came from (the camera side), wo the other.
// `eval` returns f(wi, wo)·|cos θo| (Mitsuba's convention), and a sample's `weight` is
// f·|cos θo| / pdf, so integrators multiply throughput by it directly.
#include <memory>
#include <optional>
#include <string>

#include "spectra/math/ray.h"
#include "spectra/color/sampled_spectrum.h"
#include "spectra/color/sampled_wavelengths.h"

namespace spectra {

class Spectrum;

enum BsdfFlags : unsigned {
  kBsdfDiffuseReflection = 1u << 0,
  kBsdfGlossyReflection = 1u << 1,
  kBsdfDeltaReflection = 1u << 2,
  kBsdfDiffuseTransmission = 1u << 3,
  kBsdfGlossyTransmission = 1u << 4,
  kBsdfDeltaTransmission = 1u << 5,
  kBsdfSmooth = kBsdfDiffuseReflection | kBsdfGlossyReflection | kBsdfDiffuseTransmission |
                kBsdfGlossyTransmission,
  kBsdfDelta = kBsdfDeltaReflection | kBsdfDeltaTransmission,
};

struct BsdfSample {
  Vec3 wo;
  SampledSpectrum weight;  // f·|cos θo| / pdf
  float pdf = 0;           // solid angle; for delta lobes the discrete probability
  unsigned lobe = 0;       // the BsdfFlags bit that was sampled
  float eta = 1;           // relative index of refraction crossed (1 for reflection)
};

// What the path integrator needs at one vertex: the BSDF towards a light sample, and a sampled
// continuation.
struct BsdfVertex {
  SampledSpectrum f_light;  // f·|cos θo| towards the light sample (0 when none)
  float pdf_light = 0;      // pdf of sampling that direction
  std::optional<BsdfSample> sample;
};

// The two delta lobes of a delta-only BSDF, each as sample() returns it when its lobe number
// picks it: u = 0 picks reflection whenever it has any probability, u just below 1 (the largest
// float below 1) transmission. Each slot holds what that call returns (which may be the other
// lobe, or none) and the wavelengths as that call leaves them.
struct DeltaLobes {
  static constexpr float kReflectionU = 0.0f, kTransmissionU = 1.0f - 0x1p-24f;
  std::optional<BsdfSample> reflection, transmission;
  SampledWavelengths reflection_w, transmission_w;
};

class BsdfPoints;

class Bsdf {
 public:
  virtual ~Bsdf() = default;
  virtual unsigned flags() const = 0;
  virtual SampledSpectrum eval(const SurfaceInteraction& si, Vec3 wi, Vec3 wo,
                               SampledWavelengths& w) const = 0;
  // The pdf with which sample() at these wavelengths returns wo. Some samplers depend on the
  // wavelengths (a dispersive interface refracts about the hero wavelength's index; a coating
  // chooses its lobe from R(λ), T(λ)): `w` must be the path's, before or after sample() changed
  // it, so that MIS weights of a light sample match the pdf a BSDF sample would have had.
  virtual float pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const SampledWavelengths& w) const = 0;
  // u1 chooses a lobe, u2 the direction. `w` may be changed (dispersion terminates secondary
  // wavelengths).
  virtual std::optional<BsdfSample> sample(const SurfaceInteraction& si, Vec3 wi, float u1,
                                           Vec2 u2, SampledWavelengths& w) const = 0;
  // eval and pdf towards `wo_light` (skipped when null) and sample, in one call so that a BSDF
  // can evaluate its spectra once per vertex. The default makes the three calls.
  virtual BsdfVertex eval_and_sample(const SurfaceInteraction& si, Vec3 wi, const Vec3* wo_light,
                                     float u1, Vec2 u2, SampledWavelengths& w) const {
    BsdfVertex v;
    if (wo_light) {
      v.f_light = eval(si, wi, *wo_light, w);
      if (!v.f_light.is_black()) v.pdf_light = pdf(si, wi, *wo_light, w);
    }
    v.sample = sample(si, wi, u1, u2, w);
    return v;
  }
  // Both delta lobes at once (DeltaLobes), for the integrators' split at coatings. The default
  // calls sample() twice; a BSDF that evaluates both lobes together overrides it.
  virtual DeltaLobes sample_delta_lobes(const SurfaceInteraction& si, Vec3 wi, Vec2 u2,
                                        const SampledWavelengths& w) const {
    DeltaLobes d;
    d.reflection_w = d.transmission_w = w;
    d.reflection = sample(si, wi, DeltaLobes::kReflectionU, u2, d.reflection_w);
    d.transmission = sample(si, wi, DeltaLobes::kTransmissionU, u2, d.transmission_w);
    return d;
  }

  // Batch forms of the calls above, for the BSDFs of the points of a one-pass sweep
  // (one_pass_sweep.h) at one vertex: points[k] is point k's BSDF (this one is among them), and
  // each result is exactly what that point's own call gives. The defaults make those calls in
  // turn; a BSDF whose points share most of the work (films that differ only in their thickness
  // share the Fresnel coefficients of their interfaces, the angles in the film and every
  // per-wavelength factor) overrides them, and makes the calls itself for any point of another
  // class.
  //
  // sample() of each point with the same u1 and u2, each from the wavelengths `w`: out_w[k] holds
  // them as point k's call leaves them.
  virtual void sample_for_each(const Bsdf* const* points, int n, const SurfaceInteraction& si, Vec3 wi,
                               float u1, Vec2 u2, const SampledWavelengths& w,
                               std::optional<BsdfSample>* out, SampledWavelengths* out_w) const {
    for (int k = 0; k < n; ++k) {
      out_w[k] = w;
      out[k] = points[k]->sample(si, wi, u1, u2, out_w[k]);
    }
  }
  // sample_delta_lobes() of each point.
  virtual void sample_delta_lobes_for_each(const Bsdf* const* points, int n, const SurfaceInteraction& si,
                                           Vec3 wi, Vec2 u2, const SampledWavelengths& w,
                                           DeltaLobes* out) const {
    for (int k = 0; k < n; ++k) out[k] = points[k]->sample_delta_lobes(si, wi, u2, w);
  }
  // eval() then pdf() towards wo of each point in turn, into f[k] and pdf[k], all with the one
  // `w` (as those calls in that order would see and leave it).
  virtual void eval_pdf_for_each(const Bsdf* const* points, int n, const SurfaceInteraction& si, Vec3 wi,
                                 Vec3 wo, SampledWavelengths& w, SampledSpectrum* f, float* pdf) const {
    for (int k = 0; k < n; ++k) {
      f[k] = points[k]->eval(si, wi, wo, w);
      pdf[k] = points[k]->pdf(si, wi, wo, w);
    }
  }

  // The points' BSDFs of one shape, prepared once before a one-pass sweep renders: a
  // BsdfPoints makes the three batch calls above for points[0..n) (this one among them; the
  // array must outlive it) with exactly their results. The default forwards to them; a BSDF
  // whose batch call must otherwise look at every point's object at every vertex (their class,
  // indices and thicknesses) reads them here once instead.
  virtual std::unique_ptr<BsdfPoints> prepare_for_each(const Bsdf* const* points, int n) const;

  virtual std::string to_string() const = 0;
  bool has_smooth() const { return flags() & kBsdfSmooth; }
  // Absorption coefficient σa(λ) (per unit scene length) of the medium this surface encloses, on
  // the side opposite its normal, or null when that medium does not absorb. The path integrator
  // attenuates the segments a path travels inside by exp(−σa·t) (Beer–Lambert).
  virtual const Spectrum* interior_sigma_a() const { return nullptr; }
  // True when the path integrator should follow both delta lobes (reflection and transmission)
  // of this delta-only surface, once per path, instead of choosing one. For interference
  // coatings: their colour rides on a reflectance of a few percent, and a random lobe choice
  // scales every hero wavelength of a path by the same 0 or R/P, a lightness noise far above the
  // colour differences the film makes (flat_film_render_test measures it).
  virtual bool split_delta_lobes() const { return false; }
};

class BsdfPoints {
 public:
  virtual ~BsdfPoints() = default;
  // Bsdf::sample_for_each, sample_delta_lobes_for_each and eval_pdf_for_each of the prepared points.
  virtual void sample(const SurfaceInteraction& si, Vec3 wi, float u1, Vec2 u2, const SampledWavelengths& w,
                      std::optional<BsdfSample>* out, SampledWavelengths* out_w) const = 0;
  virtual void sample_delta_lobes(const SurfaceInteraction& si, Vec3 wi, Vec2 u2, const SampledWavelengths& w,
                                  DeltaLobes* out) const = 0;
  virtual void eval_pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, SampledWavelengths& w, SampledSpectrum* f,
                        float* pdf) const = 0;
};

// The default BsdfPoints: the lead's batch calls on the points.
class ForwardingBsdfPoints final : public BsdfPoints {
 public:
  ForwardingBsdfPoints(const Bsdf* const* points, int n) : points_(points), n_(n) {}
  void sample(const SurfaceInteraction& si, Vec3 wi, float u1, Vec2 u2, const SampledWavelengths& w,
              std::optional<BsdfSample>* out, SampledWavelengths* out_w) const override {
    points_[0]->sample_for_each(points_, n_, si, wi, u1, u2, w, out, out_w);
  }
  void sample_delta_lobes(const SurfaceInteraction& si, Vec3 wi, Vec2 u2, const SampledWavelengths& w,
                          DeltaLobes* out) const override {
    points_[0]->sample_delta_lobes_for_each(points_, n_, si, wi, u2, w, out);
  }
  void eval_pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, SampledWavelengths& w, SampledSpectrum* f,
                float* pdf) const override {
    points_[0]->eval_pdf_for_each(points_, n_, si, wi, wo, w, f, pdf);
  }

 private:
  const Bsdf* const* points_;
  int n_;
};

inline std::unique_ptr<BsdfPoints> Bsdf::prepare_for_each(const Bsdf* const* points, int n) const {
  return std::make_unique<ForwardingBsdfPoints>(points, n);
}

}  // namespace spectra
