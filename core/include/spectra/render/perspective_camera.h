#pragma once
// `perspective`: a pinhole camera (Mitsuba 3's sensor of that name, with its parameters; see
// docs/plugins.md).
//
//   <sensor type="perspective"><float name="fov" value="40"/> ...</sensor>
//
// Camera importance (Veach 1997 §5.2 and ch. 10; pbrt-v4 §5.1.4 PerspectiveCamera::We). A
// pinhole's We(ω) is the density over directions of the rays generate_ray makes from uniform film
// positions: with the image plane at z = 1 in camera space, of area A = 4 tan(fov_x/2)
// tan(fov_y/2), a film point's area dA maps to dω = cos³θ dA, so
//   We(ω) = 1 / (A cos³θ)   inside the image, 0 outside,
// and ∫ We dω = 1 over the sphere. pbrt-v4 writes 1/(A cos⁴θ) per unit lens area and solid angle,
// and the cos θ of the lens turns it into ours. A to_world that is not a rotation (Mitsuba scenes
// mirror the camera with scale x = −1, or may stretch it) changes the solid angle of directions by
// the Jacobian |M d|³ / |det M| (d unit in camera space, M the linear part), which is included.
// A principal point offset shifts the image over the plane (image_plane.h) and leaves We's form.
#include "spectra/render/camera.h"
#include "spectra/render/image_plane.h"

namespace spectra {

class PerspectiveCamera final : public Camera {
 public:
  PerspectiveCamera(const Transform& to_world, float fov_degrees, FovAxis axis, int width, int height,
                    float near_clip, float far_clip, Vec2 principal_point_offset = Vec2(0, 0));
  using Camera::connect;
  using Camera::generate_ray;
  Ray generate_ray(Vec2 film_pos, Vec2 u_lens) const override;
  Vec3 position() const { return origin_; }
  // We(ω) for a world direction d (unit) leaving the pinhole, per steradian; 0 outside the image.
  // Writes the film position it lands on into film_pos when given and nonzero.
  float importance(Vec3 d, Vec2* film_pos = nullptr) const;
  // The lens point is ignored: a pinhole has one.
  std::optional<CameraConnection> connect(Vec3 p, Vec2 u_lens) const override;
  std::string plugin_name() const override { return "perspective"; }
  std::string to_string() const override;

 private:
  // d (world, unit) in camera space, its film position and the factor that makes 1/(A cos³θ) a
  // density per world steradian; false behind the camera or outside the image.
  bool project(Vec3 d, Vec2& film_pos, float& cos_theta_cam, float& jacobian) const;

  Transform to_world_, to_camera_;
  Vec3 origin_;
  float abs_det_;  // |det| of to_world's linear part
  ImagePlane plane_;
  float near_clip_, far_clip_;
};

}  // namespace spectra
