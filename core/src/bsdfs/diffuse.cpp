#include "spectra/bsdfs/diffuse.h"

#include "bsdfs/one_pass_bsdf.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/spectrum_property.h"

namespace spectra {

namespace {

class DiffuseBsdf final : public OnePassBsdf {
 public:
  explicit DiffuseBsdf(std::shared_ptr<const Texture> r) : reflectance_(std::move(r)) {}
  unsigned flags() const override { return kBsdfDiffuseReflection; }

  SampledSpectrum eval(const SurfaceInteraction& si, Vec3 wi, Vec3 wo,
                       SampledWavelengths& w) const override {
    if (cos_theta(wi) <= 0 || cos_theta(wo) <= 0) return {};
    return reflectance_->eval(si, w) * (kInvPi * cos_theta(wo));
  }

  float pdf(const SurfaceInteraction&, Vec3 wi, Vec3 wo, const SampledWavelengths&) const override {
    if (cos_theta(wi) <= 0 || cos_theta(wo) <= 0) return 0.0f;
    return warp::square_to_cosine_hemisphere_pdf(wo);
  }

  // The reflectance is evaluated once for the light sample and the continuation.
  BsdfVertex eval_and_sample(const SurfaceInteraction& si, Vec3 wi, const Vec3* wo_light, float,
                             Vec2 u2, SampledWavelengths& w) const override {
    BsdfVertex v;
    if (cos_theta(wi) <= 0) return v;
    const SampledSpectrum rho = reflectance_->eval(si, w);
    if (wo_light && cos_theta(*wo_light) > 0) {
      v.f_light = rho * (kInvPi * cos_theta(*wo_light));
      v.pdf_light = warp::square_to_cosine_hemisphere_pdf(*wo_light);
    }
    BsdfSample s;
    s.wo = warp::square_to_cosine_hemisphere(u2);
    s.pdf = warp::square_to_cosine_hemisphere_pdf(s.wo);
    if (s.pdf > 0) {
      // f·cos/pdf = (ρ/π)·cos / (cos/π) = ρ.
      s.weight = rho;
      s.lobe = kBsdfDiffuseReflection;
      v.sample = s;
    }
    return v;
  }

  std::string to_string() const override {
    return "diffuse(reflectance=" + reflectance_->to_string() + ")";
  }

 private:
  std::shared_ptr<const Texture> reflectance_;
};

}  // namespace

std::unique_ptr<Bsdf> make_diffuse_bsdf(std::shared_ptr<const Texture> reflectance) {
  return std::make_unique<DiffuseBsdf>(std::move(reflectance));
}

std::unique_ptr<Bsdf> make_diffuse_bsdf(std::shared_ptr<Spectrum> reflectance) {
  return make_diffuse_bsdf(make_constant_texture(std::move(reflectance)));
}

Plugin<BsdfFactory> diffuse_plugin() {
  return {"diffuse",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> {
            return make_diffuse_bsdf(reflectance_texture(node, "reflectance", 0.5f));
          },
          "An ideal Lambertian reflector, one-sided as in Mitsuba 3.",
          {{"reflectance", "spectrum, rgb, float, texture", "0.5", "albedo ρ(λ), in [0, 1]"}}};
}

}  // namespace spectra
