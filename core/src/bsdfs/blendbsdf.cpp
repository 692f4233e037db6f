// `blendbsdf`: Mitsuba 3's linear blend of two BSDFs (src/bsdfs/blendbsdf.cpp),
// f = (1 − w) f₀ + w f₁, with the weight w in [0, 1] a float or a texture over the surface.
//
// Sampling picks the first BSDF with probability 1 − w and the second with w (u1 rescaled to
// [0, 1) for the one picked). A smooth sample is then weighted by the blend itself,
// f(wo) / ((1 − w) p₀(wo) + w p₁(wo)), so that its pdf is the one pdf() returns and the path
// integrator's MIS weights against light samples stay consistent (Mitsuba returns the picked
// BSDF's own weight and pdf). A delta sample keeps the picked BSDF's weight: the blend's expected
// delta contribution is Σ P_c · weight_c, as it should be.
#include <algorithm>
#include <cmath>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/textures/texture.h"

namespace spectra {

namespace {

class BlendBsdf final : public Bsdf {
 public:
  BlendBsdf(std::shared_ptr<const Texture> weight, std::shared_ptr<const Bsdf> first, std::shared_ptr<const Bsdf> second)
      : weight_(std::move(weight)), bsdf_{std::move(first), std::move(second)} {}

  unsigned flags() const override { return bsdf_[0]->flags() | bsdf_[1]->flags(); }

  SampledSpectrum eval(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, SampledWavelengths& w) const override {
    const float b = weight_at(si);
    SampledSpectrum f;
    if (b < 1) f += bsdf_[0]->eval(si, wi, wo, w) * (1 - b);
    if (b > 0) f += bsdf_[1]->eval(si, wi, wo, w) * b;
    return f;
  }

  float pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const SampledWavelengths& w) const override {
    const float b = weight_at(si);
    float p = 0;
    if (b < 1) p += (1 - b) * bsdf_[0]->pdf(si, wi, wo, w);
    if (b > 0) p += b * bsdf_[1]->pdf(si, wi, wo, w);
    return p;
  }

  std::optional<BsdfSample> sample(const SurfaceInteraction& si, Vec3 wi, float u1, Vec2 u2,
                                   SampledWavelengths& w) const override {
    const float b = weight_at(si);
    // The second BSDF for u1 < b, as Mitsuba's split.
    const int pick = u1 < b ? 1 : 0;
    const float chance = pick ? b : 1 - b;
    if (!(chance > 0)) return std::nullopt;
    const float u = std::min(pick ? u1 / b : (u1 - b) / (1 - b), 1.0f - 0x1p-24f);
    std::optional<BsdfSample> s = bsdf_[pick]->sample(si, wi, u, u2, w);
    if (!s) return s;
    if (s->lobe & kBsdfDelta) {
      s->pdf *= chance;
      return s;
    }
    const float p = pdf(si, wi, s->wo, w);
    if (!(p > 0)) return std::nullopt;
    s->weight = eval(si, wi, s->wo, w) * (1.0f / p);
    s->pdf = p;
    return s;
  }

  std::string to_string() const override {
    return "blendbsdf(weight=" + weight_->to_string() + ", " + bsdf_[0]->to_string() + ", " + bsdf_[1]->to_string() +
           ")";
  }

 private:
  float weight_at(const SurfaceInteraction& si) const { return std::clamp(weight_->eval_float(si), 0.0f, 1.0f); }

  std::shared_ptr<const Texture> weight_;
  std::shared_ptr<const Bsdf> bsdf_[2];
};

}  // namespace

Plugin<BsdfFactory> blendbsdf_plugin() {
  return {"blendbsdf",
          [](const SceneNode& node, BuildContext& context) -> std::shared_ptr<const Bsdf> {
            const auto children = node.children_of("bsdf");
            if (children.size() != 2)
              node.fail("", "needs exactly two nested bsdfs, got " + std::to_string(children.size()));
            if (!node.has("weight") && !node.child_named("weight"))
              node.fail("weight", "is required: the blend weight in [0, 1] (0 gives the first bsdf, 1 the second)");
            auto weight = unit_weight_texture(node, "weight", 0.5f);
            return std::make_shared<BlendBsdf>(std::move(weight), context.bsdf(*children[0]), context.bsdf(*children[1]));
          },
          "A linear blend of two BSDFs, (1 − weight) · first + weight · second.",
          {{"weight", "float or texture", "required",
            "blend weight in [0, 1]: 0 is the first bsdf, 1 the second (a mesh_attribute is clamped to it)"},
           {"(child)", "bsdf", "required", "the first bsdf"},
           {"(child)", "bsdf", "required", "the second bsdf"}}};
}

}  // namespace spectra
