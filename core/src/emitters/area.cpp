#include <cmath>

#include "spectra/emitters/emitter.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/spectrum_property.h"

namespace spectra {

namespace {

// The radiance of the whole surface: one spectrum.
struct UniformRadiance {
  std::shared_ptr<Spectrum> spectrum;
  SampledSpectrum at(const SurfaceInteraction&, const SampledWavelengths& w) const { return spectrum->sample(w); }
  SampledSpectrum at(const Shape&, const ShapeSample&, const SampledWavelengths& w, Vec2* = nullptr) const {
    return spectrum->sample(w);
  }
  std::optional<SampledSpectrum> uniform(const SampledWavelengths& w) const { return spectrum->sample(w); }
  std::string to_string() const { return spectrum->to_string(); }
};

// A radiance texture, looked up at the uv of the point hit or drawn.
struct TexturedRadiance {
  std::shared_ptr<const Texture> texture;
  SampledSpectrum at(const SurfaceInteraction& si, const SampledWavelengths& w) const { return texture->eval(si, w); }
  SampledSpectrum at(const Shape& shape, const ShapeSample& s, const SampledWavelengths& w, Vec2* uv = nullptr) const {
    SurfaceInteraction si;
    shape.surface_at(s, si);
    if (uv) *uv = si.uv;
    return texture->eval(si, w);
  }
  std::optional<SampledSpectrum> uniform(const SampledWavelengths&) const { return std::nullopt; }
  std::string to_string() const { return texture->to_string(); }
};

// Points are drawn by the shape's own sampling, uniform over its area (or its solid angle) as in
// Mitsuba, textured or not.
template <class Radiance>
class AreaEmitter final : public Emitter {
 public:
  AreaEmitter(Radiance r, const Shape* s) : radiance_(std::move(r)), shape_(s) {}

  SampledSpectrum eval_surface(const SurfaceInteraction& si, Vec3 w_out,
                               const SampledWavelengths& w) const override {
    if (dot(si.n_geo, w_out) <= 0) return {};  // one-sided
    return radiance_.at(si, w);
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
    e.radiance = radiance_.at(*shape_, *s, w);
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
    e.weight = radiance_.at(*shape_, s, w, &e.uv) * (kPi / s.pdf);
    return e;
  }

  std::optional<SampledSpectrum> uniform_radiance(const SampledWavelengths& w) const override {
    return radiance_.uniform(w);
  }

  std::string to_string() const override { return "area(radiance=" + radiance_.to_string() + ")"; }

 private:
  Radiance radiance_;
  const Shape* shape_;
};

}  // namespace

std::shared_ptr<Emitter> make_area_emitter(std::shared_ptr<Spectrum> radiance, const Shape* shape) {
  return std::make_shared<AreaEmitter<UniformRadiance>>(UniformRadiance{std::move(radiance)}, shape);
}

std::shared_ptr<Emitter> make_textured_area_emitter(std::shared_ptr<const Texture> radiance, const Shape* shape) {
  return std::make_shared<AreaEmitter<TexturedRadiance>>(TexturedRadiance{std::move(radiance)}, shape);
}

Plugin<EmitterFactory> area_emitter_plugin() {
  return {"area",
          [](const SceneNode& node, const Shape* shape, BuildContext&) {
            if (!shape) node.fail("", "an area emitter must be nested in a shape");
            if (auto texture = illuminant_texture_or_null(node, "radiance")) return make_textured_area_emitter(texture, shape);
            return make_area_emitter(illuminant_property(node, "radiance", 1.0f), shape);
          },
          "Radiance from the front side of the shape it is nested in, uniform or a texture over its (u, v).",
          {{"radiance", "spectrum, rgb or texture", "1", "emitted radiance, W·m⁻²·sr⁻¹·nm⁻¹ (rgb and RGB texels: times D65)"}}};
}

}  // namespace spectra
