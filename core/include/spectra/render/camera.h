#pragma once
// Camera: what a sensor plugin gives the renderer. The path integrators ask it for the ray of a
// film position (and, for a lens, a point on the aperture); the particle tracer asks it how a
// scene point sees it (connect): where the point lands on the film and the importance it
// receives there (Veach 1997 §10.2; pbrt-v4's Camera::SampleWi).
//
// The sensors (Mitsuba 3's, with their parameters; docs/plugins.md):
//   perspective   a pinhole (perspective_camera.h)
//   thinlens      a thin lens of radius aperture_radius focused at focus_distance (thinlens_camera.h)
//   orthographic  parallel rays from a rectangle (orthographic_camera.h)
// Camera space looks down +z with +y up; the image's left edge is camera +x, as Mitsuba's
// `lookat` sets it up.
#include <optional>
#include <string>

#include "spectra/math/ray.h"
#include "spectra/math/transform.h"

namespace spectra {

enum class FovAxis { X, Y, Diagonal, Smaller, Larger };

// A point's view of the camera, for light paths that end there (the particle tracer's
// connections; pbrt-v4 PerspectiveCamera::SampleWi, Veach 1997 §10.2).
struct CameraConnection {
  Vec2 film_pos;     // where the point lands on the film, in pixel coordinates as generate_ray's
  Vec3 wi;           // unit direction from the point to the camera point p_camera
  Vec3 p_camera;     // the point of the camera joined to (the pinhole, or a point on the lens)
  float dist = 0;    // from the point to p_camera, scene units
  // We/dist², per unit area perpendicular to wi at the point, already divided by the density of
  // the lens point drawn (a pinhole has none): a light path whose throughput at the point is β
  // reaches the image with β·f·|cos θ|·importance (f and cos θ at the point).
  float importance = 0;
};

class Camera {
 public:
  virtual ~Camera() = default;

  // film_pos in pixel coordinates over [0, width] × [0, height], top-left origin; u_lens in
  // [0, 1)², a point on the aperture, read only when needs_lens_sample().
  virtual Ray generate_ray(Vec2 film_pos, Vec2 u_lens) const = 0;
  Ray generate_ray(Vec2 film_pos) const { return generate_ray(film_pos, Vec2(0.5f, 0.5f)); }
  // Whether generate_ray and connect read u_lens: callers draw it from their sampler only then,
  // so that a pinhole's sample streams stay as they are.
  virtual bool needs_lens_sample() const { return false; }

  // Why light paths cannot be joined to this camera (the particle tracer refuses it with this
  // reason), or nothing when connect() works.
  virtual std::optional<std::string> cannot_connect_reason() const { return std::nullopt; }
  // The connection from world point p to the camera through the lens point u_lens; none when p
  // is behind the camera, outside the field of view, or outside the clip distances.
  virtual std::optional<CameraConnection> connect(Vec3 p, Vec2 u_lens) const = 0;
  std::optional<CameraConnection> connect(Vec3 p) const { return connect(p, Vec2(0.5f, 0.5f)); }

  // The sensor plugin's name (`perspective`, ...), for messages.
  virtual std::string plugin_name() const = 0;
  virtual std::string to_string() const = 0;
};

}  // namespace spectra
