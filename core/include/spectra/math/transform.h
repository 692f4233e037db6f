#pragma once
// Affine 4x4 transforms (Mitsuba's `to_world`). Composition happens in double precision so that
// long chains from scene files lose no accuracy; application is in float.
#include <array>
#include <string>

#include "spectra/math/vector.h"

namespace spectra {

class Transform {
 public:
  using Matrix = std::array<std::array<double, 4>, 4>;

  Transform();  // identity
  explicit Transform(const Matrix& m);

  static Transform translate(Vec3 d);
  static Transform scale(Vec3 s);
  // Rotation by angle_degrees about axis (right-handed, as Mitsuba's `rotate`).
  static Transform rotate(Vec3 axis, double angle_degrees);
  // Camera-to-world matrix looking from origin to target (Mitsuba's `lookat`: +z forward,
  // +y up, +x to the left in the image).
  static Transform look_at(Vec3 origin, Vec3 target, Vec3 up);

  // this * other: `other` is applied first.
  Transform operator*(const Transform& other) const;
  Transform inverse() const;

  Vec3 apply_point(Vec3 p) const;
  Vec3 apply_vector(Vec3 v) const;
  // Normals transform by the inverse transpose.
  Vec3 apply_normal(Vec3 n) const;

  const Matrix& matrix() const { return m_; }
  // Determinant of the linear part: negative for mirroring transforms, which flip winding.
  double determinant3() const;
  bool is_identity() const;
  std::string to_string() const;

 private:
  Matrix m_;
  Matrix inv_;
};

}  // namespace spectra
