#include "spectra/bsdfs/twosided.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

Vec3 flip_z(Vec3 v) { return {v.x, v.y, -v.z}; }

class TwosidedBsdf final : public Bsdf {
 public:
  TwosidedBsdf(std::shared_ptr<const Bsdf> f, std::shared_ptr<const Bsdf> b)
      : front_(std::move(f)), back_(std::move(b)) {}
  unsigned flags() const override { return front_->flags() | back_->flags(); }

  SampledSpectrum eval(const SurfaceInteraction& si, Vec3 wi, Vec3 wo,
                       SampledWavelengths& w) const override {
    if (cos_theta(wi) > 0) return front_->eval(si, wi, wo, w);
    return back_->eval(si, flip_z(wi), flip_z(wo), w);
  }
  float pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const SampledWavelengths& w) const override {
    if (cos_theta(wi) > 0) return front_->pdf(si, wi, wo, w);
    return back_->pdf(si, flip_z(wi), flip_z(wo), w);
  }
  std::optional<BsdfSample> sample(const SurfaceInteraction& si, Vec3 wi, float u1, Vec2 u2,
                                   SampledWavelengths& w) const override {
    if (cos_theta(wi) > 0) return front_->sample(si, wi, u1, u2, w);
    auto s = back_->sample(si, flip_z(wi), u1, u2, w);
    if (s) s->wo = flip_z(s->wo);
    return s;
  }
  BsdfVertex eval_and_sample(const SurfaceInteraction& si, Vec3 wi, const Vec3* wo_light, float u1,
                             Vec2 u2, SampledWavelengths& w) const override {
    if (cos_theta(wi) > 0) return front_->eval_and_sample(si, wi, wo_light, u1, u2, w);
    const Vec3 flipped_light = wo_light ? flip_z(*wo_light) : Vec3();
    BsdfVertex v = back_->eval_and_sample(si, flip_z(wi), wo_light ? &flipped_light : nullptr, u1, u2, w);
    if (v.sample) v.sample->wo = flip_z(v.sample->wo);
    return v;
  }
  std::string to_string() const override {
    return "twosided(" + front_->to_string() + (front_ == back_ ? "" : ", " + back_->to_string()) + ")";
  }

 private:
  std::shared_ptr<const Bsdf> front_, back_;
};

}  // namespace

std::unique_ptr<Bsdf> make_twosided_bsdf(std::shared_ptr<const Bsdf> front,
                                         std::shared_ptr<const Bsdf> back) {
  if (!back) back = front;
  return std::make_unique<TwosidedBsdf>(std::move(front), std::move(back));
}

Plugin<BsdfFactory> twosided_plugin() {
  return {"twosided",
          [](const SceneNode& node, BuildContext& context) -> std::shared_ptr<const Bsdf> {
            const auto children = node.children_of("bsdf");
            if (children.empty() || children.size() > 2) node.fail("", "needs one or two nested bsdfs");
            auto front = context.bsdf(*children[0]);
            auto back = children.size() == 2 ? context.bsdf(*children[1]) : front;
            return make_twosided_bsdf(front, back);
          },
          "The nested BSDF on both sides (directions mirrored to the front); a second nested BSDF is the back side.",
          {{"(child)", "bsdf", "required", "the front side, and the back if it is the only one"}, {"(child)", "bsdf", "none", "the back side"}}};
}

}  // namespace spectra
