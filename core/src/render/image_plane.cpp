#include "spectra/render/image_plane.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace spectra {

ImagePlane::ImagePlane(float fov_degrees, FovAxis axis, int width, int height, Vec2 principal_point_offset)
    : width_(width), height_(height), inv_width_(1.0f / width), inv_height_(1.0f / height),
      offset_(principal_point_offset),
      offset_px_(principal_point_offset.x * float(width), principal_point_offset.y * float(height)) {
  if (!(fov_degrees > 0 && fov_degrees < 180))
    throw std::invalid_argument("fov must lie in (0, 180) degrees, got " + std::to_string(fov_degrees));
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
  inv_area_ = float(1.0 / (4.0 * tx * ty));
}

}  // namespace spectra
