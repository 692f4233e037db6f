#pragma once
// `perspective`: a pinhole camera (Mitsuba 3 conventions). Camera space looks down +z with +y
// up; the image's left edge is camera +x, as Mitsuba's `lookat` sets it up.
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <sensor type="perspective"><float name="fov" value="40"/> ...</sensor>
#include <optional>
#include <string>

#include "spectra/math/ray.h"
#include "spectra/math/transform.h"

namespace spectra {

enum class FovAxis { X, Y, Diagonal, Smaller, Larger };

// A point's view of the camera, for light paths that end there (the particle tracer's
// connections; pbrt-v4 PerspectiveCamera::SampleWi with a pinhole, Veach 1997 §10.2).
struct CameraConnection {
  Vec2 film_pos;     // where the point lands on the film, in pixel coordinates as generate_ray's
  Vec3 wi;           // unit direction from the point to the pinhole
  float dist = 0;    // from the point to the pinhole, scene units
  // We(ω)/dist², per unit area perpendicular to wi at the point: a light path whose throughput at
  // the point is β reaches the image with β·f·|cos θ|·importance (f and cos θ at the point).
  float importance = 0;
};

// Camera importance (Veach 1997 §5.2 and ch. 10; pbrt-v4 §5.1.4 PerspectiveCamera::We). A
// pinhole's We(ω) is the density over directions of the rays generate_ray makes from uniform film
// positions: with the image plane at z = 1 in camera space, of area A = 4 tan(fov_x/2)
// tan(fov_y/2), a film point's area dA maps to dω = cos³θ dA, so
//   We(ω) = 1 / (A cos³θ)   inside the image, 0 outside,
// and ∫ We dω = 1 over the sphere. pbrt-v4 writes 1/(A cos⁴θ) per unit lens area and solid angle,
// and the cos θ of the lens turns it into ours. A to_world that is not a rotation (Mitsuba scenes
// mirror the camera with scale x = −1, or may stretch it) changes the solid angle of directions by
// the Jacobian |M d|³ / |det M| (d unit in camera space, M the linear part), which is included.

class PerspectiveCamera {
 public:
  PerspectiveCamera(const Transform& to_world, float fov_degrees, FovAxis axis, int width,
                    int height, float near_clip, float far_clip);
  // film_pos in pixel coordinates over [0, width] × [0, height], top-left origin.
  Ray generate_ray(Vec2 film_pos) const;
  Vec3 position() const { return origin_; }
  // We(ω) for a world direction d (unit) leaving the pinhole, per steradian; 0 outside the image.
  // Writes the film position it lands on into film_pos when given and nonzero.
  float importance(Vec3 d, Vec2* film_pos = nullptr) const;
  // The connection from world point p to the camera; none when p is behind the camera, outside
  // the field of view, or nearer than near_clip or farther than far_clip along its ray (the
  // distances generate_ray's rays are clipped to).
  std::optional<CameraConnection> connect(Vec3 p) const;
  std::string to_string() const;

 private:
  // d (world, unit) in camera space scaled to z = 1, its film position and the factor that makes
  // 1/(A cos³θ) a density per world steradian; false behind the camera or outside the image.
  bool project(Vec3 d, Vec2& film_pos, float& cos_theta_cam, float& jacobian) const;

  Transform to_world_, to_camera_;
  Vec3 origin_;
  float abs_det_;  // |det| of to_world's linear part
  float inv_image_area_;  // 1 / A, A the image plane's area at z = 1
  int width_, height_;
  float tan_half_x_, tan_half_y_;
  float inv_width_, inv_height_;
  float near_clip_, far_clip_;
};

}  // namespace spectra
