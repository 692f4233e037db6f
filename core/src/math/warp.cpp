// Warps from [0,1)^2 to disks, hemispheres, spheres, triangles and cones, each derived by
// inverting marginal and conditional CDFs (Pharr, Jakob & Humphreys, "Physically Based
// Rendering" 4th ed., appendix A). Sources of the individual maps: P. Shirley & K. Chiu 1997,
// "A Low Distortion Map Between Disk and Square" (JGT 2(3)) for the disk; Malley's method for
// the cosine hemisphere; Osada et al. 2002, "Shape Distributions" (ACM TOG 21(4)), eq. 1, for
// the square-root triangle parameterisation.
#include "spectra/math/warp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spectra::warp {

namespace {
constexpr float kPiOver4 = 0.78539816339744830962f;
constexpr float kPiOver2 = 1.57079632679489661923f;
constexpr float kTwoPi = 6.28318530717958647692f;
}  // namespace

Vec2 square_to_uniform_disk_concentric(Vec2 u) {
  const float a = 2.0f * u.x - 1.0f;
  const float b = 2.0f * u.y - 1.0f;
  if (a == 0.0f && b == 0.0f) return {0.0f, 0.0f};
  // Concentric squares go to concentric circles. One branch per pair of opposite wedges
  // (Shirley's later single-comparison form of the 1997 map): the signed radius handles the
  // opposite wedge, and the ratio of the smaller to the larger coordinate is in [-1, 1], so it
  // never divides by zero.
  float r, phi;
  if (std::fabs(a) > std::fabs(b)) {
    r = a;
    phi = kPiOver4 * (b / a);
  } else {
    r = b;
    phi = kPiOver2 - kPiOver4 * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

Vec3 square_to_cosine_hemisphere(Vec2 u) {
  // Malley's method: a uniform point on the disk projected up onto the hemisphere has density
  // cos(theta) / pi per steradian.
  const Vec2 d = square_to_uniform_disk_concentric(u);
  const float z = std::sqrt(std::max(0.0f, 1.0f - d.x * d.x - d.y * d.y));
  return {d.x, d.y, z};
}

float square_to_cosine_hemisphere_pdf(Vec3 w) { return w.z > 0.0f ? w.z * kInvPi : 0.0f; }

Vec3 square_to_uniform_sphere(Vec2 u) {
  // Archimedes: z is uniform on [-1, 1] for a uniform direction.
  const float z = 1.0f - 2.0f * u.x;
  const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - z * z));
  const float phi = kTwoPi * u.y;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), z};
}

float square_to_uniform_sphere_pdf() { return 0.25f * kInvPi; }

Vec3 square_to_uniform_hemisphere(Vec2 u) {
  // z in (0, 1]: u.x in [0, 1) never gives an exactly grazing direction.
  const float z = 1.0f - u.x;
  const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - z * z));
  const float phi = kTwoPi * u.y;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), z};
}

float square_to_uniform_hemisphere_pdf() { return 0.5f * kInvPi; }

Vec2 square_to_uniform_triangle(Vec2 u) {
  // The marginal density of b1 is 2(1 - b1); inverting its CDF gives b1 = 1 - sqrt(u.x), and
  // b2 is then uniform on [0, 1 - b1].
  const float s = std::sqrt(u.x);
  return {1.0f - s, u.y * s};
}

Vec3 square_to_uniform_cone(Vec2 u, float cos_theta_max) {
  return square_to_uniform_cone_by_gap(u, 1.0f - std::clamp(cos_theta_max, -1.0f, 1.0f));
}

float square_to_uniform_cone_pdf(float cos_theta_max) {
  return square_to_uniform_cone_pdf_by_gap(1.0f - std::clamp(cos_theta_max, -1.0f, 1.0f));
}

Vec3 square_to_uniform_cone_by_gap(Vec2 u, float one_minus_cos_theta_max) {
  // cos(theta) is uniform on [cos_theta_max, 1]. Working with 1 - cos(theta) keeps the
  // precision of narrow cones (small lights far away), where cos(theta) rounds to 1.
  const float one_minus_cos = u.x * std::clamp(one_minus_cos_theta_max, 0.0f, 2.0f);
  const float cos_theta = 1.0f - one_minus_cos;
  const float sin_theta = std::sqrt(std::max(0.0f, one_minus_cos * (2.0f - one_minus_cos)));
  const float phi = kTwoPi * u.y;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

float square_to_uniform_cone_pdf_by_gap(float one_minus_cos_theta_max) {
  const float solid_angle_sr = kTwoPi * std::clamp(one_minus_cos_theta_max, 0.0f, 2.0f);
  // A cone of zero half-angle is a single direction: a delta distribution with no finite
  // density. Callers must treat it as a point (as they do for point lights).
  if (solid_angle_sr <= 0.0f) return std::numeric_limits<float>::infinity();
  return 1.0f / solid_angle_sr;
}

}  // namespace spectra::warp
