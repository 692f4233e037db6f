#include "spectra/bsdfs/principledthin.h"

#include <algorithm>
#include <cmath>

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

using principled::microfacet_reflects;
using principled::microfacet_refracts;

struct ThinParameters {
  PrincipledCommon common;
  PrincipledWeight diff_trans;  // in [0, 2], halved where read
  std::shared_ptr<const Texture> eta;
  float rate_spec_reflect = 1, rate_spec_trans = 1, rate_diffuse_reflect = 1, rate_diffuse_trans = 1;
};

struct Weights {
  float roughness, anisotropic, spec_trans, diff_trans, eta;
};

struct LobeProbabilities {
  float spec_reflect = 0, spec_trans = 0, diffuse_reflect = 0, diffuse_trans = 0;
};

Vec3 reflect(Vec3 wi, Vec3 m) { return m * (2.0f * dot(wi, m)) - wi; }

class PrincipledThinBsdf final : public OnePassBsdf {
 public:
  explicit PrincipledThinBsdf(ThinParameters p) : p_(std::move(p)) {}

  unsigned flags() const override {
    unsigned f = kBsdfDiffuseReflection | kBsdfGlossyReflection;
    if (p_.common.spec_trans.active) f |= kBsdfGlossyTransmission;
    if (p_.diff_trans.active) f |= kBsdfDiffuseTransmission;
    return f;
  }

  SampledSpectrum eval(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, SampledWavelengths& w) const override {
    if (!(cos_theta(wi) != 0)) return {};
    return eval_with(si, wi, wo, weights_at(si), p_.common.base_color->eval(si, w));
  }

  float pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const SampledWavelengths&) const override {
    if (!(cos_theta(wi) != 0)) return 0.0f;
    return pdf_with(wi, wo, weights_at(si));
  }

  BsdfVertex eval_and_sample(const SurfaceInteraction& si, Vec3 wi, const Vec3* wo_light, float u1, Vec2 u2,
                             SampledWavelengths& w) const override {
    BsdfVertex v;
    const float cos_i = cos_theta(wi);
    if (!(cos_i != 0)) return v;
    const Weights k = weights_at(si);
    const SampledSpectrum base = p_.common.base_color->eval(si, w);
    if (wo_light) {
      v.f_light = eval_with(si, wi, *wo_light, k, base);
      if (!v.f_light.is_black()) v.pdf_light = pdf_with(wi, *wo_light, k);
    }
    // The sheet is the same from both sides: sample from the front, then mirror back.
    const float side = std::signbit(cos_i) ? -1.0f : 1.0f;
    const Vec3 wi_t = wi * side;
    const LobeProbabilities p = probabilities(k);
    BsdfSample s;
    if (u1 < p.spec_reflect) {
      const Vec3 m = reflection_distribution(k).sample(wi_t, u2);
      s.wo = reflect(wi_t, m);
      s.lobe = kBsdfGlossyReflection;
      if (!(s.wo.z > 0) || !microfacet_reflects(m, wi_t, s.wo)) return v;
    } else if (u1 < p.spec_reflect + p.spec_trans) {
      const Vec3 m = transmission_distribution(k).sample(wi_t, u2);
      s.wo = reflect(wi_t, m);
      s.wo.z = -s.wo.z;  // through the sheet, unbent
      s.lobe = kBsdfGlossyTransmission;
      if (!(s.wo.z < 0) || !microfacet_refracts(m, wi_t, s.wo)) return v;
    } else if (u1 < p.spec_reflect + p.spec_trans + p.diffuse_reflect || !p_.diff_trans.active) {
      s.wo = warp::square_to_cosine_hemisphere(u2);
      s.lobe = kBsdfDiffuseReflection;
    } else {
      s.wo = -warp::square_to_cosine_hemisphere(u2);
      s.lobe = kBsdfDiffuseTransmission;
    }
    s.wo = s.wo * side;
    if (!is_finite(s.wo)) return v;
    s.pdf = pdf_with(wi, s.wo, k);
    if (!(s.pdf > 0) || !std::isfinite(s.pdf)) return v;
    s.weight = eval_with(si, wi, s.wo, k, base) * (1.0f / s.pdf);
    if (!s.weight.is_finite() || s.weight.is_black()) return v;
    v.sample = s;
    return v;
  }

  std::string to_string() const override {
    return "principledthin(" + describe_principled_common(p_.common) + ", eta=" + p_.eta->to_string() +
           describe_weight("diff_trans", p_.diff_trans) + ")";
  }

 private:
  Weights weights_at(const SurfaceInteraction& si) const {
    Weights k;
    k.roughness = p_.common.roughness->eval_float(si);
    k.anisotropic = p_.common.anisotropic.at(si);
    k.spec_trans = p_.common.spec_trans.at(si);
    k.diff_trans = 0.5f * p_.diff_trans.at(si);  // Mitsuba's range [0, 2] to a weight in [0, 1]
    k.eta = p_.eta->eval_float(si);
    return k;
  }

  static MicrofacetDistribution distribution_for(float roughness, float anisotropic) {
    const auto [ax, ay] = principled::ggx_alphas(roughness, anisotropic);
    return MicrofacetDistribution(ax, ay, true, MicrofacetType::Ggx);
  }
  static MicrofacetDistribution reflection_distribution(const Weights& k) {
    return distribution_for(k.roughness, k.anisotropic);
  }
  // A thin sheet's transmission is blurred less than its reflection (Burley 2015, Figure 15).
  static MicrofacetDistribution transmission_distribution(const Weights& k) {
    return distribution_for((0.65f * k.eta - 0.35f) * k.roughness, k.anisotropic);
  }

  LobeProbabilities probabilities(const Weights& k) const {
    LobeProbabilities p;
    if (p_.common.spec_trans.active) {
      p.spec_reflect = 0.5f * k.spec_trans * p_.rate_spec_reflect;
      p.spec_trans = 0.5f * k.spec_trans * p_.rate_spec_trans;
    }
    p.diffuse_reflect = p_.rate_diffuse_reflect * (1.0f - k.spec_trans) * (1.0f - k.diff_trans);
    if (p_.diff_trans.active) p.diffuse_trans = p_.rate_diffuse_trans * (1.0f - k.spec_trans) * k.diff_trans;
    const float total = p.spec_reflect + p.spec_trans + p.diffuse_reflect + p.diffuse_trans;
    if (!(total > 0)) return {};
    const float inv = 1.0f / total;
    p.spec_reflect *= inv;
    p.spec_trans *= inv;
    p.diffuse_reflect *= inv;
    p.diffuse_trans *= inv;
    return p;
  }

  // wi mirrored to the front, wo with it, and the half vector of wi and wo mirrored to wi's side.
  struct Frame {
    Vec3 wi, wo, h;
    bool valid = false;
  };
  static Frame thin_frame(Vec3 wi, Vec3 wo) {
    Frame f;
    const float side = std::signbit(wi.z) ? -1.0f : 1.0f;
    f.wi = wi * side;
    f.wo = wo * side;
    const Vec3 wo_r(f.wo.x, f.wo.y, std::fabs(f.wo.z));
    const Vec3 h = f.wi + wo_r;
    const float len = norm(h);
    if (!(len > 0) || !(f.wo.z != 0)) return f;
    f.h = h * (1.0f / len);
    f.valid = true;
    return f;
  }

  SampledSpectrum eval_with(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const Weights& k,
                            const SampledSpectrum& base) const {
    const Frame t = thin_frame(wi, wo);
    if (!t.valid) return {};
    const float cos_i = t.wi.z, cos_o = t.wo.z;
    const bool reflect = cos_o > 0;
    const Vec3 h = t.h;
    SampledSpectrum value;
    if (p_.common.spec_trans.active && k.spec_trans > 0) {
      const float wi_h = dot(t.wi, h);
      const float F = fresnel_dielectric(std::clamp(wi_h, -1.0f, 1.0f), k.eta).R;
      if (reflect && microfacet_reflects(h, t.wi, t.wo)) {
        const MicrofacetDistribution d = reflection_distribution(k);
        const float spec_tint = p_.common.spec_tint.at(si);
        SampledSpectrum F_thin(F * (1.0f - spec_tint));
        if (spec_tint > 0) {
          const SampledSpectrum c_tint = principled::tint_colour(base, p_.common.base_color->eval_float(si));
          const float w_s = principled::schlick_fresnel_weight(wi_h, k.eta);
          F_thin += principled::schlick_fresnel(c_tint * principled::schlick_r0(k.eta), w_s) * spec_tint;
        }
        value += F_thin * (k.spec_trans * d.D(h) * d.G(t.wi, t.wo, h) / (4.0f * cos_i));
      }
      if (!reflect && microfacet_refracts(h, t.wi, t.wo)) {
        const MicrofacetDistribution d = transmission_distribution(k);
        value += base * (k.spec_trans * (1.0f - F) * d.D(h) * d.G(t.wi, t.wo, h) / (4.0f * cos_i));
      }
    }
    if (reflect && k.spec_trans < 1 && k.diff_trans < 1) {
      const float cos_d = dot(h, t.wo);
      const float scale = (1.0f - k.spec_trans) * (1.0f - k.diff_trans);
      const float diffuse = principled::disney_diffuse(cos_i, cos_o, cos_d, k.roughness, p_.common.flatness.at(si));
      value += base * (scale * cos_o * kInvPi * diffuse);
      const float sheen = p_.common.sheen.at(si);
      if (sheen > 0) {
        const float sheen_tint = p_.common.sheen_tint.at(si);
        const SampledSpectrum c_sheen =
            sheen_tint > 0 ? principled::sheen_colour(sheen_tint, principled::tint_colour(base, p_.common.base_color->eval_float(si)))
                           : SampledSpectrum(1.0f);
        value += c_sheen * (sheen * scale * principled::schlick_weight(std::fabs(cos_d)) * cos_o);
      }
    }
    if (!reflect && p_.diff_trans.active && k.spec_trans < 1 && k.diff_trans > 0)
      value += base * ((1.0f - k.spec_trans) * k.diff_trans * kInvPi * std::fabs(cos_o));
    return value;
  }

  float pdf_with(Vec3 wi, Vec3 wo, const Weights& k) const {
    const Frame t = thin_frame(wi, wo);
    if (!t.valid) return 0.0f;
    const bool reflect = t.wo.z > 0;
    const LobeProbabilities p = probabilities(k);
    float pdf = 0.0f;
    if (p.spec_reflect > 0 || p.spec_trans > 0) {
      const Vec3 wo_r(t.wo.x, t.wo.y, std::fabs(t.wo.z));
      const float dh_dwo = 1.0f / (4.0f * std::fabs(dot(wo_r, t.h)));  // of the mirrored reflection
      if (reflect && microfacet_reflects(t.h, t.wi, t.wo))
        pdf += p.spec_reflect * reflection_distribution(k).pdf(t.wi, t.h) * dh_dwo;
      if (!reflect && microfacet_refracts(t.h, t.wi, t.wo))
        pdf += p.spec_trans * transmission_distribution(k).pdf(t.wi, t.h) * dh_dwo;
    }
    if (reflect) pdf += p.diffuse_reflect * warp::square_to_cosine_hemisphere_pdf(t.wo);
    else pdf += p.diffuse_trans * warp::square_to_cosine_hemisphere_pdf(-t.wo);
    return std::isfinite(pdf) ? pdf : 0.0f;
  }

  ThinParameters p_;
};

}  // namespace

std::unique_ptr<Bsdf> build_principledthin_bsdf(const SceneNode& node) {
  ThinParameters p;
  p.common = read_principled_common(node);
  p.diff_trans = read_principled_weight(node, "diff_trans", 2.0f);
  p.eta = float_texture(node, "eta", 1.5f, 0.0f, 10.0f);
  if (!(p.eta->min_value() > 0)) node.fail("eta", "the index of the sheet must be positive");
  p.rate_spec_reflect = read_sampling_rate(node, "specular_reflectance_sampling_rate");
  p.rate_spec_trans = read_sampling_rate(node, "specular_transmittance_sampling_rate");
  p.rate_diffuse_reflect = read_sampling_rate(node, "diffuse_reflectance_sampling_rate");
  p.rate_diffuse_trans = read_sampling_rate(node, "diffuse_transmittance_sampling_rate");
  return std::make_unique<PrincipledThinBsdf>(std::move(p));
}

Plugin<BsdfFactory> principledthin_plugin() {
  return {"principledthin",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> { return build_principledthin_bsdf(node); },
          "Disney's thin-surface BSDF as Mitsuba 3 has it: a two-sided sheet with diffuse, sheen, rough specular "
          "reflection and straight-through transmission.",
          principled_docs({
            {"spec_trans", "float, texture", "0", "in [0, 1]; diffuse (0) to specular (1) sheet"},
            {"diff_trans", "float, texture", "0", "in [0, 2]; diffuse reflection (0) to diffuse transmission (2)"},
            {"eta", "float, texture", "1.5", "index of the sheet, in (0, 10]"},
            {"specular_reflectance_sampling_rate", "float", "1", "≥ 0"},
            {"specular_transmittance_sampling_rate", "float", "1", "≥ 0"},
            {"diffuse_reflectance_sampling_rate", "float", "1", "≥ 0"},
            {"diffuse_transmittance_sampling_rate", "float", "1", "≥ 0"}})};
}

}  // namespace spectra
