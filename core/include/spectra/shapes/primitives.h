#pragma once
// Mitsuba 3's built-in shapes, in their object spaces, placed by `to_world`.
//
// | shape       | object space                                   | parameters               |
// |-------------|------------------------------------------------|--------------------------|
// | `rectangle` | [-1,1]² in the z = 0 plane, normal +z          | to_world, flip_normals   |
// | `cube`      | [-1,1]³, normals pointing out                  | to_world, flip_normals   |
// | `disk`      | unit disk in the z = 0 plane, normal +z (exact) | to_world, flip_normals  |
// | `sphere`    | exact sphere                                   | center (0,0,0), radius 1, to_world, flip_normals |
// | `cylinder`  | exact open tube about p0–p1 (no caps), normals out | p0 (0,0,0), p1 (0,0,1), radius 1, to_world, flip_normals |
//
//   <shape type="rectangle"><transform name="to_world"><scale x="2"/></transform></shape>
#include "spectra/shapes/shape.h"
#include "spectra/math/transform.h"

namespace spectra {

TriangleMesh make_rectangle_mesh();  // object space
TriangleMesh make_cube_mesh();       // object space
// Applies to_world to positions and normals; mirroring transforms keep normals outward.
TriangleMesh transform_mesh(TriangleMesh mesh, const Transform& to_world);

// Traced as two triangles, sampled by solid angle (spherical rectangles).
std::unique_ptr<Shape> make_rectangle_shape(const Transform& to_world, bool flip_normals,
                                            std::string description);
std::unique_ptr<Shape> make_sphere_shape(Vec3 center, float radius, bool flip_normals);
std::unique_ptr<Shape> make_disk_shape(const Transform& to_world, bool flip_normals);
// Throws std::invalid_argument for p0 == p1, radius <= 0 or a to_world that does not keep the
// section a circle across the axis.
std::unique_ptr<Shape> make_cylinder_shape(Vec3 p0, Vec3 p1, float radius, bool flip_normals,
                                           const Transform& to_world);

}  // namespace spectra
