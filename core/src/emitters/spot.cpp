// `spot`: Mitsuba 3's spot light (src/emitters/spot.cpp): a point light at to_world's origin whose
// radiant intensity I(λ) (W·sr⁻¹·nm⁻¹) along its +z axis falls off with the angle θ from it:
// 1 inside beam_width, linear in θ down to 0 at cutoff_angle, and 0 beyond. A delta light, like
// `point`: only next-event estimation can find it. Its particles leave uniformly over the cone
// of cutoff_angle, as Mitsuba's sample_ray draws them. An optional `texture` multiplies the
// intensity, projected over the cone as Mitsuba does: for a direction (x, y, z) in the light's
// frame, uv = (1/2 + x / (2 z tan(cutoff)), 1/2 + y / (2 z tan(cutoff))), so that the image
// spans the square the cutoff cone's circle is inscribed in.
#include <algorithm>
#include <cmath>

#include "emitters/point_light_sample.h"
#include "spectra/emitters/emitted_ray.h"
#include "spectra/emitters/emitter.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/texture.h"
#include "spectra/textures/spectrum_property.h"

namespace spectra {

namespace {

class SpotEmitter final : public Emitter {
 public:
  SpotEmitter(std::shared_ptr<Spectrum> intensity, std::shared_ptr<const Texture> texture, const Transform& to_world,
              float cutoff_rad, float beam_rad)
      : intensity_(std::move(intensity)), texture_(std::move(texture)), to_local_(to_world.inverse()),
        position_(to_world.apply_point(Vec3(0, 0, 0))), axis_(normalize(to_world.apply_vector(Vec3(0, 0, 1)))),
        cutoff_rad_(cutoff_rad), beam_rad_(beam_rad), cos_cutoff_(std::cos(cutoff_rad)), cos_beam_(std::cos(beam_rad)),
        uv_factor_(std::tan(cutoff_rad)) {}

  // The intensity leaving along `d` (unit, world) before the falloff: I, times the texture there.
  SampledSpectrum intensity(Vec3 d, const SampledWavelengths& w) const {
    SampledSpectrum i = intensity_->sample(w);
    if (!texture_) return i;
    const Vec3 local = to_local_.apply_vector(d);
    SurfaceInteraction si;
    si.p = position_;
    si.uv = Vec2(0.5f + 0.5f * local.x / (local.z * uv_factor_), 0.5f + 0.5f * local.y / (local.z * uv_factor_));
    return i * texture_->eval(si, w);
  }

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
    e->radiance = intensity(-e->wi, w) * (f * inv_dist2);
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
    e.weight = intensity(e.ray.d, w) * (f / e.pdf_dir);
    return e;
  }

  std::string to_string() const override { return "spot(intensity=" + intensity_->to_string() + ")"; }

 private:
  std::shared_ptr<Spectrum> intensity_;
  std::shared_ptr<const Texture> texture_;  // or null
  Transform to_local_;
  Vec3 position_, axis_;
  float cutoff_rad_, beam_rad_, cos_cutoff_, cos_beam_, uv_factor_;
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
            // As Mitsuba: the texture, if given, must vary (a constant belongs in the intensity).
            std::shared_ptr<const Texture> texture = illuminant_texture_or_null(node, "texture");
            if (!texture && (node.has("texture") || node.child_named("texture")))
              node.fail("texture", "must be a texture that varies over the beam (e.g. a bitmap); put a constant in intensity");
            if (texture && !(cutoff_deg < 90))
              node.fail("cutoff_angle", "a textured spot projects its texture over the cone, which needs a cutoff below 90 degrees");
            return std::make_shared<SpotEmitter>(illuminant_property(node, "intensity", 1.0f), std::move(texture), to_world,
                                                 float(cutoff_deg * kRadPerDeg), float(beam_deg * kRadPerDeg));
          },
          "A point light shining along to_world's +z, with Mitsuba 3's falloff (flat inside beam_width, "
          "linear in angle to 0 at cutoff_angle).",
          {{"intensity", "spectrum or rgb", "1", "radiant intensity on the axis, W·sr⁻¹·nm⁻¹ (rgb: times D65)"},
           {"cutoff_angle", "float", "20", "degrees from the axis beyond which nothing is emitted, in (0, 180]"},
           {"beam_width", "float", "3/4 cutoff_angle", "degrees of full intensity, in [0, cutoff_angle]"},
           {"texture", "texture", "none", "multiplies the intensity, projected over the cutoff cone (Mitsuba's uv)"},
           {"to_world", "transform", "identity", "places the light at its origin, shining along its +z"}}};
}

}  // namespace spectra
