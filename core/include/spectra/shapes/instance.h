#pragma once
// `shapegroup` and `instance`, Mitsuba 3's instancing: a shapegroup holds shapes (with their
// BSDFs) that are not rendered by themselves; each `instance` renders the group under its own
// to_world. The RenderScene builds one Embree scene (BVH) per group, once, and each instance is
// an Embree instance of it (RTC_GEOMETRY_TYPE_INSTANCE), so a thousand instances cost a thousand
// transforms, not a thousand BVHs.
//
// A hit inside an instance is completed by the group's shape in the group's space and carried to
// the world by the instance's transform (points by to_world, normals by its inverse transpose);
// the hit's `shape` is then the group's shape, whose BSDF shades it. Emitters inside a group are
// refused, as in Mitsuba 3 (an instanced light would need sampling per instance).
#include <memory>
#include <vector>

#include "spectra/math/transform.h"
#include "spectra/shapes/shape.h"

namespace spectra {

class ShapeGroup final : public Shape {
 public:
  explicit ShapeGroup(std::vector<std::shared_ptr<Shape>> shapes);
  const std::vector<std::shared_ptr<Shape>>& shapes() const { return shapes_; }

  Bounds3 bounds() const override { return bounds_; }
  // A group is never hit or sampled itself: its RenderScene geometry is disabled.
  void complete_hit(const Ray&, float, unsigned, Vec2, SurfaceInteraction&) const override;
  float surface_area() const override { return 0.0f; }
  ShapeSample sample_position(Vec2) const override;
  std::string to_string() const override;

 private:
  std::vector<std::shared_ptr<Shape>> shapes_;
  Bounds3 bounds_;
};

class InstanceShape final : public Shape {
 public:
  InstanceShape(std::shared_ptr<const ShapeGroup> group, const Transform& to_world);
  const ShapeGroup& group() const { return *group_; }
  const Transform& to_world() const { return to_world_; }

  // The hit of the group's shape `child` (its primitive and barycentrics), in world space.
  void complete_child_hit(const Ray& world_ray, float t, unsigned child, unsigned prim, Vec2 bary,
                          SurfaceInteraction& si) const;

  Bounds3 bounds() const override { return bounds_; }
  // Embree reports hits inside an instance with the child's id: see complete_child_hit.
  void complete_hit(const Ray&, float, unsigned, Vec2, SurfaceInteraction&) const override;
  float surface_area() const override { return 0.0f; }
  ShapeSample sample_position(Vec2) const override;
  std::string to_string() const override;

 private:
  std::shared_ptr<const ShapeGroup> group_;
  Transform to_world_, to_object_;
  Bounds3 bounds_;
};

}  // namespace spectra
