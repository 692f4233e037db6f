#include "spectra/render/camera.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace spectra {

PerspectiveCamera::PerspectiveCamera(const Transform& to_world, float fov_degrees, FovAxis axis,
                                     int width, int height, float near_clip, float far_clip)
    : to_world_(to_world), to_camera_(to_world.inverse()), origin_(to_world.apply_point(Vec3(0, 0, 0))),
      abs_det_(float(std::fabs(to_world.determinant3()))), width_(width), height_(height), inv_width_(1.0f / width), inv_height_(1.0f / height),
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
  inv_image_area_ = float(1.0 / (4.0 * tx * ty));
  if (!(abs_det_ > 0)) throw std::invalid_argument("the camera's to_world is singular");
}

bool PerspectiveCamera::project(Vec3 d, Vec2& film_pos, float& cos_theta_cam, float& jacobian) const {
  const Vec3 c = to_camera_.apply_vector(d);
  if (!(c.z > 0)) return false;
  const float len = norm(c);
  // generate_ray's mapping inverted: d_cam = (tx (1 − 2x/W), ty (1 − 2y/H), 1).
  film_pos = Vec2((1.0f - c.x / (c.z * tan_half_x_)) * 0.5f * float(width_),
                  (1.0f - c.y / (c.z * tan_half_y_)) * 0.5f * float(height_));
  if (!(film_pos.x >= 0 && film_pos.x < float(width_) && film_pos.y >= 0 && film_pos.y < float(height_))) return false;
  cos_theta_cam = c.z / len;
  // |M ĉ| with ĉ = c/|c| is 1/|c| for the unit world d = M c.
  const float m_len = 1.0f / len;
  jacobian = m_len * m_len * m_len / abs_det_;
  return true;
}

float PerspectiveCamera::importance(Vec3 d, Vec2* film_pos) const {
  Vec2 pos;
  float cos_theta = 0, jacobian = 0;
  if (!project(d, pos, cos_theta, jacobian)) return 0.0f;
  if (film_pos) *film_pos = pos;
  return inv_image_area_ / (cos_theta * cos_theta * cos_theta) * jacobian;
}

std::optional<CameraConnection> PerspectiveCamera::connect(Vec3 p) const {
  const Vec3 to_camera = origin_ - p;
  const float dist = norm(to_camera);
  if (!(dist > 0)) return std::nullopt;
  CameraConnection c;
  c.wi = to_camera / dist;
  c.dist = dist;
  float cos_theta = 0, jacobian = 0;
  if (!project(-c.wi, c.film_pos, cos_theta, jacobian)) return std::nullopt;
  // generate_ray's rays start at near_clip / cos θ_cam and end at far_clip / cos θ_cam (world
  // distances along the ray, with θ_cam the angle in camera space).
  const float along = dist * cos_theta;
  if (!(along >= near_clip_ && along <= far_clip_)) return std::nullopt;
  c.importance = inv_image_area_ / (cos_theta * cos_theta * cos_theta) * jacobian / (dist * dist);
  return c;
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
