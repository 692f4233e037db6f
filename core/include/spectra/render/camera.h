#pragma once
// `perspective`: a pinhole camera (Mitsuba 3 conventions). Camera space looks down +z with +y
// up; the image's left edge is camera +x, as Mitsuba's `lookat` sets it up.
//
// | parameter | type      | default | meaning                                                  |
// |-----------|-----------|---------|----------------------------------------------------------|
// | fov       | float     | —       | field of view in degrees along `fov_axis`; not with focal_length |
// | fov_axis  | string    | x       | x, y, diagonal, smaller or larger (only with fov)         |
// | focal_length | string | 50mm    | "<x>mm" on the 36 × 24 mm frame when fov is not given: its half-diagonal spread over the film's aspect, as Mitsuba 3 (38.18° horizontal at 4:3) |
// | near_clip | float     | 0.01    | distance (scene units) before which nothing is seen       |
// | far_clip  | float     | 10000   | distance beyond which nothing is seen                     |
// | focus_distance | float | far_clip | accepted for Mitsuba compatibility; a pinhole ignores it |
// | to_world  | transform | identity| camera to world                                          |
//
//   <sensor type="perspective"><float name="fov" value="40"/> ...</sensor>
#include <string>

#include "spectra/math/ray.h"
#include "spectra/math/transform.h"

namespace spectra {

enum class FovAxis { X, Y, Diagonal, Smaller, Larger };

class PerspectiveCamera {
 public:
  PerspectiveCamera(const Transform& to_world, float fov_degrees, FovAxis axis, int width,
                    int height, float near_clip, float far_clip);
  // film_pos in pixel coordinates over [0, width] × [0, height], top-left origin.
  Ray generate_ray(Vec2 film_pos) const;
  std::string to_string() const;

 private:
  Transform to_world_;
  float tan_half_x_, tan_half_y_;
  float inv_width_, inv_height_;
  float near_clip_, far_clip_;
};

}  // namespace spectra
