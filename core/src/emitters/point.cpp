#include <cmath>

#include "emitters/point_light_sample.h"
#include "spectra/emitters/emitter.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/spectrum_property.h"

namespace spectra {

namespace {

// An isotropic point light: radiant intensity I (W·sr⁻¹·nm⁻¹) in every direction, so the
// irradiance at distance r facing it is I / r². A delta light: only next-event estimation
// can find it.
class PointEmitter final : public Emitter {
 public:
  PointEmitter(std::shared_ptr<Spectrum> intensity, Vec3 position)
      : intensity_(std::move(intensity)), position_(position) {}

  std::optional<EmitterSample> sample(Vec3 ref, Vec2, const SampledWavelengths& w) const override {
    float inv_dist2 = 0;
    std::optional<EmitterSample> e = point_light_sample(position_, ref, &inv_dist2);
    // A delta distribution: pdf 1 and radiance I / r², so that f·L/pdf is the contribution.
    if (e) e->radiance = intensity_->sample(w) * inv_dist2;
    return e;
  }

  float pdf(Vec3, const SurfaceInteraction*, Vec3) const override { return 0.0f; }

  bool emits_particles() const override { return true; }

  // A delta position and a uniform direction: the weight is I / (1/4π).
  std::optional<EmittedRay> sample_emission(Vec2, Vec2 u_dir, const SampledWavelengths& w,
                                            const BoundingSphere&) const override {
    EmittedRay e;
    e.p = e.ray.o = position_;
    e.ray.d = warp::square_to_uniform_sphere(u_dir);
    e.pdf_pos = 1.0f;
    e.pdf_dir = warp::square_to_uniform_sphere_pdf();
    e.delta_position = true;
    e.weight = intensity_->sample(w) * (1.0f / e.pdf_dir);
    return e;
  }

  std::string to_string() const override { return "point(intensity=" + intensity_->to_string() + ")"; }

 private:
  std::shared_ptr<Spectrum> intensity_;
  Vec3 position_;
};

}  // namespace

std::shared_ptr<Emitter> make_point_emitter(std::shared_ptr<Spectrum> intensity, Vec3 position) {
  return std::make_shared<PointEmitter>(std::move(intensity), position);
}

Plugin<EmitterFactory> point_emitter_plugin() {
  return {"point",
          [](const SceneNode& node, const Shape* shape, BuildContext&) {
            if (shape) node.fail("", "a point emitter cannot be attached to a shape");
            // Mitsuba takes `position`, or places the light at to_world's origin.
            Vec3 position = node.get_transform("to_world").apply_point(Vec3(0, 0, 0));
            if (node.has("position")) position = node.get_point("position", position);
            if (!is_finite(position)) node.fail("", "position must be finite");
            return make_point_emitter(illuminant_property(node, "intensity", 1.0f), position);
          },
          "An isotropic point light (Mitsuba 3's parameters).",
          {{"intensity", "spectrum or rgb", "1", "radiant intensity, W·sr⁻¹·nm⁻¹ (rgb: times D65)"},
           {"position", "point", "origin of to_world", "where the light is"},
           {"to_world", "transform", "identity", "places the light at its origin when position is not given"}}};
}

}  // namespace spectra
