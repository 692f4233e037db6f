#include "spectra/bsdfs/roughdielectric.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bsdfs/ior_parameter.h"
#include "bsdfs/microfacet_parameter.h"
#include "spectra/optics/fresnel.h"
#include "spectra/scene/scene_error.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

Vec3 reflect(Vec3 wi, Vec3 m) { return m * (2.0f * dot(wi, m)) - wi; }

// f |cos θo| and pdf of one (wi, wo) pair, without the specular factors.
struct Lobe {
  float f_cos = 0;
  float pdf = 0;
  bool reflect = false;
};

// The half vector of one (wi, wo) pair and the factors of its f |cos θo| and pdf (Walter 2007
// eq. 13-21), before the microfacet's lobe weight: F or 1 − F of the bare interface, R(λ) or T(λ)
// (and the lobe probability P_r or 1 − P_r) under a coating.
struct Microfacet {
  bool valid = false, reflect = false;
  float wi_h = 0;  // cos θ of wi on the half vector (h.z > 0): > 0 from outside, < 0 from inside
  float wo_h = 0, cos_i = 0, D = 0, G = 0, pdf_h = 0, eta_rel = 1, denom2 = 1;

  // f |cos θo| and pdf with the lobe weight `weight`, multiplied in the order the bare interface
  // always used: Beckmann's tails reach float denormals, where the order changes the value.
  Lobe weighted(float weight) const {
    Lobe l;
    l.reflect = reflect;
    if (reflect) {
      l.f_cos = weight * D * G / (4.0f * std::fabs(cos_i));
      l.pdf = weight * pdf_h / (4.0f * std::fabs(wo_h));
    } else {
      l.f_cos = std::fabs(wi_h * wo_h) * weight * D * G / (std::fabs(cos_i) * denom2);
      l.pdf = weight * pdf_h * eta_rel * eta_rel * std::fabs(wo_h) / denom2;
    }
    if (!std::isfinite(l.f_cos) || !std::isfinite(l.pdf)) return {};
    return l;
  }
};

// A coated pair: f |cos θo| at every hero wavelength and the pdf.
struct CoatedLobe {
  SampledSpectrum f_cos;
  float pdf = 0;
  bool reflect = false;
};

class RoughDielectricBsdf final : public Bsdf {
 public:
  RoughDielectricBsdf(const MicrofacetDistribution& d, std::shared_ptr<const IorSpectrum> int_ior,
                      std::shared_ptr<const IorSpectrum> ext_ior, std::shared_ptr<Spectrum> r,
                      std::shared_ptr<Spectrum> t, std::shared_ptr<const FresnelTerm> coating)
      : distr_(d), int_(std::move(int_ior)), ext_(std::move(ext_ior)), reflectance_(std::move(r)),
        transmittance_(std::move(t)), coating_(std::move(coating)),
        dispersive_(int_->dispersive() || ext_->dispersive()) {
    // Any wavelength will do for a constant index; 550 nm is inside every validated range.
    if (!dispersive_) constant_eta_ = relative_eta(550.0f);
    if (!int_->dispersive()) constant_int_ = float(int_->eta(550.0));
  }
  unsigned flags() const override { return kBsdfGlossyReflection | kBsdfGlossyTransmission; }

  SampledSpectrum eval(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, SampledWavelengths& w) const override {
    const float eta = eta_for(w);
    if (coating_) {
      const CoatedLobe l = evaluate_coated(si, wi, wo, eta, w);
      return with_factors(l.f_cos, l.reflect, w);
    }
    const Lobe l = evaluate(wi, wo, eta);
    return with_factors(l.f_cos, l.reflect, w);
  }
  // The wavelengths as sample() sees them: a dispersive index keeps only the hero wavelength (its
  // index, and under a coating the lobe choice of the hero alone).
  float pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const SampledWavelengths& w) const override {
    SampledWavelengths ws = w;
    const float eta = eta_for(ws);
    if (coating_) return evaluate_coated(si, wi, wo, eta, ws).pdf;
    return evaluate(wi, wo, eta).pdf;
  }
  std::optional<BsdfSample> sample(const SurfaceInteraction& si, Vec3 wi, float u1, Vec2 u2,
                                   SampledWavelengths& w) const override {
    const float eta = eta_for(w);
    if (coating_) return sample_coated(si, wi, u1, u2, eta, w);
    return sample_with(wi, u1, u2, eta, w);
  }
  // One index (the hero wavelength's when dispersive) for the light sample's f and pdf and for
  // the continuation, so that the MIS weights of the two strategies sum to 1.
  BsdfVertex eval_and_sample(const SurfaceInteraction& si, Vec3 wi, const Vec3* wo_light, float u1, Vec2 u2,
                             SampledWavelengths& w) const override {
    const float eta = eta_for(w);
    BsdfVertex v;
    if (coating_) {
      if (wo_light) {
        const CoatedLobe l = evaluate_coated(si, wi, *wo_light, eta, w);
        v.f_light = with_factors(l.f_cos, l.reflect, w);
        if (!v.f_light.is_black()) v.pdf_light = l.pdf;
      }
      v.sample = sample_coated(si, wi, u1, u2, eta, w);
      return v;
    }
    if (wo_light) {
      const Lobe l = evaluate(wi, *wo_light, eta);
      v.f_light = with_factors(l.f_cos, l.reflect, w);
      if (!v.f_light.is_black()) v.pdf_light = l.pdf;
    }
    v.sample = sample_with(wi, u1, u2, eta, w);
    return v;
  }

  std::string to_string() const override {
    return "roughdielectric(" + distr_.to_string() + ", int_ior=" + int_->to_string() +
           ", ext_ior=" + ext_->to_string() + ", specular_reflectance=" + reflectance_->to_string() +
           ", specular_transmittance=" + transmittance_->to_string() +
           (coating_ ? ", coating=" + coating_->to_string() : std::string()) + ")";
  }

 private:
  float relative_eta(float lambda_nm) const { return float(int_->eta(lambda_nm) / ext_->eta(lambda_nm)); }

  // The relative index int/ext for this path; a dispersive interface keeps only the hero
  // wavelength, as the smooth dielectric does.
  float eta_for(SampledWavelengths& w) const {
    if (!dispersive_) return constant_eta_;
    w.terminate_secondary();
    return relative_eta(w.lambda_nm(0));
  }

  SampledSpectrum with_factors(float value, bool reflect, const SampledWavelengths& w) const {
    if (!(value > 0)) return {};
    return with_factors(SampledSpectrum(value), reflect, w);
  }
  SampledSpectrum with_factors(const SampledSpectrum& value, bool reflect, const SampledWavelengths& w) const {
    if (value.is_black()) return {};
    SampledSpectrum f = (reflect ? reflectance_ : transmittance_)->sample(w) * value;
    if (dispersive_)
      for (int i = 1; i < kNumWavelengths; ++i) f[i] = 0.0f;
    return f;
  }

  Microfacet geometry(Vec3 wi, Vec3 wo, float eta) const {
    Microfacet m;
    const float cos_i = wi.z, cos_o = wo.z;
    if (!(cos_i * cos_o != 0)) return m;  // grazing or NaN
    m.reflect = cos_i * cos_o > 0;
    m.cos_i = cos_i;
    // η_rel = n(wo side) / n(wi side).
    m.eta_rel = m.reflect ? 1.0f : (cos_i > 0 ? eta : 1.0f / eta);
    Vec3 h = wi + wo * m.eta_rel;
    const float len = norm(h);
    if (!(len > 0)) return m;
    h = h * ((h.z < 0 ? -1.0f : 1.0f) / len);
    m.wi_h = dot(wi, h), m.wo_h = dot(wo, h);
    // Each direction must see the front of h from its own side of the macrosurface.
    if (!(m.wi_h * cos_i > 0) || !(m.wo_h * cos_o > 0)) return m;
    m.D = distr_.D(h);
    m.G = distr_.G(wi, wo, h);
    if (!(m.D > 0) || !(m.G > 0)) return m;
    m.pdf_h = distr_.pdf(cos_i > 0 ? wi : -wi, h);
    if (!m.reflect) {
      const float denom = m.wi_h + m.eta_rel * m.wo_h;
      m.denom2 = denom * denom;
    }
    m.valid = true;
    return m;
  }

  // The bare interface: the microfacet's Fresnel reflectance F(wi·h) weighs and chooses the lobes.
  Lobe evaluate(Vec3 wi, Vec3 wo, float eta) const {
    const Microfacet m = geometry(wi, wo, eta);
    if (!m.valid) return {};
    const float F = std::clamp(fresnel_dielectric(m.wi_h, eta).R, 0.0f, 1.0f);
    return m.weighted(m.reflect ? F : 1.0f - F);
  }

  // The coating's R(λ), T(λ) at the microfacet's angle cos θ = wi·m on the substrate int_ior. T
  // is 0 past the critical angle of the bare interface: the term agrees up to round-off, which
  // must not open a transmission lobe with no direction (as the smooth `dielectric`).
  FresnelRT coating_rt(const SurfaceInteraction& si, float wi_m, float eta, const SampledWavelengths& w) const {
    const SampledSpectrum n_substrate = int_->dispersive() ? sample_eta(*int_, w) : SampledSpectrum(constant_int_);
    FresnelRT f = coating_->eval(std::clamp(wi_m, -1.0f, 1.0f), n_substrate, SampledSpectrum(0.0f), w, si);
    if (fresnel_dielectric(wi_m, eta).cos_theta_t == 0) f.T = SampledSpectrum(0.0f);
    return f;
  }

  // Under a coating: R(λ) or T(λ) weighs the lobe, and reflect_probability (fresnel_term.h)
  // of the path's wavelengths chooses it, as in sample_coated.
  CoatedLobe evaluate_coated(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, float eta,
                             const SampledWavelengths& w) const {
    const Microfacet m = geometry(wi, wo, eta);
    if (!m.valid) return {};
    const Lobe g = m.weighted(1.0f);
    if (!(g.f_cos > 0)) return {};
    const FresnelRT f = coating_rt(si, m.wi_h, eta, w);
    const float p_reflect = reflect_probability(f, w);
    if (p_reflect < 0) return {};
    CoatedLobe l;
    l.reflect = g.reflect;
    l.f_cos = (g.reflect ? f.R : f.T) * g.f_cos;
    l.pdf = (g.reflect ? p_reflect : 1.0f - p_reflect) * g.pdf;
    return l;
  }

  // A microfacet normal m drawn from the normals visible from wi, its pdf and wi·m; empty when wi
  // is grazing or m is unusable (zero pdf, or wi behind m while in front of the surface).
  struct FacetSample {
    Vec3 m;
    float pdf_m = 0, wi_m = 0;
  };
  std::optional<FacetSample> sample_facet(Vec3 wi, Vec2 u2) const {
    const float cos_i = wi.z;
    if (!(cos_i != 0)) return std::nullopt;
    // The microsurface seen from inside is the same one: sample with wi mirrored to the exterior.
    const Vec3 wi_up = cos_i > 0 ? wi : -wi;
    FacetSample s;
    s.m = distr_.sample(wi_up, u2);
    s.pdf_m = distr_.pdf(wi_up, s.m);
    s.wi_m = dot(wi, s.m);
    if (!(s.pdf_m > 0) || !(s.wi_m * cos_i > 0)) return std::nullopt;
    return s;
  }

  std::optional<BsdfSample> sample_with(Vec3 wi, float u1, Vec2 u2, float eta, const SampledWavelengths& w) const {
    const std::optional<FacetSample> facet = sample_facet(wi, u2);
    if (!facet) return std::nullopt;
    const Vec3 m = facet->m;
    const float pdf_m = facet->pdf_m, wi_m = facet->wi_m;
    const DielectricFresnel<float> fr = fresnel_dielectric(wi_m, eta);
    const float R = std::clamp(fr.R, 0.0f, 1.0f);

    BsdfSample b;
    const bool is_reflection = u1 < R;
    if (!scatter(wi, m, wi_m, fr, is_reflection, is_reflection ? R : 1.0f - R, pdf_m, b)) return std::nullopt;
    const float ratio = weight_ratio(wi, m, wi_m, pdf_m, b.wo);
    if (!(ratio > 0)) return std::nullopt;
    b.weight = with_factors(is_reflection ? ratio : ratio / (fr.eta_ti * fr.eta_ti), is_reflection, w);
    return b;
  }

  // Under a coating the lobe is chosen with reflect_probability of the term's R(λ), T(λ) at the
  // microfacet (not with the bare F), and each wavelength carries R(λ)/P_r or T(λ)/(1 − P_r).
  std::optional<BsdfSample> sample_coated(const SurfaceInteraction& si, Vec3 wi, float u1, Vec2 u2, float eta,
                                          const SampledWavelengths& w) const {
    const std::optional<FacetSample> facet = sample_facet(wi, u2);
    if (!facet) return std::nullopt;
    const Vec3 m = facet->m;
    const float pdf_m = facet->pdf_m, wi_m = facet->wi_m;
    const DielectricFresnel<float> fr = fresnel_dielectric(wi_m, eta);
    const FresnelRT f = coating_rt(si, wi_m, eta, w);
    const float p_reflect = reflect_probability(f, w);
    if (p_reflect < 0) return std::nullopt;

    BsdfSample b;
    const bool is_reflection = u1 < p_reflect;
    const float p_lobe = is_reflection ? p_reflect : 1.0f - p_reflect;
    if (!scatter(wi, m, wi_m, fr, is_reflection, p_lobe, pdf_m, b)) return std::nullopt;
    const float ratio = weight_ratio(wi, m, wi_m, pdf_m, b.wo);
    if (!(ratio > 0)) return std::nullopt;
    const float scale = is_reflection ? ratio / p_lobe : ratio / (p_lobe * fr.eta_ti * fr.eta_ti);
    b.weight = with_factors((is_reflection ? f.R : f.T) * scale, is_reflection, w);
    if (!b.weight.is_finite()) return std::nullopt;
    return b;
  }

  // The direction, lobe and pdf of a sample about the microfacet m, chosen with probability
  // p_lobe; false when the direction leaves on the wrong side.
  static bool scatter(Vec3 wi, Vec3 m, float wi_m, const DielectricFresnel<float>& fr, bool is_reflection,
                      float p_lobe, float pdf_m, BsdfSample& b) {
    const float cos_i = wi.z;
    if (is_reflection) {
      b.wo = reflect(wi, m);
      if (!(b.wo.z * cos_i > 0)) return false;  // reflected to the other side
      b.pdf = p_lobe * pdf_m / (4.0f * std::fabs(wi_m));
      b.lobe = kBsdfGlossyReflection;
      b.eta = 1.0f;
    } else {
      // Snell's law about m: tangential components scale by 1/η_ti, the normal one is the signed
      // cos θt of fresnel_dielectric (on the far side of the microfacet).
      const float inv = 1.0f / fr.eta_ti;
      b.wo = normalize(m * (wi_m * inv + fr.cos_theta_t) - wi * inv);
      if (!(b.wo.z * cos_i < 0)) return false;  // refracted back to the side of wi
      const float wo_m = dot(b.wo, m);
      const float denom = wi_m + fr.eta_ti * wo_m;
      b.pdf = p_lobe * pdf_m * fr.eta_ti * fr.eta_ti * std::fabs(wo_m) / (denom * denom);
      b.lobe = kBsdfGlossyTransmission;
      b.eta = fr.eta_ti;
    }
    return b.pdf > 0 && std::isfinite(b.pdf) && is_finite(b.wo);
  }

  // weight = f |cos θo| / pdf. The lobe probability cancels the lobe weight and the Jacobian
  // cancels; with visible normals pdf_m = G1(wi) |wi·m| D / |cos θi|, which leaves G1(wo) (the
  // caller divides by η_ti² for refraction, the radiance-mode factor). 0 when not finite.
  float weight_ratio(Vec3 wi, Vec3 m, float wi_m, float pdf_m, Vec3 wo) const {
    const float ratio = distr_.samples_visible_normals()
                            ? distr_.G1(wo, m)
                            : distr_.D(m) * distr_.G(wi, wo, m) * std::fabs(wi_m) / (std::fabs(wi.z) * pdf_m);
    return std::isfinite(ratio) ? ratio : 0.0f;
  }

  MicrofacetDistribution distr_;
  std::shared_ptr<const IorSpectrum> int_, ext_;
  std::shared_ptr<Spectrum> reflectance_, transmittance_;
  std::shared_ptr<const FresnelTerm> coating_;  // null: the bare interface
  bool dispersive_;
  float constant_eta_ = 1.0f;  // int/ext when neither index is dispersive
  float constant_int_ = 1.0f;  // int_ior when it is not dispersive (the coating's substrate)
};

}  // namespace

std::unique_ptr<Bsdf> make_roughdielectric_bsdf(const MicrofacetDistribution& distribution,
                                                std::shared_ptr<const IorSpectrum> int_ior,
                                                std::shared_ptr<const IorSpectrum> ext_ior,
                                                std::shared_ptr<Spectrum> specular_reflectance,
                                                std::shared_ptr<Spectrum> specular_transmittance,
                                                std::shared_ptr<const FresnelTerm> coating) {
  if (coating) ext_ior = coating->ambient_ior();
  if (!int_ior || !ext_ior) throw std::invalid_argument("roughdielectric: int_ior and ext_ior are required");
  if (!specular_reflectance) specular_reflectance = make_uniform_spectrum(1.0f);
  if (!specular_transmittance) specular_transmittance = make_uniform_spectrum(1.0f);
  return std::make_unique<RoughDielectricBsdf>(distribution, std::move(int_ior), std::move(ext_ior),
                                               std::move(specular_reflectance), std::move(specular_transmittance),
                                               std::move(coating));
}

std::unique_ptr<Bsdf> build_roughdielectric_bsdf(const SceneNode& node, std::shared_ptr<const FresnelTerm> coating) {
  // Mitsuba 3's defaults: BK7 inside (1.5046), air outside (1.000277).
  auto int_ior = ior_parameter(node, "int_ior", 1.5046);
  auto ext_ior = ext_ior_parameter(node, coating != nullptr, 1.000277);
  const MicrofacetDistribution distribution = microfacet_parameter(node);
  return make_roughdielectric_bsdf(distribution, std::move(int_ior), std::move(ext_ior),
                                   reflectance_property(node, "specular_reflectance", 1.0f),
                                   reflectance_property(node, "specular_transmittance", 1.0f), std::move(coating));
}

Plugin<BsdfFactory> roughdielectric_plugin() {
  return {"roughdielectric",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> {
            return build_roughdielectric_bsdf(node);
          },
          "A rough dielectric interface: microfacet reflection and refraction (Walter et al. 2007).",
          [] {
            std::vector<ParameterDoc> p = dielectric_interface_docs("factor on refraction, in [0, 1]");
            for (ParameterDoc& d : microfacet_parameter_docs(true)) p.push_back(d);
            return p;
          }()};
}

}  // namespace spectra
