#include "spectra/bsdfs/principled.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bsdfs/ior_parameter.h"
#include "bsdfs/one_pass_bsdf.h"
#include "bsdfs/principled_lobes.h"
#include "bsdfs/principled_parameters.h"
#include "spectra/math/warp.h"
#include "spectra/optics/fresnel.h"
#include "spectra/optics/microfacet.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/spectrum_property.h"

namespace spectra {

namespace {

using principled::Gtr1;
using principled::microfacet_reflects;
using principled::microfacet_refracts;

struct PrincipledParameters {
  PrincipledCommon common;
  PrincipledWeight metallic, clearcoat;
  std::shared_ptr<const Texture> clearcoat_gloss;
  float eta = 1.5f;
  bool eta_given = false;  // from `eta`, else from `specular`
  float rate_specular = 1, rate_clearcoat = 1, rate_diffuse = 1;
};

// The weights at one hit, with Mitsuba's lobe weights brdf = (1 − metallic)(1 − spec_trans) and
// bsdf = (1 − metallic) spec_trans.
struct Weights {
  float roughness, anisotropic, metallic, spec_trans, clearcoat, brdf, bsdf;
};

struct LobeProbabilities {
  float diffuse = 0, clearcoat = 0, spec_trans = 0, spec_reflect = 0;
};

// The dielectric interface of the two main specular lobes at one microfacet: R and T weigh them,
// `split` (F, or the coating's reflect_probability) shares their sampling budget.
struct Interface {
  SampledSpectrum R, T;
  float split = 1;
  DielectricFresnel<float> bare;  // the refraction direction and the critical angle
};

// wi, wo and their half vector (of wi and η' wo in refraction), oriented outwards.
struct HalfVector {
  Vec3 h;
  bool reflect = false, valid = false;
  float eta_path = 1;
};

Vec3 reflect(Vec3 wi, Vec3 m) { return m * (2.0f * dot(wi, m)) - wi; }

SampledSpectrum sqrt_of(const SampledSpectrum& s) {
  SampledSpectrum r;
  for (int i = 0; i < kNumWavelengths; ++i) r[i] = std::sqrt(std::max(0.0f, s[i]));
  return r;
}

class PrincipledBsdf final : public OnePassBsdf {
 public:
  PrincipledBsdf(PrincipledParameters p, std::shared_ptr<const FresnelTerm> coating)
      : p_(std::move(p)), coating_(std::move(coating)) {
    if (coating_) ambient_ = coating_->ambient_ior();
  }

  unsigned flags() const override {
    return kBsdfDiffuseReflection | kBsdfGlossyReflection | (p_.common.spec_trans.active ? kBsdfGlossyTransmission : 0u);
  }

  SampledSpectrum eval(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, SampledWavelengths& w) const override {
    if (!(cos_theta(wi) != 0)) return {};
    const Weights k = weights_at(si);
    return eval_with(si, wi, wo, k, p_.common.base_color->eval(si, w), w);
  }

  float pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const SampledWavelengths& w) const override {
    if (!(cos_theta(wi) != 0)) return 0.0f;
    return pdf_with(si, wi, wo, weights_at(si), w);
  }

  BsdfVertex eval_and_sample(const SurfaceInteraction& si, Vec3 wi, const Vec3* wo_light, float u1, Vec2 u2,
                             SampledWavelengths& w) const override {
    BsdfVertex v;
    const float cos_i = cos_theta(wi);
    if (!(cos_i != 0)) return v;
    const Weights k = weights_at(si);
    const bool front = cos_i > 0;
    // Mitsuba samples nothing from the back of a surface without its transmission lobe.
    if (!front && !(k.bsdf > 0)) return v;
    const SampledSpectrum base = p_.common.base_color->eval(si, w);
    if (wo_light) {
      v.f_light = eval_with(si, wi, *wo_light, k, base, w);
      if (!v.f_light.is_black()) v.pdf_light = pdf_with(si, wi, *wo_light, k, w);
    }

    // The specular microfacet comes first: its Fresnel term shares the specular budget between
    // reflection and transmission (the diffuse and clearcoat probabilities do not depend on it).
    const MicrofacetDistribution distr = distribution(k);
    const Vec3 wi_up = front ? wi : -wi;
    const Vec3 m = distr.sample(wi_up, u2);
    const Interface f = interface_at(si, dot(wi, m), w);
    const LobeProbabilities p = probabilities(k, front, f.split);

    BsdfSample s;
    if (u1 < p.diffuse) {
      s.wo = warp::square_to_cosine_hemisphere(u2);
      s.lobe = kBsdfDiffuseReflection;
      if (!(s.wo.z * cos_i > 0)) return v;
    } else if (u1 < p.diffuse + p.clearcoat) {
      const Vec3 m_cc = clearcoat_distribution(si).sample(u2);
      s.wo = reflect(wi, m_cc);
      s.lobe = kBsdfGlossyReflection;
      if (!microfacet_reflects(m_cc, wi, s.wo) || !(s.wo.z * cos_i > 0)) return v;
    } else if (u1 < p.diffuse + p.clearcoat + p.spec_trans) {
      // Snell's law about m (roughdielectric.cpp): cos θt is signed, on the far side of m.
      const float inv = 1.0f / f.bare.eta_ti;
      s.wo = normalize(m * (dot(wi, m) * inv + f.bare.cos_theta_t) - wi * inv);
      s.lobe = kBsdfGlossyTransmission;
      s.eta = f.bare.eta_ti;
      if (!microfacet_refracts(m, wi, s.wo) || !(s.wo.z * cos_i < 0)) return v;
    } else {
      s.wo = reflect(wi, m);
      s.lobe = kBsdfGlossyReflection;
      if (!microfacet_reflects(m, wi, s.wo) || !(s.wo.z * cos_i > 0)) return v;
    }
    if (!is_finite(s.wo)) return v;
    s.pdf = pdf_with(si, wi, s.wo, k, w);
    if (!(s.pdf > 0) || !std::isfinite(s.pdf)) return v;
    s.weight = eval_with(si, wi, s.wo, k, base, w) * (1.0f / s.pdf);
    if (!s.weight.is_finite()) return v;
    v.sample = s;
    return v;
  }

  std::string to_string() const override {
    std::ostringstream s;
    s << "principled(" << describe_principled_common(p_.common) << ", eta=" << p_.eta
      << (p_.eta_given ? "" : " (from specular)") << describe_weight("metallic", p_.metallic)
      << describe_weight("clearcoat", p_.clearcoat);
    if (p_.clearcoat.active) s << ", clearcoat_gloss=" << p_.clearcoat_gloss->to_string();
    if (coating_) s << ", coating=" << coating_->to_string();
    s << ")";
    return s.str();
  }

 private:
  Weights weights_at(const SurfaceInteraction& si) const {
    Weights k;
    k.roughness = p_.common.roughness->eval_float(si);
    k.anisotropic = p_.common.anisotropic.at(si);
    k.metallic = p_.metallic.at(si);
    k.spec_trans = p_.common.spec_trans.at(si);
    k.clearcoat = p_.clearcoat.at(si);
    k.brdf = (1.0f - k.metallic) * (1.0f - k.spec_trans);
    k.bsdf = (1.0f - k.metallic) * k.spec_trans;
    return k;
  }

  static MicrofacetDistribution distribution(const Weights& k) {
    const auto [ax, ay] = principled::ggx_alphas(k.roughness, k.anisotropic);
    return MicrofacetDistribution(ax, ay, true, MicrofacetType::Ggx);
  }

  Gtr1 clearcoat_distribution(const SurfaceInteraction& si) const {
    const float gloss = p_.clearcoat_gloss->eval_float(si);
    return Gtr1(0.1f + (0.001f - 0.1f) * gloss);  // α from 0.1 (gloss 0) to 0.001 (gloss 1)
  }

  Interface interface_at(const SurfaceInteraction& si, float wi_m, const SampledWavelengths& w) const {
    Interface f;
    const float c = std::clamp(wi_m, -1.0f, 1.0f);
    f.bare = fresnel_dielectric(c, p_.eta);
    if (!coating_) {
      f.R = SampledSpectrum(f.bare.R);
      f.T = SampledSpectrum(1.0f - f.bare.R);
      f.split = f.bare.R;
      return f;
    }
    const SampledSpectrum n_ambient = sample_eta(*ambient_, w);
    FresnelRT rt = coating_->eval(c, n_ambient * p_.eta, SampledSpectrum(0.0f), w, si);
    // Past the bare interface's critical angle there is no refracted direction to carry T.
    if (f.bare.cos_theta_t == 0) rt.T = SampledSpectrum(0.0f);
    f.R = rt.R;
    f.T = rt.T;
    const float p = reflect_probability(rt, w);
    f.split = p < 0 ? 1.0f : p;
    return f;
  }

  LobeProbabilities probabilities(const Weights& k, bool front, float split) const {
    LobeProbabilities p;
    const bool transmits = p_.common.spec_trans.active;
    if (front) {
      p.spec_reflect = p_.rate_specular * (1.0f - k.bsdf * (1.0f - split));
      p.spec_trans = transmits ? p_.rate_specular * k.bsdf * (1.0f - split) : 0.0f;
      p.clearcoat = p_.clearcoat.active ? 0.25f * k.clearcoat * p_.rate_clearcoat : 0.0f;
      p.diffuse = k.brdf * p_.rate_diffuse;
    } else {
      p.spec_reflect = split;
      p.spec_trans = transmits ? 1.0f - split : 0.0f;
    }
    const float total = p.diffuse + p.clearcoat + p.spec_trans + p.spec_reflect;
    if (!(total > 0)) return {};
    const float inv = 1.0f / total;
    p.diffuse *= inv;
    p.clearcoat *= inv;
    p.spec_trans *= inv;
    p.spec_reflect *= inv;
    return p;
  }

  HalfVector half_vector(Vec3 wi, Vec3 wo) const {
    HalfVector hv;
    const float cos_i = wi.z, cos_o = wo.z;
    if (!(cos_i * cos_o != 0)) return hv;
    hv.reflect = cos_i * cos_o > 0;
    hv.eta_path = cos_i > 0 ? p_.eta : 1.0f / p_.eta;
    const Vec3 h = wi + wo * (hv.reflect ? 1.0f : hv.eta_path);
    const float len = norm(h);
    if (!(len > 0)) return hv;
    hv.h = h * ((std::signbit(h.z) ? -1.0f : 1.0f) / len);
    hv.valid = true;
    return hv;
  }

  // The main specular reflection's Fresnel term from the front (principled.h).
  SampledSpectrum front_fresnel(const SurfaceInteraction& si, const Interface& f, float wi_h, const Weights& k,
                                const SampledSpectrum& base) const {
    const float spec_tint = p_.common.spec_tint.at(si);
    SampledSpectrum F = f.R * ((1.0f - k.metallic) * (1.0f - spec_tint));
    if (!(k.metallic > 0) && !(spec_tint > 0)) return F;
    const float w_s = principled::schlick_fresnel_weight(wi_h, p_.eta);
    if (k.metallic > 0) F += principled::schlick_fresnel(base, w_s) * k.metallic;
    if (spec_tint > 0) {
      const SampledSpectrum r0 = tint(si, base) * principled::schlick_r0(p_.eta);
      F += principled::schlick_fresnel(r0, w_s) * ((1.0f - k.metallic) * spec_tint);
    }
    return F;
  }

  SampledSpectrum tint(const SurfaceInteraction& si, const SampledSpectrum& base) const {
    return principled::tint_colour(base, p_.common.base_color->eval_float(si));
  }

  SampledSpectrum eval_with(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const Weights& k,
                            const SampledSpectrum& base, const SampledWavelengths& w) const {
    const HalfVector hv = half_vector(wi, wo);
    if (!hv.valid) return {};
    const float cos_i = wi.z, cos_o = wo.z;
    const bool front = cos_i > 0;
    const Vec3 h = hv.h;
    const float wi_h = dot(wi, h);
    const Interface f = interface_at(si, wi_h, w);
    const MicrofacetDistribution distr = distribution(k);
    const float D = distr.D(h), G = distr.G(wi, wo, h);
    SampledSpectrum value;

    const bool facet_reflects = hv.reflect && microfacet_reflects(h, wi, wo);
    if (facet_reflects && f.R.max_value() > 0) {
      const SampledSpectrum F = front ? front_fresnel(si, f, wi_h, k, base) : f.R * k.bsdf;
      value += F * (D * G / (4.0f * std::fabs(cos_i)));
    }
    if (p_.common.spec_trans.active && k.bsdf > 0 && !hv.reflect && microfacet_refracts(h, wi, wo) &&
        f.T.max_value() > 0) {
      // Walter et al. 2007 eq. 21 times (η_i/η_o)², radiance units.
      const float wo_h = dot(wo, h), denom = wi_h + hv.eta_path * wo_h;
      const float g = std::fabs(D * G * wi_h * wo_h / (cos_i * denom * denom));
      value += sqrt_of(base) * f.T * (k.bsdf * g);
    }
    if (!front || !hv.reflect) return value;
    if (p_.clearcoat.active && k.clearcoat > 0 && facet_reflects) {
      const float F_cc = principled::schlick_fresnel(0.04f, principled::schlick_fresnel_weight(wi_h, p_.eta));
      const float D_cc = clearcoat_distribution(si).D(h);
      value += SampledSpectrum(0.25f * k.clearcoat * F_cc * D_cc * principled::clearcoat_G(wi, wo, h) * std::fabs(cos_o));
    }
    if (k.brdf > 0) {
      const float cos_d = dot(h, wo);
      const float diffuse = principled::disney_diffuse(std::fabs(cos_i), std::fabs(cos_o), cos_d, k.roughness,
                                                       p_.common.flatness.at(si));
      value += base * (k.brdf * std::fabs(cos_o) * kInvPi * diffuse);
      const float sheen = p_.common.sheen.at(si);
      if (sheen > 0 && 1.0f - k.metallic > 0) {
        const float scale = sheen * (1.0f - k.metallic) * principled::schlick_weight(std::fabs(cos_d)) * std::fabs(cos_o);
        const float sheen_tint = p_.common.sheen_tint.at(si);
        const SampledSpectrum c_sheen =
            sheen_tint > 0 ? principled::sheen_colour(sheen_tint, tint(si, base)) : SampledSpectrum(1.0f);
        value += c_sheen * scale;
      }
    }
    return value;
  }

  float pdf_with(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const Weights& k, const SampledWavelengths& w) const {
    const float cos_i = wi.z;
    const bool front = cos_i > 0;
    if (!front && !(k.bsdf > 0)) return 0.0f;
    const HalfVector hv = half_vector(wi, wo);
    if (!hv.valid) return 0.0f;
    const Vec3 h = hv.h;
    const float wi_h = dot(wi, h), wo_h = dot(wo, h);
    const LobeProbabilities p = probabilities(k, front, interface_at(si, wi_h, w).split);
    // dh/dwo: 1/(4 |wo·h|) in reflection, η'² |wo·h| / (wi·h + η' wo·h)² in refraction.
    float dh_dwo;
    if (hv.reflect) {
      dh_dwo = 1.0f / (4.0f * std::fabs(wo_h));
    } else {
      const float denom = wi_h + hv.eta_path * wo_h;
      dh_dwo = hv.eta_path * hv.eta_path * std::fabs(wo_h) / (denom * denom);
    }
    const MicrofacetDistribution distr = distribution(k);
    const Vec3 wi_up = front ? wi : -wi;
    float pdf = 0.0f;
    if (hv.reflect) {
      if (microfacet_reflects(h, wi, wo)) {
        if (p.spec_reflect > 0) pdf += p.spec_reflect * distr.pdf(wi_up, h) * dh_dwo;
        if (p.clearcoat > 0) pdf += p.clearcoat * clearcoat_distribution(si).pdf(h) * dh_dwo;
      }
      if (p.diffuse > 0) pdf += p.diffuse * warp::square_to_cosine_hemisphere_pdf(wo);
    } else if (p.spec_trans > 0 && microfacet_refracts(h, wi, wo)) {
      pdf += p.spec_trans * distr.pdf(wi_up, h) * dh_dwo;
    }
    return std::isfinite(pdf) ? pdf : 0.0f;
  }

  PrincipledParameters p_;
  std::shared_ptr<const FresnelTerm> coating_;  // null: the bare dielectric interface
  std::shared_ptr<const IorSpectrum> ambient_;  // the coating's exterior medium
};

// η from `eta` or from `specular` (principled.h), as Mitsuba's constructor.
void read_eta(const SceneNode& node, PrincipledParameters& p) {
  const bool transmits = p.common.spec_trans.active;
  if (node.has("eta") && node.has("specular"))
    node.fail("specular", "give either eta or specular, not both: each sets the other (η = 2 / (1 − √(0.08 specular)) − 1), as in Mitsuba 3");
  if (node.has("eta")) {
    const double eta = node.get_float("eta");
    if (!(eta > 0 && eta <= 10)) node.fail("eta", "the relative index interior/exterior must be in (0, 10]");
    p.eta = float(eta);
    p.eta_given = true;
    // A transmission lobe needs a refraction (Mitsuba's rule).
    if (transmits && p.eta == 1.0f) p.eta = 1.001f;
    return;
  }
  double specular = node.get_float("specular", 0.5);
  // The formula needs 0.08 specular < 1.
  if (!(specular >= 0 && specular < 12.5)) node.fail("specular", "must be in [0, 12.5), where η = 2 / (1 − √(0.08 specular)) − 1 is defined");
  if (transmits && specular == 0) specular = 1e-3;
  p.eta = float(2.0 / (1.0 - std::sqrt(0.08 * specular)) - 1.0);
}

}  // namespace

std::unique_ptr<Bsdf> build_principled_bsdf(const SceneNode& node, std::shared_ptr<const FresnelTerm> coating) {
  PrincipledParameters p;
  p.common = read_principled_common(node);
  p.metallic = read_principled_weight(node, "metallic");
  p.clearcoat = read_principled_weight(node, "clearcoat");
  p.clearcoat_gloss = float_texture(node, "clearcoat_gloss", 0.0f, 0.0f, 1.0f);
  read_eta(node, p);
  p.rate_specular = read_sampling_rate(node, "main_specular_sampling_rate");
  p.rate_clearcoat = read_sampling_rate(node, "clearcoat_sampling_rate");
  p.rate_diffuse = read_sampling_rate(node, "diffuse_reflectance_sampling_rate");
  return std::make_unique<PrincipledBsdf>(std::move(p), std::move(coating));
}

Plugin<BsdfFactory> principled_plugin() {
  return {"principled",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> { return build_principled_bsdf(node); },
          "Disney's principled BSDF as Mitsuba 3 has it (Blender's Principled BSDF): diffuse, sheen, metallic, "
          "clearcoat and rough glass lobes.",
          principled_docs({
            {"metallic", "float, texture", "0", "in [0, 1]; blend towards a Schlick metal of base_color"},
            {"specular", "float", "0.5", "in [0, 12.5); η = 2/(1 − √(0.08 specular)) − 1; not with eta"},
            {"eta", "float", "1.5 (from specular)", "relative index interior/exterior, in (0, 10]; not with specular"},
            {"spec_trans", "float, texture", "0", "in [0, 1]; blends in the rough glass lobe"},
            {"clearcoat", "float, texture", "0", "in [0, 1]; the GTR1 coat lobe"},
            {"clearcoat_gloss", "float, texture", "0", "in [0, 1]; coat α from 0.1 to 0.001"},
            {"main_specular_sampling_rate", "float", "1", "≥ 0; weight of the specular lobes in sampling"},
            {"clearcoat_sampling_rate", "float", "1", "≥ 0; weight of the clearcoat in sampling"},
            {"diffuse_reflectance_sampling_rate", "float", "1", "≥ 0; weight of the diffuse lobe in sampling"}})};
}

}  // namespace spectra
