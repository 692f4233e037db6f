#include "spectra/render/orthographic_camera.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace spectra {

OrthographicCamera::OrthographicCamera(const Transform& to_world, int width, int height, float near_clip,
                                       float far_clip)
    : to_world_(to_world), half_height_(float(double(height) / width)), inv_width_(1.0f / width),
      inv_height_(1.0f / height), near_clip_(near_clip), far_clip_(far_clip) {
  if (!(near_clip > 0 && far_clip > near_clip)) throw std::invalid_argument("need 0 < near_clip < far_clip");
  if (!(std::fabs(to_world.determinant3()) > 0)) throw std::invalid_argument("the camera's to_world is singular");
  direction_ = normalize(to_world.apply_vector(Vec3(0, 0, 1)));
}

Ray OrthographicCamera::generate_ray(Vec2 film_pos, Vec2) const {
  const Vec3 on_plane(1.0f - 2.0f * film_pos.x * inv_width_, half_height_ * (1.0f - 2.0f * film_pos.y * inv_height_),
                      near_clip_);
  Ray r;
  r.o = to_world_.apply_point(on_plane);
  r.d = direction_;
  r.t_min = 0.0f;
  r.t_max = far_clip_ - near_clip_;
  return r;
}

std::optional<std::string> OrthographicCamera::cannot_connect_reason() const {
  return std::string("an orthographic sensor sees each point along one direction only (no pinhole or lens that "
                     "light paths could be joined to); Mitsuba 3's ptracer refuses it too");
}

std::string OrthographicCamera::to_string() const {
  std::ostringstream os;
  os << "orthographic(half_extent=(1, " << half_height_ << ") before to_world, near_clip=" << near_clip_
     << ", far_clip=" << far_clip_ << ")";
  return os.str();
}

}  // namespace spectra
