#include "spectra/render/thinlens_camera.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "spectra/math/warp.h"

namespace spectra {

ThinLensCamera::ThinLensCamera(const Transform& to_world, float fov_degrees, FovAxis axis, int width, int height,
                               float near_clip, float far_clip, float aperture_radius, float focus_distance,
                               Vec2 principal_point_offset)
    : to_world_(to_world), to_camera_(to_world.inverse()),
      plane_(fov_degrees, axis, width, height, principal_point_offset), near_clip_(near_clip), far_clip_(far_clip),
      aperture_radius_(aperture_radius), focus_distance_(focus_distance) {
  if (!(near_clip > 0 && far_clip > near_clip)) throw std::invalid_argument("need 0 < near_clip < far_clip");
  if (!(aperture_radius >= 0 && std::isfinite(aperture_radius)))
    throw std::invalid_argument("aperture_radius must be >= 0, got " + std::to_string(aperture_radius));
  if (!(focus_distance > 0 && std::isfinite(focus_distance)))
    throw std::invalid_argument("focus_distance must be positive, got " + std::to_string(focus_distance));
}

Vec3 ThinLensCamera::lens_point(Vec2 u_lens) const {
  const Vec2 disk = warp::square_to_uniform_disk_concentric(u_lens);
  return Vec3(aperture_radius_ * disk.x, aperture_radius_ * disk.y, 0.0f);
}

Ray ThinLensCamera::generate_ray(Vec2 film_pos, Vec2 u_lens) const {
  const Vec3 focus = plane_.point(film_pos) * focus_distance_;
  const Vec3 a = lens_point(u_lens);
  const Vec3 d = normalize(focus - a);
  Ray r;
  r.o = to_world_.apply_point(a);
  r.d = normalize(to_world_.apply_vector(d));
  // Clip distances are along the optical axis (Mitsuba: near_clip / d.z along the ray).
  r.t_min = near_clip_ / d.z;
  r.t_max = far_clip_ / d.z;
  return r;
}

std::optional<CameraConnection> ThinLensCamera::connect(Vec3 p, Vec2 u_lens) const {
  const Vec3 a = lens_point(u_lens);
  const Vec3 p_cam = to_camera_.apply_point(p);
  const Vec3 d = p_cam - a;  // from the lens point towards p
  if (!(d.z > 0)) return std::nullopt;
  // Where the ray from a through p crosses the focal plane, and the film position that sees it.
  const Vec3 focus = a + d * (focus_distance_ / d.z);
  CameraConnection c;
  if (!plane_.film_position(focus, c.film_pos)) return std::nullopt;
  const float dist = norm(d);
  if (!(dist > 0)) return std::nullopt;
  const float cos_theta = d.z / dist;
  // generate_ray's rays from a cover [near_clip, far_clip] / cos θ along the ray.
  const float along = d.z;
  if (!(along >= near_clip_ && along <= far_clip_)) return std::nullopt;
  c.p_camera = to_world_.apply_point(a);
  const Vec3 to_lens = c.p_camera - p;
  c.dist = norm(to_lens);
  if (!(c.dist > 0)) return std::nullopt;
  c.wi = to_lens / c.dist;
  c.importance = plane_.inv_area() / (cos_theta * cos_theta * cos_theta) / (c.dist * c.dist);
  return c;
}

std::string ThinLensCamera::to_string() const {
  std::ostringstream os;
  os << "thinlens(tan_half_fov=(" << plane_.tan_half_x() << ", " << plane_.tan_half_y()
     << "), aperture_radius=" << aperture_radius_ << ", focus_distance=" << focus_distance_;
  const Vec2 offset = plane_.principal_point_offset();
  if (offset.x != 0 || offset.y != 0) os << ", principal_point_offset=(" << offset.x << ", " << offset.y << ")";
  os << ", near_clip=" << near_clip_ << ", far_clip=" << far_clip_ << ")";
  return os.str();
}

}  // namespace spectra
