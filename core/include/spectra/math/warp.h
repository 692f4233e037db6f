#pragma once
// Warps from the unit square to the shapes a path tracer samples, each with its pdf.
// Directions are in a local frame whose normal is +z.
#include "spectra/math/vector.h"

namespace spectra::warp {

Vec2 square_to_uniform_disk_concentric(Vec2 u);  // Shirley & Chiu 1997
Vec3 square_to_cosine_hemisphere(Vec2 u);        // Malley's method
float square_to_cosine_hemisphere_pdf(Vec3 w);   // per steradian
Vec3 square_to_uniform_sphere(Vec2 u);
float square_to_uniform_sphere_pdf();
Vec3 square_to_uniform_hemisphere(Vec2 u);
float square_to_uniform_hemisphere_pdf();
// Barycentrics (b1, b2) uniform over a triangle (the square-root parameterisation).
Vec2 square_to_uniform_triangle(Vec2 u);
// Direction uniform inside the cone around +z with cos(half-angle) = cos_theta_max.
Vec3 square_to_uniform_cone(Vec2 u, float cos_theta_max);
float square_to_uniform_cone_pdf(float cos_theta_max);
// The same cone given by its gap 1 − cos θmax, which a caller can form without cancellation
// for narrow cones (as sin²θmax / (1 + cos θmax)), where cos θmax itself rounds towards 1.
Vec3 square_to_uniform_cone_by_gap(Vec2 u, float one_minus_cos_theta_max);
float square_to_uniform_cone_pdf_by_gap(float one_minus_cos_theta_max);

}  // namespace spectra::warp
