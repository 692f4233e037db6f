#include "spectra/bsdfs/plastic.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bsdfs/one_pass_bsdf.h"
#include "bsdfs/plastic_parameters.h"
#include "spectra/optics/fresnel.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

double fresnel_diffuse_reflectance(double eta) {
  if (eta < 1.0) return -1.4399 * eta * eta + 0.7099 * eta + 0.6681 + 0.0636 / eta;
  const double x = 1.0 / eta;
  return 0.919317 + x * (-3.4793 + x * (6.75335 + x * (-7.80989 + x * (4.98554 + x * -1.36881))));
}

namespace {

class PlasticBsdf final : public OnePassBsdf {
 public:
  PlasticBsdf(float eta, std::shared_ptr<const Texture> d, std::shared_ptr<const Texture> s, bool nonlinear)
      : eta_(eta), inv_eta2_(1.0f / (eta * eta)), fdr_int_(float(fresnel_diffuse_reflectance(1.0 / eta))),
        diffuse_(std::move(d)), specular_(std::move(s)), nonlinear_(nonlinear) {}

  unsigned flags() const override { return kBsdfDeltaReflection | kBsdfDiffuseReflection; }

  SampledSpectrum eval(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, SampledWavelengths& w) const override {
    if (!(cos_theta(wi) > 0) || !(cos_theta(wo) > 0)) return {};
    return diffuse_value(diffuse_->eval(si, w), fresnel(cos_theta(wi)), wo);
  }

  float pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const SampledWavelengths&) const override {
    if (!(cos_theta(wi) > 0) || !(cos_theta(wo) > 0)) return 0.0f;
    return (1.0f - specular_probability(si, fresnel(cos_theta(wi)))) *
           warp::square_to_cosine_hemisphere_pdf(wo);
  }

  // F(θi), the lobe probability and the base albedo are computed once for the light sample and
  // the continuation.
  BsdfVertex eval_and_sample(const SurfaceInteraction& si, Vec3 wi, const Vec3* wo_light, float u1, Vec2 u2,
                             SampledWavelengths& w) const override {
    BsdfVertex v;
    if (!(cos_theta(wi) > 0)) return v;
    const float f_i = fresnel(cos_theta(wi));
    const float p_specular = specular_probability(si, f_i);
    if (!(p_specular >= 0)) return v;  // a black material: nothing to sample
    const SampledSpectrum rho = diffuse_->eval(si, w);
    if (wo_light && cos_theta(*wo_light) > 0) {
      v.f_light = diffuse_value(rho, f_i, *wo_light);
      v.pdf_light = (1.0f - p_specular) * warp::square_to_cosine_hemisphere_pdf(*wo_light);
    }
    BsdfSample s;
    if (u1 < p_specular) {
      s.wo = Vec3{-wi.x, -wi.y, wi.z};
      s.pdf = p_specular;
      s.lobe = kBsdfDeltaReflection;
      s.weight = SampledSpectrum(f_i / p_specular);
      if (specular_) s.weight *= specular_->eval(si, w);
    } else {
      s.wo = warp::square_to_cosine_hemisphere(u2);
      s.pdf = (1.0f - p_specular) * warp::square_to_cosine_hemisphere_pdf(s.wo);
      s.lobe = kBsdfDiffuseReflection;
      if (!(s.pdf > 0)) return v;
      s.weight = diffuse_value(rho, f_i, s.wo) * (1.0f / s.pdf);
    }
    v.sample = s;
    return v;
  }

  std::string to_string() const override {
    std::ostringstream s;
    s << "plastic(eta=" << eta_ << ", fdr_int=" << fdr_int_ << ", nonlinear=" << (nonlinear_ ? "true" : "false")
      << ", diffuse_reflectance=" << diffuse_->to_string()
      << ", specular_reflectance=" << (specular_ ? specular_->to_string() : std::string("1")) << ")";
    return s.str();
  }

 private:
  float fresnel(float cos_theta_i) const {
    return std::clamp(fresnel_dielectric(std::min(cos_theta_i, 1.0f), eta_).R, 0.0f, 1.0f);
  }

  // The lobe choice of Mitsuba's plastic, with the reflectances' luminance at the hit standing in
  // for their means (plastic.h). Negative when neither lobe can carry light.
  float specular_probability(const SurfaceInteraction& si, float f_i) const {
    const float d = std::max(0.0f, diffuse_->eval_float(si));
    const float s = specular_ ? std::max(0.0f, specular_->eval_float(si)) : 1.0f;
    const float weight = d + s > 0 ? s / (d + s) : 0.5f;
    const float p_s = f_i * weight, p_d = (1.0f - f_i) * (1.0f - weight);
    if (!(p_s + p_d > 0)) return -1.0f;
    return p_s / (p_s + p_d);
  }

  // f·cos θo of the internally scattered light (plastic.h), with wo above the surface.
  SampledSpectrum diffuse_value(SampledSpectrum rho, float f_i, Vec3 wo) const {
    const float f_o = fresnel(cos_theta(wo));
    const SampledSpectrum denominator =
        nonlinear_ ? SampledSpectrum(1.0f) - rho * fdr_int_ : SampledSpectrum(1.0f - fdr_int_);
    return rho.safe_div(denominator) * (inv_eta2_ * (1.0f - f_i) * (1.0f - f_o) * kInvPi * cos_theta(wo));
  }

  float eta_, inv_eta2_, fdr_int_;
  std::shared_ptr<const Texture> diffuse_, specular_;  // specular_ may be null (a factor of 1)
  bool nonlinear_;
};

}  // namespace

std::unique_ptr<Bsdf> make_plastic_bsdf(float eta, std::shared_ptr<const Texture> diffuse_reflectance,
                                        std::shared_ptr<const Texture> specular_reflectance, bool nonlinear) {
  if (!(eta >= kPlasticMinEta && eta <= kPlasticMaxEta)) {
    std::ostringstream s;
    s << "plastic: eta (int_ior / ext_ior) must be in [" << kPlasticMinEta << ", " << kPlasticMaxEta << "], got "
      << eta;
    throw std::invalid_argument(s.str());
  }
  if (!diffuse_reflectance) throw std::invalid_argument("plastic: diffuse_reflectance is required");
  return std::make_unique<PlasticBsdf>(eta, std::move(diffuse_reflectance), std::move(specular_reflectance),
                                       nonlinear);
}

std::unique_ptr<Bsdf> build_plastic_bsdf(const SceneNode& node) {
  const PlasticParameters p = read_plastic_parameters(node);
  return node.with_parameter(p.eta_parameter, [&] {
    return make_plastic_bsdf(p.eta, p.diffuse_reflectance, p.specular_reflectance, p.nonlinear);
  });
}

Plugin<BsdfFactory> plastic_plugin() {
  return {"plastic",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> {
            return build_plastic_bsdf(node);
          },
          "A smooth dielectric coating over a Lambertian base, as Mitsuba 3.",
          {{"diffuse_reflectance", "spectrum, rgb, float, texture", "0.5", "base albedo ρ(λ), in [0, 1]"},
           {"specular_reflectance", "spectrum, rgb, float, texture", "1", "factor on the coating's reflection, in [0, 1] (not physical, as Mitsuba)"},
           {"int_ior", "float or string", "polypropylene (1.49)", "coating index; a number or a Mitsuba name (not dispersive)"},
           {"ext_ior", "float or string", "air (1.000277)", "exterior index, same forms"},
           {"nonlinear", "boolean", "false", "internal scattering with ρ: 1 − ρ R_int instead of 1 − R_int"}}};
}

}  // namespace spectra
