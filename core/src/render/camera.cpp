#include "spectra/render/camera.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace spectra {

PerspectiveCamera::PerspectiveCamera(const Transform& to_world, float fov_degrees, FovAxis axis,
                                     int width, int height, float near_clip, float far_clip)
    : to_world_(to_world), inv_width_(1.0f / width), inv_height_(1.0f / height),
      near_clip_(near_clip), far_clip_(far_clip) {
  if (!(fov_degrees > 0 && fov_degrees < 180))
    throw std::invalid_argument("fov must lie in (0, 180) degrees, got " + std::to_string(fov_degrees));
  if (!(near_clip > 0 && far_clip > near_clip))
    throw std::invalid_argument("need 0 < near_clip < far_clip");
  const double aspect = double(width) / height;
  const double t = std::tan(fov_degrees * M_PI / 360.0);
  if (axis == FovAxis::Smaller) axis = width <= height ? FovAxis::X : FovAxis::Y;
  if (axis == FovAxis::Larger) axis = width >= height ? FovAxis::X : FovAxis::Y;
  double tx, ty;
  switch (axis) {
    case FovAxis::X: tx = t, ty = t / aspect; break;
    case FovAxis::Y: ty = t, tx = t * aspect; break;
    default: {  // diagonal
      const double diag = std::sqrt(aspect * aspect + 1.0);
      tx = t * aspect / diag, ty = t / diag;
    }
  }
  tan_half_x_ = float(tx);
  tan_half_y_ = float(ty);
}

Ray PerspectiveCamera::generate_ray(Vec2 film_pos) const {
  const Vec3 d_cam(tan_half_x_ * (1.0f - 2.0f * film_pos.x * inv_width_),
                   tan_half_y_ * (1.0f - 2.0f * film_pos.y * inv_height_), 1.0f);
  const float inv_len = 1.0f / norm(d_cam);
  Ray r;
  r.o = to_world_.apply_point(Vec3(0, 0, 0));
  r.d = normalize(to_world_.apply_vector(d_cam));
  // Clip distances are along the optical axis, so convert them to distances along the ray.
  r.t_min = near_clip_ / (d_cam.z * inv_len);
  r.t_max = far_clip_ / (d_cam.z * inv_len);
  return r;
}

std::string PerspectiveCamera::to_string() const {
  std::ostringstream os;
  os << "perspective(tan_half_fov=(" << tan_half_x_ << ", " << tan_half_y_ << "), near_clip="
     << near_clip_ << ", far_clip=" << far_clip_ << ")";
  return os.str();
}

}  // namespace spectra
