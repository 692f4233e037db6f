// `bumpmap`: Mitsuba 3's bump mapping (src/bsdfs/bumpmap.cpp). A height texture h (a float, any
// name) displaces the surface along its shading normal n by scale·h, which tilts the normal the
// nested BSDF sees. With g = scale·(∂h/∂u, ∂h/∂v) (Texture::eval_float_gradient) and the surface's
// ∂p/∂u, ∂p/∂v (Shape::uv_derivatives):
//   ∂p'/∂u = ∂p/∂u + n (g_u − n·∂p/∂u),  ∂p'/∂v = ∂p/∂v + n (g_v − n·∂p/∂v),
//   n' = normalize(∂p'/∂u × ∂p'/∂v), turned to the side of the geometric normal,
//   s' = ∂p'/∂u made orthogonal to n', t' = n' × s'.
// The nested BSDF is evaluated and sampled in that frame. As in Mitsuba, a direction on the
// other side of the tilted surface than of the true one carries nothing (the two cosines must
// agree in sign), so light does not leak through the surface.
#include <cmath>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/shapes/shape.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/textures/texture.h"

namespace spectra {

namespace {

class BumpMapBsdf final : public Bsdf {
 public:
  BumpMapBsdf(std::shared_ptr<const Texture> height, float scale, std::shared_ptr<const Bsdf> nested)
      : height_(std::move(height)), scale_(scale), nested_(std::move(nested)) {}

  unsigned flags() const override { return nested_->flags(); }

  SampledSpectrum eval(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, SampledWavelengths& w) const override {
    const Bumped b = bumped(si);
    const Vec3 wo_b = b.local(si, wo);
    if (!(cos_theta(wo_b) * cos_theta(wo) > 0)) return {};
    return nested_->eval(b.si, b.local(si, wi), wo_b, w);
  }

  float pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, const SampledWavelengths& w) const override {
    const Bumped b = bumped(si);
    const Vec3 wo_b = b.local(si, wo);
    if (!(cos_theta(wo_b) * cos_theta(wo) > 0)) return 0.0f;
    return nested_->pdf(b.si, b.local(si, wi), wo_b, w);
  }

  std::optional<BsdfSample> sample(const SurfaceInteraction& si, Vec3 wi, float u1, Vec2 u2,
                                   SampledWavelengths& w) const override {
    const Bumped b = bumped(si);
    std::optional<BsdfSample> s = nested_->sample(b.si, b.local(si, wi), u1, u2, w);
    if (!s) return s;
    const Vec3 wo = si.shading.to_local(b.si.shading.to_world(s->wo));
    if (!(cos_theta(wo) * cos_theta(s->wo) > 0)) return std::nullopt;
    s->wo = wo;
    return s;
  }

  // One frame for all three, as the path integrator asks them together.
  BsdfVertex eval_and_sample(const SurfaceInteraction& si, Vec3 wi, const Vec3* wo_light, float u1, Vec2 u2,
                             SampledWavelengths& w) const override {
    const Bumped b = bumped(si);
    const Vec3 light_b = wo_light ? b.local(si, *wo_light) : Vec3();
    const bool light_ok = wo_light && cos_theta(light_b) * cos_theta(*wo_light) > 0;
    BsdfVertex v = nested_->eval_and_sample(b.si, b.local(si, wi), light_ok ? &light_b : nullptr, u1, u2, w);
    if (v.sample) {
      const Vec3 wo = si.shading.to_local(b.si.shading.to_world(v.sample->wo));
      if (cos_theta(wo) * cos_theta(v.sample->wo) > 0) v.sample->wo = wo;
      else v.sample.reset();
    }
    return v;
  }

  std::string to_string() const override {
    return "bumpmap(" + height_->to_string() + ", scale " + std::to_string(scale_) + ", " + nested_->to_string() + ")";
  }

 private:
  struct Bumped {
    SurfaceInteraction si;  // the hit with the tilted shading frame
    // A direction of `original`'s shading frame in the tilted one.
    Vec3 local(const SurfaceInteraction& original, Vec3 v) const {
      return si.shading.to_local(original.shading.to_world(v));
    }
  };

  Bumped bumped(const SurfaceInteraction& si) const {
    Bumped b{si};
    Vec3 dp_du, dp_dv;
    // The scene builder refuses shapes without the derivatives (scene_builder.cpp); a point
    // that has none anyway keeps its normal.
    if (!si.shape || !si.shape->uv_derivatives(si, dp_du, dp_dv)) return b;
    const Vec2 g = height_->eval_float_gradient(si) * scale_;
    const Vec3 n = si.shading.n;
    const Vec3 du = dp_du + n * (g.x - dot(n, dp_du)), dv = dp_dv + n * (g.y - dot(n, dp_dv));
    Vec3 nb = cross(du, dv);
    const float len = norm(nb);
    if (!(len > 0) || !std::isfinite(len)) return b;
    nb = nb / len;
    if (dot(si.n_geo, nb) < 0) nb = -nb;
    const Vec3 s = du - nb * dot(nb, du);
    const float s_len = norm(s);
    b.si.shading = s_len > 0 && std::isfinite(s_len) ? Frame(s / s_len, cross(nb, s / s_len), nb) : Frame(nb);
    return b;
  }

  std::shared_ptr<const Texture> height_;
  float scale_;
  std::shared_ptr<const Bsdf> nested_;
};

}  // namespace

Plugin<BsdfFactory> bumpmap_plugin() {
  return {"bumpmap",
          [](const SceneNode& node, BuildContext& context) -> std::shared_ptr<const Bsdf> {
            const auto bsdfs = node.children_of("bsdf");
            const auto textures = node.children_of("texture");
            if (bsdfs.size() != 1) node.fail("", "needs exactly one nested bsdf, got " + std::to_string(bsdfs.size()));
            if (textures.size() != 1)
              node.fail("", "needs exactly one nested height texture, got " + std::to_string(textures.size()));
            const double scale = node.get_float("scale", 1.0);
            if (!std::isfinite(scale)) node.fail("scale", "must be finite");
            if (textures[0]->name.empty())
              node.fail("", "its height texture needs a name (<texture name=\"height\" ...>)");
            auto height = float_texture(node, textures[0]->name, 0.0f);
            return std::make_shared<BumpMapBsdf>(std::move(height), float(scale), context.bsdf(*bsdfs[0]));
          },
          "The nested BSDF with its shading normal tilted by a height texture (bump mapping).",
          {{"(child)", "texture", "required", "the height, as a float (a grey or raw bitmap); any name"},
           {"scale", "float", "1", "multiplies the height"},
           {"(child)", "bsdf", "required", "the BSDF whose normal is tilted"}}};
}

}  // namespace spectra
