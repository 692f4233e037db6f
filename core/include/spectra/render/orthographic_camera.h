#pragma once
// `orthographic`: parallel rays from a rectangle, without perspective (Mitsuba 3's sensor of that
// name, src/sensors/orthographic.cpp there). In camera space the film covers x ∈ [−1, 1] and
// y ∈ [−1/a, 1/a] (a = width/height) of the plane z = near_clip, mirrored as the perspective
// camera's image (film x grows towards −x, film y towards −y); every ray leaves its point along
// +z. to_world places the rectangle and may scale it (that is how a scene sizes the view: Mitsuba's
// `<scale x="10" y="10"/>` makes it 20 units wide); a ray's origin is to_world of its point and its
// direction to_world's +z, normalised, and it is clipped at far_clip − near_clip.
//
// No point sees the camera through a finite aperture in a finite solid angle (its importance is a
// delta in direction), so light paths cannot be joined to it: the particle tracer refuses it, as
// Mitsuba's ptracer does (its orthographic sensor has no sample_direction).
//
//   <sensor type="orthographic"><transform name="to_world"><scale x="2" y="2"/>
//     <lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform> ...</sensor>
#include "spectra/render/camera.h"

namespace spectra {

class OrthographicCamera final : public Camera {
 public:
  OrthographicCamera(const Transform& to_world, int width, int height, float near_clip, float far_clip);
  using Camera::connect;
  using Camera::generate_ray;
  Ray generate_ray(Vec2 film_pos, Vec2 u_lens) const override;
  std::optional<std::string> cannot_connect_reason() const override;
  std::optional<CameraConnection> connect(Vec3, Vec2) const override { return std::nullopt; }
  std::string plugin_name() const override { return "orthographic"; }
  std::string to_string() const override;

 private:
  Transform to_world_;
  Vec3 direction_;  // world, unit
  float half_height_;  // 1/a
  float inv_width_, inv_height_;
  float near_clip_, far_clip_;
};

}  // namespace spectra
