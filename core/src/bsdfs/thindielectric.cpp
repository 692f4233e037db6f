#include "spectra/bsdfs/thindielectric.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bsdfs/ior_parameter.h"
#include "spectra/optics/fresnel.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

float thin_slab_reflectance(float abs_cos_theta_i, float eta) {
  const float R = std::clamp(fresnel_dielectric(std::min(abs_cos_theta_i, 1.0f), eta).R, 0.0f, 1.0f);
  // R + T²R/(1 − R²) = 2R/(1 + R); the closed form has no 0/0 at grazing incidence (R = 1).
  return 2.0f * R / (1.0f + R);
}

namespace {

class ThinDielectricBsdf final : public Bsdf {
 public:
  ThinDielectricBsdf(std::shared_ptr<const IorSpectrum> int_ior, std::shared_ptr<const IorSpectrum> ext_ior,
                     std::shared_ptr<Spectrum> r, std::shared_ptr<Spectrum> t)
      : int_(std::move(int_ior)), ext_(std::move(ext_ior)), reflectance_(std::move(r)),
        transmittance_(std::move(t)), dispersive_(int_->dispersive() || ext_->dispersive()) {
    // Any wavelength will do for a constant index; 550 nm is inside every validated range.
    if (!dispersive_) constant_eta_ = float(int_->eta(550.0) / ext_->eta(550.0));
  }
  unsigned flags() const override { return kBsdfDeltaReflection | kBsdfDeltaTransmission; }

  SampledSpectrum eval(const SurfaceInteraction&, Vec3, Vec3, SampledWavelengths&) const override { return {}; }
  float pdf(const SurfaceInteraction&, Vec3, Vec3, const SampledWavelengths&) const override { return 0.0f; }

  std::optional<BsdfSample> sample(const SurfaceInteraction&, Vec3 wi, float u1, Vec2,
                                   SampledWavelengths& w) const override {
    const float abs_cos = std::abs(cos_theta(wi));
    if (!std::isfinite(abs_cos)) return std::nullopt;

    // R'(λ) per hero wavelength; the lobe probability P is their mean over the wavelengths still
    // alive (pdf > 0), so each weight R'/P or (1 − R')/(1 − P) stays ≤ N.
    SampledSpectrum R(0.0f);
    float P = 0;
    if (!dispersive_) {
      R = SampledSpectrum(thin_slab_reflectance(abs_cos, constant_eta_));
      P = R[0];
    } else {
      int live = 0;
      for (int i = 0; i < kNumWavelengths; ++i) {
        R[i] = thin_slab_reflectance(abs_cos, relative_eta(w.lambda_nm(i)));
        if (w.pdf(i) > 0) {
          P += R[i];
          ++live;
        }
      }
      P = live ? P / float(live) : R[0];
    }

    BsdfSample s;
    const bool reflect = u1 < P;
    if (reflect) {
      s.wo = Vec3{-wi.x, -wi.y, wi.z};
      s.pdf = P;
      s.lobe = kBsdfDeltaReflection;
    } else {
      // Straight through: the two parallel interfaces cancel each other's refraction.
      s.wo = -wi;
      s.pdf = 1.0f - P;
      s.lobe = kBsdfDeltaTransmission;
    }
    s.eta = 1.0f;
    if (!(s.pdf > 0)) return std::nullopt;
    if (reflect) {
      s.weight = reflectance_->sample(w);
      if (dispersive_) s.weight *= R * (1.0f / P);
    } else {
      s.weight = transmittance_->sample(w);
      if (dispersive_) s.weight *= (SampledSpectrum(1.0f) - R) * (1.0f / s.pdf);
    }
    return s;
  }

  std::string to_string() const override {
    return "thindielectric(int_ior=" + int_->to_string() + ", ext_ior=" + ext_->to_string() +
           ", specular_reflectance=" + reflectance_->to_string() +
           ", specular_transmittance=" + transmittance_->to_string() + ")";
  }

 private:
  float relative_eta(float lambda_nm) const { return float(int_->eta(lambda_nm) / ext_->eta(lambda_nm)); }

  std::shared_ptr<const IorSpectrum> int_, ext_;
  std::shared_ptr<Spectrum> reflectance_, transmittance_;
  bool dispersive_;
  float constant_eta_ = 1.0f;
};

}  // namespace

std::unique_ptr<Bsdf> make_thindielectric_bsdf(std::shared_ptr<const IorSpectrum> int_ior,
                                               std::shared_ptr<const IorSpectrum> ext_ior,
                                               std::shared_ptr<Spectrum> specular_reflectance,
                                               std::shared_ptr<Spectrum> specular_transmittance) {
  if (!int_ior || !ext_ior) throw std::invalid_argument("thindielectric: int_ior and ext_ior are required");
  if (!specular_reflectance) specular_reflectance = make_uniform_spectrum(1.0f);
  if (!specular_transmittance) specular_transmittance = make_uniform_spectrum(1.0f);
  return std::make_unique<ThinDielectricBsdf>(std::move(int_ior), std::move(ext_ior),
                                              std::move(specular_reflectance), std::move(specular_transmittance));
}

std::unique_ptr<Bsdf> build_thindielectric_bsdf(const SceneNode& node) {
  // Mitsuba 3's defaults, as for `dielectric`: BK7 (1.5046) in air (1.000277).
  auto int_ior = ior_parameter(node, "int_ior", 1.5046);
  auto ext_ior = ior_parameter(node, "ext_ior", 1.000277);
  return make_thindielectric_bsdf(std::move(int_ior), std::move(ext_ior),
                                  reflectance_property(node, "specular_reflectance", 1.0f),
                                  reflectance_property(node, "specular_transmittance", 1.0f));
}

Plugin<BsdfFactory> thindielectric_plugin() {
  return {"thindielectric",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> {
            return build_thindielectric_bsdf(node);
          },
          "A thin slab (a window pane): the sum of its internal reflections, no refraction of the ray.",
          dielectric_interface_docs("factor on transmission, in [0, 1]; a band-pass filter with a tabulated spectrum")};
}

}  // namespace spectra
