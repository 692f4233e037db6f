#include "spectra/render/perspective_camera.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace spectra {

PerspectiveCamera::PerspectiveCamera(const Transform& to_world, float fov_degrees, FovAxis axis, int width,
                                     int height, float near_clip, float far_clip, Vec2 principal_point_offset)
    : to_world_(to_world), to_camera_(to_world.inverse()), origin_(to_world.apply_point(Vec3(0, 0, 0))),
      abs_det_(float(std::fabs(to_world.determinant3()))),
      plane_(fov_degrees, axis, width, height, principal_point_offset), near_clip_(near_clip), far_clip_(far_clip) {
  if (!(near_clip > 0 && far_clip > near_clip))
    throw std::invalid_argument("need 0 < near_clip < far_clip");
  if (!(abs_det_ > 0)) throw std::invalid_argument("the camera's to_world is singular");
}

bool PerspectiveCamera::project(Vec3 d, Vec2& film_pos, float& cos_theta_cam, float& jacobian) const {
  const Vec3 c = to_camera_.apply_vector(d);
  if (!(c.z > 0)) return false;
  const float len = norm(c);
  if (!plane_.film_position(c, film_pos)) return false;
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
  return plane_.inv_area() / (cos_theta * cos_theta * cos_theta) * jacobian;
}

std::optional<CameraConnection> PerspectiveCamera::connect(Vec3 p, Vec2) const {
  const Vec3 to_camera = origin_ - p;
  const float dist = norm(to_camera);
  if (!(dist > 0)) return std::nullopt;
  CameraConnection c;
  c.wi = to_camera / dist;
  c.p_camera = origin_;
  c.dist = dist;
  float cos_theta = 0, jacobian = 0;
  if (!project(-c.wi, c.film_pos, cos_theta, jacobian)) return std::nullopt;
  // generate_ray's rays start at near_clip / cos θ_cam and end at far_clip / cos θ_cam (world
  // distances along the ray, with θ_cam the angle in camera space).
  const float along = dist * cos_theta;
  if (!(along >= near_clip_ && along <= far_clip_)) return std::nullopt;
  c.importance = plane_.inv_area() / (cos_theta * cos_theta * cos_theta) * jacobian / (dist * dist);
  return c;
}

Ray PerspectiveCamera::generate_ray(Vec2 film_pos, Vec2) const {
  const Vec3 d_cam = plane_.point(film_pos);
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
  os << "perspective(tan_half_fov=(" << plane_.tan_half_x() << ", " << plane_.tan_half_y() << ")";
  const Vec2 offset = plane_.principal_point_offset();
  if (offset.x != 0 || offset.y != 0) os << ", principal_point_offset=(" << offset.x << ", " << offset.y << ")";
  os << ", near_clip=" << near_clip_ << ", far_clip=" << far_clip_ << ")";
  return os.str();
}

}  // namespace spectra
