#include "spectra/bsdfs/roughconductor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bsdfs/conductor_parameter.h"
#include "bsdfs/ior_parameter.h"
#include "bsdfs/microfacet_parameter.h"
#include "spectra/optics/fresnel.h"
#include "spectra/scene/scene_error.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

Vec3 reflect(Vec3 wi, Vec3 m) { return m * (2.0f * dot(wi, m)) - wi; }

class RoughConductorBsdf final : public Bsdf {
 public:
  RoughConductorBsdf(const MicrofacetDistribution& d, std::shared_ptr<Spectrum> eta, std::shared_ptr<Spectrum> k,
                     std::shared_ptr<Spectrum> r, std::shared_ptr<const FresnelTerm> coating)
      : distr_(d), eta_(std::move(eta)), k_(std::move(k)), reflectance_(std::move(r)), coating_(std::move(coating)) {}
  unsigned flags() const override { return kBsdfGlossyReflection; }

  SampledSpectrum eval(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, SampledWavelengths& w) const override {
    return eval_with(wi, wo, Spectra(*this, si, w));
  }
  float pdf(const SurfaceInteraction&, Vec3 wi, Vec3 wo, const SampledWavelengths&) const override {
    if (!(wi.z > 0) || !(wo.z > 0)) return 0.0f;
    const Vec3 h = half_vector(wi, wo);
    const float wo_h = dot(wo, h);
    if (!(wo_h > 0)) return 0.0f;
    return distr_.pdf(wi, h) / (4.0f * wo_h);
  }
  std::optional<BsdfSample> sample(const SurfaceInteraction& si, Vec3 wi, float, Vec2 u2,
                                   SampledWavelengths& w) const override {
    return sample_with(wi, u2, Spectra(*this, si, w));
  }
  // The n, k and reflectance spectra are looked up once for the light sample and the continuation.
  BsdfVertex eval_and_sample(const SurfaceInteraction& si, Vec3 wi, const Vec3* wo_light, float, Vec2 u2,
                             SampledWavelengths& w) const override {
    const Spectra s(*this, si, w);
    BsdfVertex v;
    if (wo_light) {
      v.f_light = eval_with(wi, *wo_light, s);
      if (!v.f_light.is_black()) v.pdf_light = pdf(si, wi, *wo_light, w);
    }
    v.sample = sample_with(wi, u2, s);
    return v;
  }

  std::string to_string() const override {
    std::string s = "roughconductor(" + distr_.to_string() + ", ";
    s += eta_ ? "eta=" + eta_->to_string() + ", k=" + k_->to_string() : std::string("mirror");
    return s + ", specular_reflectance=" + reflectance_->to_string() +
           (coating_ ? ", coating=" + coating_->to_string() : std::string()) + ")";
  }

 private:
  struct Spectra {
    Spectra(const RoughConductorBsdf& b, const SurfaceInteraction& si, const SampledWavelengths& w)
        : reflectance(b.reflectance_->sample(w)), coating(b.coating_.get()), si(si), w(w) {
      if (b.eta_) {
        mirror = false;
        n = b.eta_->sample(w);
        k = b.k_->sample(w);
      } else if (coating) {
        // The ideal mirror under a coating is the substrate n = 0, k = 1 (R = 1 bare), as for
        // the smooth `conductor`.
        n = SampledSpectrum(0.0f);
        k = SampledSpectrum(1.0f);
      }
    }
    SampledSpectrum reflectance, n, k;
    bool mirror = true;
    const FresnelTerm* coating;  // null: the bare interface
    const SurfaceInteraction& si;
    const SampledWavelengths& w;
  };

  static Vec3 half_vector(Vec3 wi, Vec3 wo) { return normalize(wi + wo); }

  // F(cos θ between the direction and the microfacet normal) × specular_reflectance. Under a
  // coating the term's R at the microfacet's angle replaces F; its T is absorbed by the metal.
  // Kept out of line so that the bare path stays as small as it was without coatings.
  static SampledSpectrum fresnel(float cos_theta_h, const Spectra& s) {
    if (s.coating) return coated_fresnel(cos_theta_h, s);
    if (s.mirror) return s.reflectance;
    SampledSpectrum f = s.reflectance;
    const float c = std::clamp(cos_theta_h, 0.0f, 1.0f);
    for (int i = 0; i < kNumWavelengths; ++i) f[i] *= fresnel_conductor(c, s.n[i], s.k[i]).R;
    return f;
  }

  [[gnu::noinline]] static SampledSpectrum coated_fresnel(float cos_theta_h, const Spectra& s) {
    return s.reflectance * s.coating->eval(std::clamp(cos_theta_h, 0.0f, 1.0f), s.n, s.k, s.w, s.si).R;
  }

  SampledSpectrum eval_with(Vec3 wi, Vec3 wo, const Spectra& s) const {
    if (!(wi.z > 0) || !(wo.z > 0)) return {};  // one-sided, as Mitsuba 3
    const Vec3 h = half_vector(wi, wo);
    const float D = distr_.D(h);
    if (!(D > 0)) return {};
    const float G = distr_.G(wi, wo, h);
    if (!(G > 0)) return {};
    // f |cos θo| = F D G / (4 cos θi)
    return fresnel(dot(wi, h), s) * (D * G / (4.0f * wi.z));
  }

  std::optional<BsdfSample> sample_with(Vec3 wi, Vec2 u2, const Spectra& s) const {
    if (!(wi.z > 0)) return std::nullopt;
    const Vec3 m = distr_.sample(wi, u2);
    const float pdf_m = distr_.pdf(wi, m);
    const float wi_m = dot(wi, m);
    if (!(pdf_m > 0) || !(wi_m > 0)) return std::nullopt;
    BsdfSample b;
    b.wo = reflect(wi, m);
    if (!(b.wo.z > 0) || !is_finite(b.wo)) return std::nullopt;  // reflected below the surface
    b.pdf = pdf_m / (4.0f * wi_m);
    b.lobe = kBsdfGlossyReflection;
    // weight = f |cos θo| / pdf = F D G |wi·m| / (cos θi pdf_m); with visible normals
    // pdf_m = G1(wi) |wi·m| D / cos θi, which leaves F G1(wo).
    const float ratio = distr_.samples_visible_normals() ? distr_.G1(b.wo, m)
                                                : distr_.D(m) * distr_.G(wi, b.wo, m) * wi_m / (wi.z * pdf_m);
    if (!(ratio > 0) || !std::isfinite(b.pdf)) return std::nullopt;
    b.weight = fresnel(wi_m, s) * ratio;
    return b;
  }

  MicrofacetDistribution distr_;
  std::shared_ptr<Spectrum> eta_, k_;  // both null for the ideal mirror
  std::shared_ptr<Spectrum> reflectance_;
  std::shared_ptr<const FresnelTerm> coating_;  // null: the bare interface
};

}  // namespace

std::unique_ptr<Bsdf> make_roughconductor_bsdf(const MicrofacetDistribution& distribution, std::shared_ptr<Spectrum> eta,
                                               std::shared_ptr<Spectrum> k,
                                               std::shared_ptr<Spectrum> specular_reflectance,
                                               std::shared_ptr<const FresnelTerm> coating) {
  if (!specular_reflectance) specular_reflectance = make_uniform_spectrum(1.0f);
  check_conductor_index({eta, k}, "roughconductor");
  return std::make_unique<RoughConductorBsdf>(distribution, std::move(eta), std::move(k),
                                              std::move(specular_reflectance), std::move(coating));
}

std::unique_ptr<Bsdf> build_roughconductor_bsdf(const SceneNode& node, std::shared_ptr<const FresnelTerm> coating) {
  // A conductor takes no ext_ior of its own (as Mitsuba 3), so a bare one reports it as unused
  // (find() would mark it used: only look under a coating, and say where the index belongs).
  if (coating) reject_coated_ext_ior(node);
  ConductorIndex index = conductor_index_parameter(node);
  const MicrofacetDistribution distribution = microfacet_parameter(node);
  return make_roughconductor_bsdf(distribution, std::move(index.eta), std::move(index.k),
                                  reflectance_property(node, "specular_reflectance", 1.0f), std::move(coating));
}

Plugin<BsdfFactory> roughconductor_plugin() {
  return {"roughconductor",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> {
            return build_roughconductor_bsdf(node);
          },
          "A rough metal: microfacet reflection (Walter et al. 2007) with the complex Fresnel term.",
          [] {
            std::vector<ParameterDoc> p = conductor_index_docs();
            for (ParameterDoc& d : microfacet_parameter_docs(true)) p.push_back(d);
            return p;
          }()};
}

}  // namespace spectra
