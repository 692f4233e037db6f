#pragma once
// `thinlens`: a perspective camera with a thin lens of radius aperture_radius at its centre,
// focused at focus_distance along its axis (Mitsuba 3's sensor of that name, src/sensors/
// thinlens.cpp there; pbrt-v4 §5.2.3). A film position sees the point f of the focal plane
// z = focus_distance that the pinhole would see through it; the ray starts at a point a of the
// lens disk (uniform by area, Shirley & Chiu's concentric map of u_lens) and goes to f. Points on
// the focal plane are sharp: every lens point's ray of a film position meets there.
//
// Importance, for the particle tracer. Given the lens point a, the film positions map to
// directions from a as for a pinhole: the focal-plane point f = fd·(x, y, 1) of the image plane
// point (x, y, 1) has dA_f = fd² dA and is seen from a at cos θ, distance fd / cos θ, so
// dω = cos³θ dA: the density over directions is 1/(A cos³θ), θ measured from a. With the lens
// point drawn uniformly (density 1/(π r²)), Veach's We(a, ω) = 1/(π r² A cos⁴θ) (pbrt-v4's
// PerspectiveCamera::We) and a connection from p through a carries
//   We · cos θ / (dist² · 1/(π r²)) = 1 / (A cos³θ dist²),
// the pinhole's form with θ and dist taken from the lens point. The lens area cancels, so
// aperture_radius 0 is the pinhole exactly. to_world may rotate and mirror but not scale (as in
// Mitsuba), so directions keep their solid angle.
//
//   <sensor type="thinlens"><float name="aperture_radius" value="0.1"/>
//     <float name="focus_distance" value="4"/> ...</sensor>
#include "spectra/render/camera.h"
#include "spectra/render/image_plane.h"

namespace spectra {

class ThinLensCamera final : public Camera {
 public:
  ThinLensCamera(const Transform& to_world, float fov_degrees, FovAxis axis, int width, int height, float near_clip,
                 float far_clip, float aperture_radius, float focus_distance, Vec2 principal_point_offset = Vec2(0, 0));
  using Camera::connect;
  using Camera::generate_ray;
  Ray generate_ray(Vec2 film_pos, Vec2 u_lens) const override;
  bool needs_lens_sample() const override { return aperture_radius_ > 0; }
  std::optional<CameraConnection> connect(Vec3 p, Vec2 u_lens) const override;
  std::string plugin_name() const override { return "thinlens"; }
  std::string to_string() const override;

  // The lens point of u_lens, in camera space (z = 0).
  Vec3 lens_point(Vec2 u_lens) const;

 private:
  Transform to_world_, to_camera_;
  ImagePlane plane_;
  float near_clip_, far_clip_;
  float aperture_radius_, focus_distance_;
};

}  // namespace spectra
