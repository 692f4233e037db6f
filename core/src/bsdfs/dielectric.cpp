#include "spectra/bsdfs/dielectric.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <typeinfo>

#include "bsdfs/fresnel_for_each.h"
#include "bsdfs/ior_parameter.h"
#include "spectra/optics/fresnel.h"
#include "spectra/scene/scene_error.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

class DielectricBsdf final : public Bsdf {
 public:
  DielectricBsdf(std::shared_ptr<const IorSpectrum> int_ior, std::shared_ptr<const IorSpectrum> ext_ior,
                 std::shared_ptr<Spectrum> r, std::shared_ptr<Spectrum> t,
                 std::shared_ptr<const FresnelTerm> coating, std::shared_ptr<Spectrum> sigma_a)
      : int_(std::move(int_ior)), ext_(std::move(ext_ior)), reflectance_(std::move(r)),
        transmittance_(std::move(t)), coating_(std::move(coating)), sigma_a_(std::move(sigma_a)),
        dispersive_(int_->dispersive() || ext_->dispersive()) {
    // Any wavelength will do for a constant index; 550 nm is inside every validated range.
    if (!dispersive_) constant_eta_ = float(int_->eta(550.0) / ext_->eta(550.0));
    if (!int_->dispersive()) constant_int_ = float(int_->eta(550.0));
  }
  unsigned flags() const override { return kBsdfDeltaReflection | kBsdfDeltaTransmission; }
  const Spectrum* interior_sigma_a() const override { return sigma_a_.get(); }
  bool split_delta_lobes() const override { return coating_ != nullptr; }

  // Delta lobes have no density with respect to solid angle.
  SampledSpectrum eval(const SurfaceInteraction&, Vec3, Vec3, SampledWavelengths&) const override { return {}; }
  float pdf(const SurfaceInteraction&, Vec3, Vec3, const SampledWavelengths&) const override { return 0.0f; }

  std::optional<BsdfSample> sample(const SurfaceInteraction& si, Vec3 wi, float u1, Vec2,
                                   SampledWavelengths& w) const override {
    const float cos_i = std::clamp(cos_theta(wi), -1.0f, 1.0f);
    if (!std::isfinite(cos_i)) return std::nullopt;
    if (coating_) return sample_coated(si, wi, cos_i, u1, w);
    // The hero wavelength (index 0) decides the lobe and the direction; with a dispersive index
    // the others are dropped below, since each would refract (and reflect) differently.
    const float eta_hero = dispersive_ ? relative_eta(w.lambda_nm(0)) : constant_eta_;
    const DielectricFresnel<float> f = fresnel_dielectric(cos_i, eta_hero);
    const float R = std::clamp(f.R, 0.0f, 1.0f);

    BsdfSample s;
    const bool reflect = u1 < R;
    if (reflect) {
      s.wo = Vec3{-wi.x, -wi.y, wi.z};
      s.pdf = R;
      s.lobe = kBsdfDeltaReflection;
      s.eta = 1.0f;
    } else {
      // Snell's law in the local frame: tangential components scale by n_i/n_t = 1/η_ti, the
      // normal component is fresnel's signed cos θt (on the far side of the interface).
      const float inv = 1.0f / f.eta_ti;
      s.wo = normalize(Vec3{-wi.x * inv, -wi.y * inv, f.cos_theta_t});
      s.pdf = 1.0f - R;
      s.lobe = kBsdfDeltaTransmission;
      s.eta = f.eta_ti;
    }
    if (!(s.pdf > 0) || !is_finite(s.wo)) return std::nullopt;

    if (!dispersive_) {
      // Same R at every wavelength: F / pdf = 1 for either lobe.
      s.weight = reflect ? reflectance_->sample(w) : transmittance_->sample(w) * (1.0f / (f.eta_ti * f.eta_ti));
      return s;
    }
    w.terminate_secondary();
    const SampledSpectrum factor = reflect ? reflectance_->sample(w) : transmittance_->sample(w);
    s.weight = SampledSpectrum(0.0f);
    s.weight[0] = reflect ? factor[0] : factor[0] / (f.eta_ti * f.eta_ti);
    return s;
  }

  // Under a coating, both lobes from one evaluation of the term.
  DeltaLobes sample_delta_lobes(const SurfaceInteraction& si, Vec3 wi, Vec2 u2, const SampledWavelengths& w) const override {
    if (!coating_) return Bsdf::sample_delta_lobes(si, wi, u2, w);
    DeltaLobes d;
    d.reflection_w = d.transmission_w = w;
    const float cos_i = std::clamp(cos_theta(wi), -1.0f, 1.0f);
    if (!std::isfinite(cos_i)) return d;
    coated_lobes(wi, cos_i, coating_->eval(cos_i, substrate_eta(w), SampledSpectrum(0.0f), w, si), d);
    return d;
  }

  // The coated points evaluate their terms together (for_each_fresnel).
  void sample_for_each(const Bsdf* const* points, int n, const SurfaceInteraction& si, Vec3 wi, float u1, Vec2 u2,
                       const SampledWavelengths& w, std::optional<BsdfSample>* out,
                       SampledWavelengths* out_w) const override {
    coated_for_each(points, n, si, wi, w, [&](int k, const DielectricBsdf* b, float cos_i, const FresnelRT* f) {
      out_w[k] = w;
      if (!b) out[k] = points[k]->sample(si, wi, u1, u2, out_w[k]);
      else out[k] = f ? b->coated_lobe(wi, cos_i, *f, u1, out_w[k]) : std::nullopt;
    });
  }

  void sample_delta_lobes_for_each(const Bsdf* const* points, int n, const SurfaceInteraction& si, Vec3 wi, Vec2 u2,
                                   const SampledWavelengths& w, DeltaLobes* out) const override {
    coated_for_each(points, n, si, wi, w, [&](int k, const DielectricBsdf* b, float cos_i, const FresnelRT* f) {
      if (!b) {
        out[k] = points[k]->sample_delta_lobes(si, wi, u2, w);
        return;
      }
      DeltaLobes& d = out[k];
      d = DeltaLobes();
      d.reflection_w = d.transmission_w = w;
      if (f) b->coated_lobes(wi, cos_i, *f, d);
    });
  }

  std::string to_string() const override {
    return "dielectric(int_ior=" + int_->to_string() + ", ext_ior=" + ext_->to_string() +
           ", specular_reflectance=" + reflectance_->to_string() +
           ", specular_transmittance=" + transmittance_->to_string() +
           (coating_ ? ", coating=" + coating_->to_string() : std::string()) +
           (sigma_a_ ? ", sigma_a=" + sigma_a_->to_string() : std::string()) + ")";
  }

 private:
  // A coating (fresnel_term.h) gives R(λ) and T(λ) at every hero wavelength. The directions are
  // still the bare interface's (n sin θ is conserved through parallel layers), so the hero
  // wavelength's Snell direction serves all wavelengths unless the index is dispersive. The lobe
  // is chosen by reflect_probability (a defensive mixture of the mean R and T) and each wavelength carries
  // R(λ)/P or T(λ)/(1 − P). Only a refraction through a dispersive index terminates the secondary
  // wavelengths: reflection leaves in the mirror direction at every wavelength, so it keeps all
  // four even then (a dispersive film over a constant-index base never terminates).
  std::optional<BsdfSample> sample_coated(const SurfaceInteraction& si, Vec3 wi, float cos_i, float u1,
                                          SampledWavelengths& w) const {
    return coated_lobe(wi, cos_i, coating_->eval(cos_i, substrate_eta(w), SampledSpectrum(0.0f), w, si), u1, w);
  }

  SampledSpectrum substrate_eta(const SampledWavelengths& w) const {
    return int_->dispersive() ? sample_eta(*int_, w) : SampledSpectrum(constant_int_);
  }

  // The lobe u1 picks, from the coating's R and T at cos_i.
  std::optional<BsdfSample> coated_lobe(Vec3 wi, float cos_i, FresnelRT f, float u1, SampledWavelengths& w) const {
    const float eta_hero = dispersive_ ? relative_eta(w.lambda_nm(0)) : constant_eta_;
    const DielectricFresnel<float> bare = fresnel_dielectric(cos_i, eta_hero);
    // Beyond the critical angle nothing crosses; the term agrees up to round-off, which must not
    // open a transmission lobe with no direction.
    if (bare.cos_theta_t == 0) f.T = SampledSpectrum(0.0f);
    const float p_reflect = reflect_probability(f, w);
    if (p_reflect < 0) return std::nullopt;

    BsdfSample s;
    if (u1 < p_reflect) {
      s.wo = Vec3{-wi.x, -wi.y, wi.z};
      s.pdf = p_reflect;
      s.lobe = kBsdfDeltaReflection;
      s.eta = 1.0f;
      s.weight = f.R * reflectance_->sample(w) * (1.0f / p_reflect);
      return s;
    }
    const float inv = 1.0f / bare.eta_ti;
    s.wo = normalize(Vec3{-wi.x * inv, -wi.y * inv, bare.cos_theta_t});
    s.pdf = 1.0f - p_reflect;
    s.lobe = kBsdfDeltaTransmission;
    s.eta = bare.eta_ti;
    if (!(s.pdf > 0) || !is_finite(s.wo)) return std::nullopt;
    const float scale = 1.0f / (s.pdf * bare.eta_ti * bare.eta_ti);
    s.weight = f.T * transmittance_->sample(w) * scale;
    if (dispersive_) {
      w.terminate_secondary();
      for (int i = 1; i < kNumWavelengths; ++i) s.weight[i] = 0.0f;
    }
    return s;
  }

  // Both slots of DeltaLobes from one R and T.
  void coated_lobes(Vec3 wi, float cos_i, const FresnelRT& f, DeltaLobes& d) const {
    d.reflection = coated_lobe(wi, cos_i, f, DeltaLobes::kReflectionU, d.reflection_w);
    d.transmission = coated_lobe(wi, cos_i, f, DeltaLobes::kTransmissionU, d.transmission_w);
  }

  // The coated dielectrics among `points` evaluate their terms at wi together: visit(k, b, cos_i,
  // f) with b the point's BSDF (null when it is not a coated dielectric: the caller makes its own
  // call) and f its R and T (null where wi is not a direction).
  template <class Visit>
  static void coated_for_each(const Bsdf* const* points, int n, const SurfaceInteraction& si, Vec3 wi,
                              const SampledWavelengths& w, Visit&& visit) {
    const float cos_i = std::clamp(cos_theta(wi), -1.0f, 1.0f);
    const auto coated = [&](int k) -> const DielectricBsdf* {
      if (typeid(*points[k]) != typeid(DielectricBsdf)) return nullptr;
      const auto* b = static_cast<const DielectricBsdf*>(points[k]);
      return b->coating_ ? b : nullptr;
    };
    for_each_fresnel(
        n, si,
        [&](int k, FresnelQuery& q) {
          const DielectricBsdf* b = coated(k);
          if (!b || !std::isfinite(cos_i)) return false;
          q.term = b->coating_.get();
          q.cos_theta_i = cos_i;
          q.n_substrate = b->substrate_eta(w);
          q.k_substrate = SampledSpectrum(0.0f);
          q.w = w;
          return true;
        },
        [&](int k, const FresnelRT* f) { visit(k, coated(k), cos_i, f); });
  }

  float relative_eta(float lambda_nm) const { return float(int_->eta(lambda_nm) / ext_->eta(lambda_nm)); }

  std::shared_ptr<const IorSpectrum> int_, ext_;
  std::shared_ptr<Spectrum> reflectance_, transmittance_;
  std::shared_ptr<const FresnelTerm> coating_;  // null: the bare interface
  std::shared_ptr<Spectrum> sigma_a_;           // null: a clear interior
  bool dispersive_;
  float constant_eta_ = 1.0f;
  float constant_int_ = 1.0f;  // int_ior when it is not dispersive (the coated path's substrate)
};

}  // namespace

std::unique_ptr<Bsdf> make_dielectric_bsdf(std::shared_ptr<const IorSpectrum> int_ior,
                                           std::shared_ptr<const IorSpectrum> ext_ior,
                                           std::shared_ptr<Spectrum> specular_reflectance,
                                           std::shared_ptr<Spectrum> specular_transmittance,
                                           std::shared_ptr<const FresnelTerm> coating,
                                           std::shared_ptr<Spectrum> sigma_a) {
  if (coating) ext_ior = coating->ambient_ior();
  if (!int_ior || !ext_ior) throw std::invalid_argument("dielectric: int_ior and ext_ior are required");
  if (!specular_reflectance) specular_reflectance = make_uniform_spectrum(1.0f);
  if (!specular_transmittance) specular_transmittance = make_uniform_spectrum(1.0f);
  if (sigma_a) {
    float lo = 0, hi = 0;
    for (float l = kLambdaMinNm; l <= kLambdaMaxNm; l += 1) {
      const float v = sigma_a->eval(l);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    const float top = std::max(hi, sigma_a->max_value());
    if (!(lo >= 0) || !std::isfinite(top))
      throw std::invalid_argument("dielectric: sigma_a must be finite and non-negative over 360-830 nm (min " +
                                  std::to_string(lo) + ", max " + std::to_string(top) + ")");
    // An interior that absorbs nothing costs nothing per segment.
    if (!(top > 0)) sigma_a = nullptr;
  }
  return std::make_unique<DielectricBsdf>(std::move(int_ior), std::move(ext_ior), std::move(specular_reflectance),
                                          std::move(specular_transmittance), std::move(coating), std::move(sigma_a));
}

std::unique_ptr<Bsdf> build_dielectric_bsdf(const SceneNode& node, std::shared_ptr<const FresnelTerm> coating) {
  // Mitsuba 3's defaults: BK7 inside (1.5046), air outside (1.000277).
  auto int_ior = ior_parameter(node, "int_ior", 1.5046);
  auto ext_ior = ext_ior_parameter(node, coating != nullptr, 1.000277);
  auto r = reflectance_property(node, "specular_reflectance", 1.0f);
  auto t = reflectance_property(node, "specular_transmittance", 1.0f);
  auto sigma_a = unbounded_property(node, "sigma_a", 0.0f);
  // What make_dielectric_bsdf refuses beyond the readers above is the absorption.
  return node.with_parameter("sigma_a", [&] {
    return make_dielectric_bsdf(std::move(int_ior), std::move(ext_ior), std::move(r), std::move(t), std::move(coating),
                                std::move(sigma_a));
  });
}

Plugin<BsdfFactory> dielectric_plugin() {
  return {"dielectric",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> {
            return build_dielectric_bsdf(node);
          },
          "A smooth dielectric interface, dispersive if its index is; an absorbing interior with sigma_a.",
          [] {
            std::vector<ParameterDoc> p = dielectric_interface_docs("factor on refraction, in [0, 1]");
            p.push_back({"sigma_a", "spectrum, rgb, float", "0",
                         "absorption coefficient of the interior per unit scene length, ≥ 0 (our extension)"});
            return p;
          }()};
}

}  // namespace spectra
