#include <cmath>

#include "spectra/emitters/emitter.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/spectrum_property.h"

namespace spectra {

namespace {

class AreaEmitter final : public Emitter {
 public:
  AreaEmitter(std::shared_ptr<Spectrum> r, const Shape* s) : radiance_(std::move(r)), shape_(s) {}

  SampledSpectrum eval_surface(const SurfaceInteraction& si, Vec3 w_out,
                               const SampledWavelengths& w) const override {
    if (dot(si.n_geo, w_out) <= 0) return {};  // one-sided
    return radiance_->sample(w);
  }

  std::optional<EmitterSample> sample(Vec3 ref, Vec2 u, const SampledWavelengths& w) const override {
    auto s = shape_->sample_direction(ref, u);
    if (!s || !(s->pdf > 0)) return std::nullopt;
    const Vec3 d = s->p - ref;
    const float dist = norm(d);
    if (!(dist > 0)) return std::nullopt;
    EmitterSample e;
    e.wi = d / dist;
    e.p = s->p;
    e.dist = dist;
    e.pdf = s->pdf;
    if (dot(s->n, e.wi) >= 0) return std::nullopt;  // sees the back side
    e.radiance = radiance_->sample(w);
    return e;
  }

  float pdf(Vec3 ref, const SurfaceInteraction* on_light, Vec3) const override {
    return on_light ? shape_->pdf_direction(ref, *on_light) : 0.0f;
  }

  bool emits_particles() const override { return true; }

  // A point by area, then a cosine-weighted direction about its front normal: the weight
  // Le·cos θ / (pdf_A · cos θ/π) is Le·π/pdf_A, the same for every direction.
  std::optional<EmittedRay> sample_emission(Vec2 u_pos, Vec2 u_dir, const SampledWavelengths& w,
                                            const BoundingSphere&) const override {
    const ShapeSample s = shape_->sample_position(u_pos);
    const Vec3 local = warp::square_to_cosine_hemisphere(u_dir);
    if (!(s.pdf > 0) || !(local.z > 0)) return std::nullopt;
    EmittedRay e;
    e.p = s.p;
    e.n = s.n;
    SurfaceInteraction si;
    si.p = s.p;
    si.n_geo = s.n;
    e.ray = si.spawn(Frame(s.n).to_world(local));
    e.pdf_pos = s.pdf;
    e.pdf_dir = local.z * kInvPi;
    e.weight = radiance_->sample(w) * (kPi / s.pdf);
    return e;
  }

  std::optional<SampledSpectrum> uniform_radiance(const SampledWavelengths& w) const override {
    return radiance_->sample(w);
  }

  std::string to_string() const override { return "area(radiance=" + radiance_->to_string() + ")"; }

 private:
  std::shared_ptr<Spectrum> radiance_;
  const Shape* shape_;
};

}  // namespace

std::shared_ptr<Emitter> make_area_emitter(std::shared_ptr<Spectrum> radiance, const Shape* shape) {
  return std::make_shared<AreaEmitter>(std::move(radiance), shape);
}

Plugin<EmitterFactory> area_emitter_plugin() {
  return {"area",
          [](const SceneNode& node, const Shape* shape, BuildContext&) {
            if (!shape) node.fail("", "an area emitter must be nested in a shape");
            return make_area_emitter(illuminant_property(node, "radiance", 1.0f), shape);
          },
          "Uniform radiance from the front side of the shape it is nested in.",
          {{"radiance", "spectrum or rgb", "1", "emitted radiance, W·m⁻²·sr⁻¹·nm⁻¹ (rgb: times D65)"}}};
}

}  // namespace spectra
