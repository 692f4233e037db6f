#include "spectra/bsdfs/roughplastic.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "bsdfs/microfacet_parameter.h"
#include "bsdfs/one_pass_bsdf.h"
#include "bsdfs/plastic_parameters.h"
#include "bsdfs/rough_coating.h"
#include "spectra/bsdfs/plastic.h"
#include "spectra/optics/fresnel.h"
#include "spectra/scene/scene_error.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

// Gauss–Legendre nodes and weights on [0, 1]: the roots of P_n found by Newton's method from
// the Chebyshev-like guess cos(π (i + 3/4) / (n + 1/2)), with P_n and P_n' from the three-term
// recurrence (Abramowitz & Stegun 22.7.10, 25.4.29); weights 2 / ((1 − x²) P_n'(x)²), halved.
void gauss_legendre_unit(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.resize(size_t(n));
  weights.resize(size_t(n));
  for (int i = 0; i < n; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5)), derivative = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1);
      const double step = p1 / derivative;
      x -= step;
      if (std::fabs(step) < 1e-15) break;
    }
    nodes[size_t(i)] = 0.5 * (1 - x);
    weights[size_t(i)] = 1.0 / ((1 - x * x) * derivative * derivative);
  }
}

Vec3 reflect(Vec3 wi, Vec3 m) { return m * (2.0f * dot(wi, m)) - wi; }

// E_m[...] over the visible normals from wi by the tensor Gauss–Legendre rule on the unit square
// of the distribution's visible-normal sampler (roughplastic.h): transmittance (1 − F) G1(wt) or
// reflectance F G1(wr).
double directional_albedo(const MicrofacetDistribution& d, Vec3 wi, float eta, bool transmission,
                          const std::vector<double>& nodes, const std::vector<double>& weights) {
  double sum = 0;
  for (size_t a = 0; a < nodes.size(); ++a) {
    for (size_t b = 0; b < nodes.size(); ++b) {
      const Vec3 m = d.sample(wi, Vec2(float(nodes[a]), float(nodes[b])));
      const float wi_m = dot(wi, m);
      if (!(wi_m > 0) || !(m.z > 0)) continue;
      const DielectricFresnel<float> f = fresnel_dielectric(std::min(wi_m, 1.0f), eta);
      double value = 0;
      if (transmission) {
        if (f.cos_theta_t == 0) continue;  // total internal reflection
        const float inv = 1.0f / f.eta_ti;
        const Vec3 wt = normalize(m * (wi_m * inv + f.cos_theta_t) - wi * inv);
        if (!(wt.z < 0)) continue;
        value = (1.0 - f.R) * d.G1(wt, m);
      } else {
        const Vec3 wr = reflect(wi, m);
        if (!(wr.z > 0)) continue;
        value = f.R * d.G1(wr, m);
      }
      sum += value * weights[a] * weights[b];
    }
  }
  return sum;
}

class RoughPlasticBsdf final : public OnePassBsdf {
 public:
  RoughPlasticBsdf(float eta, const MicrofacetDistribution& d, std::shared_ptr<const Texture> diffuse,
                   std::shared_ptr<const Texture> specular, bool nonlinear)
      : eta_(eta), inv_eta2_(1.0f / (eta * eta)), distr_(d), coating_(precompute_rough_coating(d, eta)),
        diffuse_(std::move(diffuse)), specular_(std::move(specular)), nonlinear_(nonlinear) {}

  unsigned flags() const override { return kBsdfGlossyReflection | kBsdfDiffuseReflection; }

  SampledSpectrum eval(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, SampledWavelengths& w) const override {
    if (!(cos_theta(wi) > 0) || !(cos_theta(wo) > 0)) return {};
    return eval_with(si, wi, wo, diffuse_->eval(si, w), specular_value(si, w));
  }

  float pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const SampledWavelengths&) const override {
    if (!(cos_theta(wi) > 0) || !(cos_theta(wo) > 0)) return 0.0f;
    const float p_glossy = glossy_probability(si, wi);
    if (!(p_glossy >= 0)) return 0.0f;
    return pdf_with(wi, wo, p_glossy);
  }

  // The textures and the lobe probability are evaluated once for the light sample and the
  // continuation.
  BsdfVertex eval_and_sample(const SurfaceInteraction& si, Vec3 wi, const Vec3* wo_light, float u1, Vec2 u2,
                             SampledWavelengths& w) const override {
    BsdfVertex v;
    if (!(cos_theta(wi) > 0)) return v;
    const float p_glossy = glossy_probability(si, wi);
    if (!(p_glossy >= 0)) return v;
    const SampledSpectrum rho = diffuse_->eval(si, w), spec = specular_value(si, w);
    if (wo_light && cos_theta(*wo_light) > 0) {
      v.f_light = eval_with(si, wi, *wo_light, rho, spec);
      v.pdf_light = pdf_with(wi, *wo_light, p_glossy);
    }
    BsdfSample s;
    if (u1 < p_glossy) {
      s.wo = reflect(wi, distr_.sample(wi, u2));
      s.lobe = kBsdfGlossyReflection;
    } else {
      s.wo = warp::square_to_cosine_hemisphere(u2);
      s.lobe = kBsdfDiffuseReflection;
    }
    if (!(cos_theta(s.wo) > 0) || !is_finite(s.wo)) return v;
    s.pdf = pdf_with(wi, s.wo, p_glossy);
    if (!(s.pdf > 0)) return v;
    s.weight = eval_with(si, wi, s.wo, rho, spec) * (1.0f / s.pdf);
    if (!s.weight.is_finite()) return v;
    v.sample = s;
    return v;
  }

  std::string to_string() const override {
    std::ostringstream s;
    s << "roughplastic(eta=" << eta_ << ", " << distr_.to_string() << ", internal_reflectance="
      << coating_.internal_reflectance << ", nonlinear=" << (nonlinear_ ? "true" : "false")
      << ", diffuse_reflectance=" << diffuse_->to_string()
      << ", specular_reflectance=" << (specular_ ? specular_->to_string() : std::string("1")) << ")";
    return s.str();
  }

 private:
  SampledSpectrum specular_value(const SurfaceInteraction& si, const SampledWavelengths& w) const {
    return specular_ ? specular_->eval(si, w) : SampledSpectrum(1.0f);
  }

  // Mitsuba's lobe choice (roughplastic.h); negative when neither lobe can carry light.
  float glossy_probability(const SurfaceInteraction& si, Vec3 wi) const {
    const float t_i = coating_.transmittance(cos_theta(wi));
    const float d = std::max(0.0f, diffuse_->eval_float(si));
    const float s = specular_ ? std::max(0.0f, specular_->eval_float(si)) : 1.0f;
    const float weight = d + s > 0 ? s / (d + s) : 0.5f;
    const float p_s = (1.0f - t_i) * weight, p_d = t_i * (1.0f - weight);
    if (!(p_s + p_d > 0)) return -1.0f;
    return p_s / (p_s + p_d);
  }

  // Both directions above the surface.
  float pdf_with(Vec3 wi, Vec3 wo, float p_glossy) const {
    float p = (1.0f - p_glossy) * warp::square_to_cosine_hemisphere_pdf(wo);
    const Vec3 h = normalize(wi + wo);
    const float wo_h = dot(wo, h);
    if (p_glossy > 0 && wo_h > 0) p += p_glossy * distr_.pdf(wi, h) / (4.0f * wo_h);
    return p;
  }

  SampledSpectrum eval_with(const SurfaceInteraction&, Vec3 wi, Vec3 wo, const SampledSpectrum& rho,
                            const SampledSpectrum& spec) const {
    const float cos_i = cos_theta(wi), cos_o = cos_theta(wo);
    const Vec3 h = normalize(wi + wo);
    const float wi_h = dot(wi, h);
    float glossy = 0.0f;
    if (wi_h > 0) {
      const float F = fresnel_dielectric(std::min(wi_h, 1.0f), eta_).R;
      glossy = F * distr_.D(h) * distr_.G(wi, wo, h) / (4.0f * cos_i);
    }
    const SampledSpectrum denominator = nonlinear_ ? SampledSpectrum(1.0f) - rho * coating_.internal_reflectance
                                                   : SampledSpectrum(1.0f - coating_.internal_reflectance);
    const float t = coating_.transmittance(cos_i) * coating_.transmittance(cos_o);
    return spec * glossy + rho.safe_div(denominator) * (inv_eta2_ * t * kInvPi * cos_o);
  }

  float eta_, inv_eta2_;
  MicrofacetDistribution distr_;
  RoughCoating coating_;
  std::shared_ptr<const Texture> diffuse_, specular_;  // specular_ may be null (a factor of 1)
  bool nonlinear_;
};

}  // namespace

float RoughCoating::transmittance(float cos_theta) const {
  const float x = std::clamp(cos_theta, 0.0f, 1.0f) * float(kResolution - 1);
  const int i = std::min(int(x), kResolution - 2);
  const float t = x - float(i);
  return (1.0f - t) * external_transmittance[size_t(i)] + t * external_transmittance[size_t(i + 1)];
}

RoughCoating precompute_rough_coating(const MicrofacetDistribution& distribution, float eta) {
  // The tables always integrate over visible normals, whatever the lobe samples (roughplastic.h).
  const MicrofacetDistribution d(distribution.alpha_u(), distribution.alpha_v(), true, distribution.type());
  // Mitsuba's resolutions: from outside (η > 1) the integrand is smooth; from inside the critical
  // angle puts a kink in it.
  const auto nodes_for = [](float eta_i) { return eta_i > 1 ? 32 : 128; };
  std::vector<double> outer_nodes, outer_weights, inner_nodes, inner_weights;
  gauss_legendre_unit(nodes_for(eta), outer_nodes, outer_weights);
  gauss_legendre_unit(nodes_for(1.0f / eta), inner_nodes, inner_weights);
  RoughCoating c;
  double internal = 0;
  for (int j = 0; j < RoughCoating::kResolution; ++j) {
    const float mu = std::max(1e-6f, float(j) / float(RoughCoating::kResolution - 1));
    const Vec3 wi(std::sqrt(1.0f - mu * mu), 0.0f, mu);
    c.external_transmittance[size_t(j)] =
        float(std::clamp(directional_albedo(d, wi, eta, true, outer_nodes, outer_weights), 0.0, 1.0));
    const double r = std::clamp(directional_albedo(d, wi, 1.0f / eta, false, inner_nodes, inner_weights), 0.0, 1.0);
    c.internal_albedo[size_t(j)] = float(r);
    internal += mu * r;
  }
  c.internal_reflectance = float(std::clamp(2.0 * internal / RoughCoating::kResolution, 0.0, 1.0));
  return c;
}

std::unique_ptr<Bsdf> make_roughplastic_bsdf(float eta, const MicrofacetDistribution& distribution,
                                             std::shared_ptr<const Texture> diffuse_reflectance,
                                             std::shared_ptr<const Texture> specular_reflectance, bool nonlinear) {
  if (!(eta >= kPlasticMinEta && eta <= kPlasticMaxEta) || eta == 1.0f) {
    std::ostringstream s;
    s << "roughplastic: eta (int_ior / ext_ior) must be in [" << kPlasticMinEta << ", " << kPlasticMaxEta
      << "] and differ from 1, got " << eta;
    throw std::invalid_argument(s.str());
  }
  if (!distribution.is_isotropic())
    throw std::invalid_argument("roughplastic: anisotropic roughness (alpha_u != alpha_v) is not supported, as in Mitsuba 3");
  if (!diffuse_reflectance) throw std::invalid_argument("roughplastic: diffuse_reflectance is required");
  return std::make_unique<RoughPlasticBsdf>(eta, distribution, std::move(diffuse_reflectance),
                                            std::move(specular_reflectance), nonlinear);
}

std::unique_ptr<Bsdf> build_roughplastic_bsdf(const SceneNode& node) {
  const PlasticParameters p = read_plastic_parameters(node);
  const MicrofacetDistribution distribution = microfacet_parameter(node, /*anisotropic=*/false);
  return node.with_parameter(p.eta_parameter, [&] {
    return make_roughplastic_bsdf(p.eta, distribution, p.diffuse_reflectance, p.specular_reflectance, p.nonlinear);
  });
}

Plugin<BsdfFactory> roughplastic_plugin() {
  return {"roughplastic",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> {
            return build_roughplastic_bsdf(node);
          },
          "A rough dielectric coating over a Lambertian base, as Mitsuba 3 (isotropic roughness only).",
          [] {
            std::vector<ParameterDoc> p = {{"diffuse_reflectance", "spectrum, rgb, float, texture", "0.5", "base albedo ρ(λ), in [0, 1]"},
           {"specular_reflectance", "spectrum, rgb, float, texture", "1", "factor on the coating's reflection, in [0, 1] (not physical, as Mitsuba)"},
           {"int_ior", "float or string", "polypropylene (1.49)", "coating index; a number or a Mitsuba name (not dispersive)"},
           {"ext_ior", "float or string", "air (1.000277)", "exterior index, same forms"},
           {"nonlinear", "boolean", "false", "internal scattering with ρ: 1 − ρ R_int instead of 1 − R_int"}};
            for (ParameterDoc& d : microfacet_parameter_docs(false)) p.push_back(d);
            return p;
          }()};
}

}  // namespace spectra
