// `mask`: Mitsuba 3's opacity mask (src/bsdfs/mask.cpp). With probability `opacity` (a float or
// texture in [0, 1]) a path meets the nested BSDF; otherwise it passes straight through (a delta
// transmission along −wi of weight 1, Mitsuba's null lobe). eval and pdf are the nested ones
// times the opacity. A sampled nested direction carries the nested f/p with pdf opacity·p, the
// pdf that pdf() gives, so MIS against light samples stays consistent (Mitsuba returns the
// nested pdf unscaled). Shadow rays are stopped by the surface, as Mitsuba's `path` stops them.
#include <algorithm>
#include <cmath>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/textures/texture.h"

namespace spectra {

namespace {

class MaskBsdf final : public Bsdf {
 public:
  MaskBsdf(std::shared_ptr<const Texture> opacity, std::shared_ptr<const Bsdf> nested)
      : opacity_(std::move(opacity)), nested_(std::move(nested)) {}

  unsigned flags() const override { return nested_->flags() | kBsdfDeltaTransmission; }

  SampledSpectrum eval(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, SampledWavelengths& w) const override {
    const float a = opacity_at(si);
    return a > 0 ? nested_->eval(si, wi, wo, w) * a : SampledSpectrum();
  }

  float pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const SampledWavelengths& w) const override {
    const float a = opacity_at(si);
    return a > 0 ? nested_->pdf(si, wi, wo, w) * a : 0.0f;
  }

  std::optional<BsdfSample> sample(const SurfaceInteraction& si, Vec3 wi, float u1, Vec2 u2,
                                   SampledWavelengths& w) const override {
    const float a = opacity_at(si);
    if (!(u1 < a)) {
      BsdfSample pass;
      pass.wo = -wi;
      pass.weight = SampledSpectrum(1.0f);
      pass.pdf = 1 - a;
      pass.lobe = kBsdfDeltaTransmission;
      pass.eta = 1;
      return pass;
    }
    std::optional<BsdfSample> s = nested_->sample(si, wi, std::min(u1 / a, 1.0f - 0x1p-24f), u2, w);
    if (s) s->pdf *= a;
    return s;
  }

  std::string to_string() const override {
    return "mask(opacity=" + opacity_->to_string() + ", " + nested_->to_string() + ")";
  }

 private:
  float opacity_at(const SurfaceInteraction& si) const { return std::clamp(opacity_->eval_float(si), 0.0f, 1.0f); }

  std::shared_ptr<const Texture> opacity_;
  std::shared_ptr<const Bsdf> nested_;
};

}  // namespace

Plugin<BsdfFactory> mask_plugin() {
  return {"mask",
          [](const SceneNode& node, BuildContext& context) -> std::shared_ptr<const Bsdf> {
            const auto bsdfs = node.children_of("bsdf");
            if (bsdfs.size() != 1) node.fail("", "needs exactly one nested bsdf, got " + std::to_string(bsdfs.size()));
            auto opacity = unit_weight_texture(node, "opacity", 0.5f);
            return std::make_shared<MaskBsdf>(std::move(opacity), context.bsdf(*bsdfs[0]));
          },
          "The nested BSDF where the surface is opaque; elsewhere paths pass straight through.",
          {{"opacity", "float or texture", "0.5", "in [0, 1]: 1 is the nested bsdf, 0 lets every path through"},
           {"(child)", "bsdf", "required", "the bsdf of the opaque part"}}};
}

}  // namespace spectra
