#include <limits>

#include "spectra/emitters/emitter.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/spectrum_property.h"

namespace spectra {

namespace {

class ConstantEmitter final : public Emitter {
 public:
  explicit ConstantEmitter(std::shared_ptr<Spectrum> r) : radiance_(std::move(r)) {}
  bool is_environment() const override { return true; }

  SampledSpectrum eval_environment(Vec3, const SampledWavelengths& w) const override {
    return radiance_->sample(w);
  }

  std::optional<EmitterSample> sample(Vec3 ref, Vec2 u, const SampledWavelengths& w) const override {
    EmitterSample e;
    e.wi = warp::square_to_uniform_sphere(u);
    e.dist = std::numeric_limits<float>::infinity();
    e.p = ref + e.wi * 1e30f;
    e.pdf = warp::square_to_uniform_sphere_pdf();
    e.radiance = radiance_->sample(w);
    return e;
  }

  float pdf(Vec3, const SurfaceInteraction*, Vec3) const override {
    return warp::square_to_uniform_sphere_pdf();
  }

  bool emits_particles() const override { return true; }

  std::optional<EmittedRay> sample_emission(Vec2 u_pos, Vec2 u_dir, const SampledWavelengths& w,
                                            const BoundingSphere& scene) const override {
    return emit_from_environment(sample(scene.center, u_dir, w), u_pos, scene);
  }

  std::optional<SampledSpectrum> uniform_radiance(const SampledWavelengths& w) const override {
    return radiance_->sample(w);
  }

  std::string to_string() const override { return "constant(radiance=" + radiance_->to_string() + ")"; }

 private:
  std::shared_ptr<Spectrum> radiance_;
};

}  // namespace

std::shared_ptr<Emitter> make_constant_emitter(std::shared_ptr<Spectrum> radiance) {
  return std::make_shared<ConstantEmitter>(std::move(radiance));
}

Plugin<EmitterFactory> constant_emitter_plugin() {
  return {"constant",
          [](const SceneNode& node, const Shape* shape, BuildContext&) {
            if (shape) node.fail("", "a constant emitter cannot be attached to a shape");
            return make_constant_emitter(illuminant_property(node, "radiance", 1.0f));
          },
          "Uniform radiance from every direction, sampled uniformly over the sphere.",
          {{"radiance", "spectrum or rgb", "1", "emitted radiance, W·m⁻²·sr⁻¹·nm⁻¹ (rgb: times D65)"}}};
}

}  // namespace spectra
