// `projector`: Mitsuba 3's projection light (src/emitters/projector.cpp), the reciprocal of the
// perspective camera. A pinhole at to_world's origin looks along +z; the `irradiance` texture
// covers the image plane z = 1 of the camera that the same fov / focal_length (default 50 mm)
// would give a film of the texture's resolution (ImagePlane, the perspective camera's mapping).
// The light that reaches a point at local position (x, y, z) is, as Mitsuba writes it,
//   π · scale · irradiance(uv, λ) / (z² · cos θ),
// with θ the angle from the axis: its radiant intensity is π·scale·irradiance / cos³θ, so a
// constant texture lights a plane facing the projector with constant irradiance. The texture is
// read as an emitted spectrum: a bitmap's texel upsampled without D65, as an area light's bitmap
// radiance. Mitsuba's source multiplies by Texture::D65(scale), but 3.9.1's scalar_spectral
// projector returns the same value at every wavelength for a grey texel (π·scale·t at 400–700
// nm), and its images match this reading (tests/data/peer/projector_floor.xml), not one times
// D65, whose grey would be neutral where Mitsuba's is the warm white of a flat spectrum.
//
// A delta light: only next-event estimation finds it. Particles draw uv over the image by a
// table of each texel's largest luminance (the texel's centre, edge midpoints and corners bound a
// bilinear or nearest lookup there), with a small floor so that the density is positive wherever
// the texture may be, whatever its to_uv; Mitsuba draws uv by the texture's own sample_position.
#include <algorithm>
#include <cmath>

#include "emitters/point_light_sample.h"
#include "render/sensor_parameters.h"
#include "spectra/emitters/emitted_ray.h"
#include "spectra/emitters/emitter.h"
#include "spectra/math/distribution_2d.h"
#include "spectra/render/image_plane.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/textures/texture.h"

namespace spectra {

namespace {

constexpr float kPi = 3.14159265358979323846f;

// The sampling weight of each texel: the largest luminance at nine points of its cell, floored
// at a thousandth of their mean so that no cell is left out. All zeros when the texture is black.
std::vector<float> texel_weights(const Texture& texture, TexelResolution res) {
  std::vector<float> weights(size_t(res.width) * size_t(res.height));
  SurfaceInteraction si;
  double sum = 0;
  // Just inside the cell, so that a nearest lookup reads this texel.
  constexpr float kInside[3] = {1e-3f, 0.5f, 1.0f - 1e-3f};
  for (int y = 0; y < res.height; ++y)
    for (int x = 0; x < res.width; ++x) {
      float m = 0;
      for (float fy : kInside)
        for (float fx : kInside) {
          si.uv = Vec2((float(x) + fx) / float(res.width), (float(y) + fy) / float(res.height));
          const float v = texture.eval_float(si);
          if (std::isfinite(v)) m = std::max(m, v);
        }
      weights[size_t(y) * size_t(res.width) + size_t(x)] = m;
      sum += m;
    }
  const float floor = float(sum / double(weights.size())) * 1e-3f;
  for (float& w : weights) w = std::max(w, floor);
  return weights;
}

class ProjectorEmitter final : public Emitter {
 public:
  ProjectorEmitter(std::shared_ptr<const Texture> irradiance, float scale, const Transform& to_world,
                   const ImagePlane& plane)
      : irradiance_(std::move(irradiance)), scale_(scale), to_world_(to_world),
        to_local_(to_world.inverse()), position_(to_world.apply_point(Vec3(0, 0, 0))),
        axis_(to_world.apply_vector(Vec3(0, 0, 1))), plane_(plane), resolution_(irradiance_->resolution()),
        distribution_(texel_weights(*irradiance_, resolution_), size_t(resolution_.width),
                      size_t(resolution_.height)) {}

  std::optional<EmitterSample> sample(Vec3 ref, Vec2, const SampledWavelengths& w) const override {
    const Vec3 local = to_local_.apply_point(ref);
    Vec2 uv;
    if (!(local.z > 0) || !image_uv(local, uv)) return std::nullopt;
    float inv_dist2 = 0;
    std::optional<EmitterSample> e = point_light_sample(position_, ref, &inv_dist2);
    if (!e) return e;
    // Mitsuba's cos θ is the unnormalised +z axis against the direction of travel.
    const float cos_theta = -dot(axis_, e->wi);
    if (!(cos_theta > 0)) return std::nullopt;
    e->radiance = value(uv, w) * (kPi / (local.z * local.z * cos_theta));
    return e;
  }

  float pdf(Vec3, const SurfaceInteraction*, Vec3) const override { return 0.0f; }

  bool emits_particles() const override { return true; }

  // uv by the texel table (density p_uv per unit uv area); the direction through the image
  // plane's point there. With A the plane area the image covers, dω = cos³θ · A · du dv, so the
  // weight I(ω)/p_ω is π · scale · irradiance(uv) · A / p_uv.
  std::optional<EmittedRay> sample_emission(Vec2, Vec2 u_dir, const SampledWavelengths& w,
                                            const BoundingSphere&) const override {
    float pdf_uv = 0;
    const Vec2 uv = distribution_.sample(u_dir, &pdf_uv);
    if (!(pdf_uv > 0)) return std::nullopt;
    const Vec3 on_plane = plane_.point(Vec2(uv.x * float(resolution_.width), uv.y * float(resolution_.height)));
    const Vec3 d = to_world_.apply_vector(on_plane);
    const float len = norm(d);
    if (!(len > 0)) return std::nullopt;
    EmittedRay e;
    e.p = e.ray.o = position_;
    e.ray.d = d / len;
    e.pdf_pos = 1.0f;
    e.delta_position = true;
    const float area = 1.0f / plane_.inv_area();
    const float cos_theta = 1.0f / norm(on_plane);
    e.pdf_dir = pdf_uv / (area * cos_theta * cos_theta * cos_theta);
    e.weight = value(uv, w) * (kPi * area / pdf_uv);
    return e;
  }

  std::string to_string() const override {
    return "projector(irradiance=" + irradiance_->to_string() + ", scale=" + std::to_string(scale_) + ")";
  }

 private:
  // The image uv that local point `local` (z > 0) projects to; false off the image.
  bool image_uv(Vec3 local, Vec2& uv) const {
    Vec2 pixel;
    if (!plane_.film_position(local, pixel)) return false;
    uv = Vec2(pixel.x / float(resolution_.width), pixel.y / float(resolution_.height));
    return true;
  }

  SampledSpectrum value(Vec2 uv, const SampledWavelengths& w) const {
    SurfaceInteraction si;
    si.p = position_;
    si.uv = uv;
    return irradiance_->eval(si, w) * scale_;
  }

  std::shared_ptr<const Texture> irradiance_;
  float scale_;
  Transform to_world_, to_local_;
  Vec3 position_, axis_;
  ImagePlane plane_;
  TexelResolution resolution_;
  Distribution2D distribution_;
};

}  // namespace

Plugin<EmitterFactory> projector_emitter_plugin() {
  std::vector<ParameterDoc> docs = {
      {"irradiance", "texture", "required",
       "the image projected: irradiance on the plane z = 1 (times π), read as an emitted spectrum (a bitmap's "
       "texels upsampled, not times D65)"},
      {"scale", "float", "1", "multiplies the irradiance, ≥ 0"},
      {"to_world", "transform", "identity", "places the pinhole at its origin, projecting along its +z"}};
  for (ParameterDoc& d : field_of_view_docs()) docs.push_back(std::move(d));
  return {"projector",
          [](const SceneNode& node, const Shape* shape, BuildContext&) -> std::shared_ptr<Emitter> {
            if (shape) node.fail("", "a projector cannot be attached to a shape");
            std::shared_ptr<const Texture> irradiance = illuminant_texture_or_null(node, "irradiance");
            if (!irradiance) {
              if (!node.has("irradiance")) node.fail("irradiance", "is required: the texture the projector projects");
              // A uniform value is a texture of one texel, as Mitsuba's props.texture makes it.
              std::shared_ptr<Spectrum> s = unbounded_property(node, "irradiance", 0.0f);
              irradiance = make_constant_texture(s);
              if (!(irradiance->min_value() >= 0) || !(irradiance->max_value() <= kMaxEmittedValue))
                node.fail("irradiance", "must be finite and non-negative at every wavelength");
            }
            const double scale = node.get_float("scale", 1.0);
            if (!(scale >= 0) || !(scale * irradiance->max_value() <= kMaxEmittedValue))
              node.fail("scale", "must be ≥ 0 and keep scale · irradiance below " + std::to_string(kMaxEmittedValue) +
                                     ", got " + std::to_string(scale));
            const Transform to_world = node.get_transform("to_world");
            if (!is_finite(to_world.apply_point(Vec3(0, 0, 0))) || !(norm(to_world.apply_vector(Vec3(0, 0, 1))) > 0))
              node.fail("to_world", "must place the projector at a finite point with a nonzero +z axis");
            const TexelResolution res = irradiance->resolution();
            FilmSettings image;
            image.width = res.width, image.height = res.height;
            const FieldOfView fov = read_field_of_view(node, image);
            if (!(fov.degrees > 0 && fov.degrees < 180))
              node.fail("fov", "must lie in (0, 180) degrees, got " + std::to_string(fov.degrees));
            const ImagePlane plane(float(fov.degrees), fov.axis, res.width, res.height);
            return std::make_shared<ProjectorEmitter>(std::move(irradiance), float(scale), to_world, plane);
          },
          "A pinhole projecting an image into the scene (Mitsuba 3's projection light, the reciprocal of the "
          "perspective camera).",
          std::move(docs)};
}

}  // namespace spectra
