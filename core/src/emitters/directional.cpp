// `directional`: Mitsuba 3's infinitely distant light. Every point receives irradiance E(λ)
// (W·m⁻²·nm⁻¹, on a surface facing it) from one direction, so a surface of BSDF f sends
// f · E · |cos θ| towards the viewer, and the light itself is never seen. A delta light: only
// next-event estimation can find it, and it is not in the one-emitter MIS with BSDF sampling.
// Its particles start on the disk of the scene's bounding radius that faces the light, so that
// they cover every ray of its direction that meets the scene: power E·πR² in all.
#include <cmath>
#include <limits>

#include "spectra/emitters/emitted_ray.h"
#include "spectra/emitters/emitter.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/spectrum_property.h"

namespace spectra {

namespace {

class DirectionalEmitter final : public Emitter {
 public:
  DirectionalEmitter(std::shared_ptr<Spectrum> irradiance, Vec3 direction)
      : irradiance_(std::move(irradiance)), towards_light_(-normalize(direction)) {}

  std::optional<EmitterSample> sample(Vec3 ref, Vec2, const SampledWavelengths& w) const override {
    EmitterSample e;
    e.wi = towards_light_;
    e.dist = std::numeric_limits<float>::infinity();  // the shadow ray runs to the scene's end
    e.p = ref + towards_light_ * 1e30f;
    // A delta distribution in direction: pdf 1 and "radiance" E, so that f·E·|cos|/pdf is the
    // contribution, as for a point light's I/r².
    e.pdf = 1.0f;
    e.is_delta = true;
    e.radiance = irradiance_->sample(w);
    return e;
  }

  float pdf(Vec3, const SurfaceInteraction*, Vec3) const override { return 0.0f; }

  bool emits_particles() const override { return true; }

  std::optional<EmittedRay> sample_emission(Vec2 u_pos, Vec2 u_dir, const SampledWavelengths& w,
                                            const BoundingSphere& scene) const override {
    std::optional<EmittedRay> e = emit_from_environment(sample(scene.center, u_dir, w), u_pos, scene);
    if (e) e->delta_direction = true;
    return e;
  }

  // The same irradiance reaches every point.
  std::optional<SampledSpectrum> uniform_radiance(const SampledWavelengths& w) const override {
    return irradiance_->sample(w);
  }

  std::string to_string() const override { return "directional(irradiance=" + irradiance_->to_string() + ")"; }

 private:
  std::shared_ptr<Spectrum> irradiance_;
  Vec3 towards_light_;
};

}  // namespace

std::shared_ptr<Emitter> make_directional_emitter(std::shared_ptr<Spectrum> irradiance, Vec3 direction) {
  return std::make_shared<DirectionalEmitter>(std::move(irradiance), direction);
}

Plugin<EmitterFactory> directional_emitter_plugin() {
  return {"directional",
          [](const SceneNode& node, const Shape* shape, BuildContext&) {
            if (shape) node.fail("", "a directional emitter cannot be attached to a shape");
            // Mitsuba takes `direction`, or the +z axis of to_world, and refuses both at once.
            if (node.has("direction") && node.has("to_world"))
              node.fail("direction", "give either direction or to_world, not both (as Mitsuba 3)");
            Vec3 direction = node.get_transform("to_world").apply_vector(Vec3(0, 0, 1));
            if (node.has("direction")) direction = node.get_point("direction", direction);
            if (!is_finite(direction) || !(norm(direction) > 0))
              node.fail(node.has("direction") ? "direction" : "to_world", "the direction must be finite and nonzero");
            return make_directional_emitter(illuminant_property(node, "irradiance", 1.0f), direction);
          },
          "A light infinitely far away: irradiance from one direction (Mitsuba 3's parameters).",
          {{"irradiance", "spectrum or rgb", "1", "irradiance on a surface facing the light, W·m⁻²·nm⁻¹ (rgb: times D65)"},
           {"direction", "vector", "+z of to_world", "the direction the light travels in"},
           {"to_world", "transform", "identity", "orients the light along its +z when direction is not given"}}};
}

}  // namespace spectra
