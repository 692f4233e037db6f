#pragma once
// `perspective`: a pinhole camera (Mitsuba 3 conventions). Camera space looks down +z with +y
// up; the image's left edge is camera +x, as Mitsuba's `lookat` sets it up.
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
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
