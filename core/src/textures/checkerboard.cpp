#include "spectra/textures/checkerboard.h"

#include <cmath>
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/spectrum_property.h"

namespace spectra {

namespace {

class CheckerboardTexture final : public Texture {
 public:
  CheckerboardTexture(std::shared_ptr<const Texture> c0, std::shared_ptr<const Texture> c1, UvTransform t, bool swapped)
      : color0_(std::move(c0)), color1_(std::move(c1)), to_uv_(t), swapped_(swapped) {}

  SampledSpectrum eval(const SurfaceInteraction& si, const SampledWavelengths& w) const override {
    return pick(si).eval(si, w);
  }
  float eval_float(const SurfaceInteraction& si) const override { return pick(si).eval_float(si); }
  float min_value() const override { return std::min(color0_->min_value(), color1_->min_value()); }
  float max_value() const override { return std::max(color0_->max_value(), color1_->max_value()); }
  std::string to_string() const override {
    return "checkerboard(color0=" + color0_->to_string() + ", color1=" + color1_->to_string() + ")";
  }

 private:
  const Texture& pick(const SurfaceInteraction& si) const {
    const Vec2 uv = to_uv_.apply(si.uv);
    const bool upper_u = uv.x - std::floor(uv.x) > 0.5f;
    const bool upper_v = uv.y - std::floor(uv.y) > 0.5f;
    // A NaN uv (degenerate mesh data) compares false on both axes and shows color0.
    return (upper_u == upper_v) != swapped_ ? *color0_ : *color1_;
  }

  std::shared_ptr<const Texture> color0_, color1_;
  UvTransform to_uv_;
  bool swapped_;  // the float role's squares (checkerboard.h)
};

}  // namespace

std::shared_ptr<const Texture> make_checkerboard_texture(std::shared_ptr<const Texture> color0,
                                                         std::shared_ptr<const Texture> color1,
                                                         UvTransform to_uv, bool float_squares_swapped) {
  return std::make_shared<CheckerboardTexture>(std::move(color0), std::move(color1), to_uv, float_squares_swapped);
}

Plugin<TextureFactory> checkerboard_texture_plugin() {
  return {"checkerboard",
          [](const SceneNode& node, TextureRole role) {
            auto color = [&](const char* name, float def) -> std::shared_ptr<const Texture> {
              if (role == TextureRole::Illuminant) {
                auto texture = illuminant_texture_or_null(node, name);
                return texture ? texture : make_constant_texture(illuminant_property(node, name, def));
              }
              return role == TextureRole::Reflectance ? reflectance_texture(node, name, def)
                                                      : float_texture(node, name, def);
            };
            auto color0 = color("color0", 0.4f), color1 = color("color1", 0.2f);
            return make_checkerboard_texture(std::move(color0), std::move(color1),
                                             UvTransform::from_transform(node.get_transform("to_uv")),
                                             role == TextureRole::Float);
          },
          "Two values in alternating squares of the (u, v) unit square split in 2 × 2.",
          {{"color0", "spectrum, rgb, float, texture", "0.4", "value on the squares of (0, 0)"},
           {"color1", "spectrum, rgb, float, texture", "0.2", "value on the other squares"},
           {"to_uv", "transform", "none", "map of (u, v); z row/col dropped"}}};
}

}  // namespace spectra
