#pragma once
// The image plane of a projective camera (pinhole or thin lens): the plane z = 1 of camera
// space, of which the film sees the rectangle [−tan(fov_x/2), tan(fov_x/2)] × [−tan(fov_y/2),
// tan(fov_y/2)], mirrored so that film x grows towards camera −x and film y towards camera −y
// (Mitsuba 3's perspective_projection in src/render/sensor.cpp). A principal point offset
// (Mitsuba's principal_point_offset_x/y, in units of the film's width and height) shifts the
// film over the plane: film position x sees the point that x + offset_x · width sees without it.
#include "spectra/math/vector.h"
#include "spectra/render/camera.h"

namespace spectra {

class ImagePlane {
 public:
  // Throws std::invalid_argument unless 0 < fov_degrees < 180.
  ImagePlane(float fov_degrees, FovAxis axis, int width, int height, Vec2 principal_point_offset = Vec2(0, 0));

  // The point (x, y, 1) of the plane that film_pos (pixels) sees.
  Vec3 point(Vec2 film_pos) const {
    const float x = film_pos.x + offset_px_.x, y = film_pos.y + offset_px_.y;
    return Vec3(tan_half_x_ * (1.0f - 2.0f * x * inv_width_), tan_half_y_ * (1.0f - 2.0f * y * inv_height_), 1.0f);
  }
  // The film position that sees camera-space direction c (any length, c.z > 0); false when it
  // falls outside the film.
  bool film_position(Vec3 c, Vec2& film_pos) const {
    film_pos = Vec2((1.0f - c.x / (c.z * tan_half_x_)) * 0.5f * float(width_) - offset_px_.x,
                    (1.0f - c.y / (c.z * tan_half_y_)) * 0.5f * float(height_) - offset_px_.y);
    return film_pos.x >= 0 && film_pos.x < float(width_) && film_pos.y >= 0 && film_pos.y < float(height_);
  }
  // 1 / A, A = 4 tan(fov_x/2) tan(fov_y/2) the area the film sees on the plane.
  float inv_area() const { return inv_area_; }
  float tan_half_x() const { return tan_half_x_; }
  float tan_half_y() const { return tan_half_y_; }
  Vec2 principal_point_offset() const { return offset_; }

 private:
  int width_, height_;
  float inv_width_, inv_height_;
  float tan_half_x_, tan_half_y_;
  float inv_area_;
  Vec2 offset_, offset_px_;
};

}  // namespace spectra
