// `spot`: Mitsuba 3's spot light (src/emitters/spot.cpp): a point light at to_world's origin whose
// radiant intensity I(λ) (W·sr⁻¹·nm⁻¹) along its +z axis falls off with the angle θ from it:
// 1 inside beam_width, linear in θ down to 0 at cutoff_angle, and 0 beyond. A delta light, like
// `point`: only next-event estimation can find it. Its particles leave uniformly over the cone
// of cutoff_angle, as Mitsuba's sample_ray draws them.
#include <algorithm>
#include <cmath>

#include "emitters/point_light_sample.h"
#include "spectra/emitters/emitted_ray.h"
#include "spectra/emitters/emitter.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/spectrum_property.h"

namespace spectra {

namespace {

class SpotEmitter final : public Emitter {
 public:
  SpotEmitter(std::shared_ptr<Spectrum> intensity, const Transform& to_world, float cutoff_rad, float beam_rad)
      : intensity_(std::move(intensity)), position_(to_world.apply_point(Vec3(0, 0, 0))),
        axis_(normalize(to_world.apply_vector(Vec3(0, 0, 1)))), cutoff_rad_(cutoff_rad), beam_rad_(beam_rad),
        cos_cutoff_(std::cos(cutoff_rad)), cos_beam_(std::cos(beam_rad)) {}

  // The falloff factor in [0, 1] for light leaving along `d` (unit, world).
  float falloff(Vec3 d) const {
    const float cos_theta = dot(d, axis_);
    if (!(cos_theta > cos_cutoff_)) return 0.0f;
    if (cos_theta >= cos_beam_) return 1.0f;
    return std::clamp((cutoff_rad_ - std::acos(std::min(cos_theta, 1.0f))) / (cutoff_rad_ - beam_rad_), 0.0f, 1.0f);
  }

  std::optional<EmitterSample> sample(Vec3 ref, Vec2, const SampledWavelengths& w) const override {
    float inv_dist2 = 0;
    std::optional<EmitterSample> e = point_light_sample(position_, ref, &inv_dist2);
    if (!e) return e;
    const float f = falloff(-e->wi);
    if (!(f > 0)) return std::nullopt;
    // Radiance I·falloff / r², as for a point light.
    e->radiance = intensity_->sample(w) * (f * inv_dist2);
    return e;
  }

  float pdf(Vec3, const SurfaceInteraction*, Vec3) const override { return 0.0f; }

  bool emits_particles() const override { return true; }

  // A delta position and a direction uniform over the cutoff cone: the weight is
  // I·falloff(ω) / pdf_dir. The cone holds every direction of nonzero falloff, so no light is
  // missed.
  std::optional<EmittedRay> sample_emission(Vec2, Vec2 u_dir, const SampledWavelengths& w,
                                            const BoundingSphere&) const override {
    EmittedRay e;
    e.p = e.ray.o = position_;
    e.ray.d = Frame(axis_).to_world(warp::square_to_uniform_cone(u_dir, cos_cutoff_));
    e.pdf_pos = 1.0f;
    e.pdf_dir = warp::square_to_uniform_cone_pdf(cos_cutoff_);
    e.delta_position = true;
    const float f = falloff(e.ray.d);
    if (!(f > 0) || !(e.pdf_dir > 0)) return std::nullopt;
    e.weight = intensity_->sample(w) * (f / e.pdf_dir);
    return e;
  }

  std::string to_string() const override { return "spot(intensity=" + intensity_->to_string() + ")"; }

 private:
  std::shared_ptr<Spectrum> intensity_;
  Vec3 position_, axis_;
  float cutoff_rad_, beam_rad_, cos_cutoff_, cos_beam_;
};

}  // namespace

Plugin<EmitterFactory> spot_emitter_plugin() {
  return {"spot",
          [](const SceneNode& node, const Shape* shape, BuildContext&) -> std::shared_ptr<Emitter> {
            if (shape) node.fail("", "a spot emitter cannot be attached to a shape");
            const double cutoff_deg = node.get_float("cutoff_angle", 20.0);
            const double beam_deg = node.get_float("beam_width", cutoff_deg * 3.0 / 4.0);
            if (!(cutoff_deg > 0 && cutoff_deg <= 180))
              node.fail("cutoff_angle", "must lie in (0, 180] degrees, got " + std::to_string(cutoff_deg));
            if (!(beam_deg >= 0 && beam_deg <= cutoff_deg))
              node.fail("beam_width", "must lie in [0, cutoff_angle = " + std::to_string(cutoff_deg) + "] degrees, got " +
                                          std::to_string(beam_deg));
            const Transform to_world = node.get_transform("to_world");
            if (!is_finite(to_world.apply_point(Vec3(0, 0, 0))) || !(norm(to_world.apply_vector(Vec3(0, 0, 1))) > 0))
              node.fail("to_world", "must place the light at a finite point with a nonzero +z axis");
            constexpr double kRadPerDeg = M_PI / 180.0;
            return std::make_shared<SpotEmitter>(illuminant_property(node, "intensity", 1.0f), to_world,
                                                 float(cutoff_deg * kRadPerDeg), float(beam_deg * kRadPerDeg));
          },
          "A point light shining along to_world's +z, with Mitsuba 3's falloff (flat inside beam_width, "
          "linear in angle to 0 at cutoff_angle).",
          {{"intensity", "spectrum or rgb", "1", "radiant intensity on the axis, W·sr⁻¹·nm⁻¹ (rgb: times D65)"},
           {"cutoff_angle", "float", "20", "degrees from the axis beyond which nothing is emitted, in (0, 180]"},
           {"beam_width", "float", "3/4 cutoff_angle", "degrees of full intensity, in [0, cutoff_angle]"},
           {"to_world", "transform", "identity", "places the light at its origin, shining along its +z"}}};
}

}  // namespace spectra
