#pragma once
// Shape: geometry that rays hit, with its BSDF and optional area emitter. Triangle meshes are
// traced by Embree directly; analytic shapes (sphere, disk) give Embree an exact intersection
// routine through a user geometry. Every shape can be sampled by area, and from a reference
// point by solid angle where that is cheaper in variance (sphere cones, ...).
#include <memory>
#include <optional>
#include <string>

#include "spectra/shapes/mesh.h"
#include "spectra/math/ray.h"

namespace spectra {

class Bsdf;
class Emitter;

struct Bounds3 {
  Vec3 lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
  void expand(Vec3 p) { lo = min(lo, p), hi = max(hi, p); }
};

// A point drawn on a shape. It has no uv: most emitters are uniform, and the sphere's uv (an
// atan2 and an acos) was a fifth of its light-sampling time on Veach's MIS scene. A textured
// emitter asks Shape::surface_at for the uv of the points it draws.
struct ShapeSample {
  Vec3 p, n;    // position and unit normal (front side)
  float pdf = 0;  // per unit area for sample_position, per steradian for sample_direction
  // Meshes: the triangle and barycentrics (b1, b2) of p, for surface_at.
  unsigned prim = 0;
  Vec2 bary;
};

class Shape {
 public:
  virtual ~Shape() = default;

  // Triangle meshes return their world-space triangles; analytic shapes return nullptr.
  virtual const TriangleMesh* mesh() const { return nullptr; }
  // Analytic shapes: the nearest hit distance in (ray.t_min, ray.t_max), if any.
  virtual std::optional<float> intersect(const Ray&) const { return std::nullopt; }
  virtual Bounds3 bounds() const = 0;
  // Completes a hit found by Embree: position, normals and uv from (t, primitive, barycentrics).
  virtual void complete_hit(const Ray& ray, float t, unsigned prim, Vec2 bary,
                            SurfaceInteraction& si) const = 0;

  virtual float surface_area() const = 0;
  virtual ShapeSample sample_position(Vec2 u) const = 0;
  // Solid-angle sampling as seen from `ref`; the default converts area sampling.
  virtual std::optional<ShapeSample> sample_direction(Vec3 ref, Vec2 u) const;
  // Solid-angle density of sample_direction for the point `on_shape` seen from `ref`.
  virtual float pdf_direction(Vec3 ref, const SurfaceInteraction& on_shape) const;
  // The surface at a point a sampling routine drew (position, normals, uv), for emitters whose
  // radiance is a texture. The default knows only the point and its normal (uv 0).
  virtual void surface_at(const ShapeSample& s, SurfaceInteraction& si) const;
  // ∂p/∂u and ∂p/∂v (world space) at the hit `si`, for bump mapping. The default serves every
  // shape with a mesh(): per triangle, from its positions and uvs (or the barycentric uv of a
  // mesh without them). False where the shape has no such parameterisation.
  virtual bool uv_derivatives(const SurfaceInteraction& si, Vec3& dp_du, Vec3& dp_dv) const;
  // Whether uv_derivatives() serves this shape at all (the scene builder refuses a bump map on
  // a shape without them).
  virtual bool has_uv_derivatives() const { return mesh() != nullptr; }

  virtual std::string to_string() const = 0;

  std::string id;
  std::shared_ptr<const Bsdf> bsdf;
  std::shared_ptr<const Emitter> emitter;  // area emitter, or null
};

// A triangle mesh in world space. Sampled by area (a CDF over triangle areas). With uvs, the
// shading frame's tangent s follows ∂p/∂u (per triangle, orthogonalised against the shading
// normal), so anisotropic BSDFs align with the texture's u axis.
std::unique_ptr<Shape> make_mesh_shape(TriangleMesh world_mesh, bool flip_normals,
                                       bool face_normals, std::string description);

}  // namespace spectra
