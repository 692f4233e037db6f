#include "spectra/shapes/instance.h"

#include <cmath>
#include <stdexcept>

#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

Bounds3 transformed(const Bounds3& b, const Transform& t) {
  Bounds3 out;
  for (int corner = 0; corner < 8; ++corner)
    out.expand(t.apply_point(Vec3(corner & 1 ? b.hi.x : b.lo.x, corner & 2 ? b.hi.y : b.lo.y, corner & 4 ? b.hi.z : b.lo.z)));
  return out;
}

Vec3 unit_or(Vec3 v, Vec3 fallback) {
  const float len = norm(v);
  return len > 0 && std::isfinite(len) ? v / len : fallback;
}

}  // namespace

ShapeGroup::ShapeGroup(std::vector<std::shared_ptr<Shape>> shapes) : shapes_(std::move(shapes)) {
  for (const auto& s : shapes_) {
    const Bounds3 b = s->bounds();
    bounds_.expand(b.lo), bounds_.expand(b.hi);
  }
}

void ShapeGroup::complete_hit(const Ray&, float, unsigned, Vec2, SurfaceInteraction&) const {
  throw std::logic_error("a shapegroup is rendered only through its instances");
}
ShapeSample ShapeGroup::sample_position(Vec2) const {
  throw std::logic_error("a shapegroup holds no emitter to sample");
}
std::string ShapeGroup::to_string() const { return "shapegroup (" + std::to_string(shapes_.size()) + " shapes)"; }

InstanceShape::InstanceShape(std::shared_ptr<const ShapeGroup> group, const Transform& to_world)
    : group_(std::move(group)), to_world_(to_world), to_object_(to_world.inverse()),
      bounds_(transformed(group_->bounds(), to_world)) {}

void InstanceShape::complete_child_hit(const Ray& world_ray, float t, unsigned child, unsigned prim, Vec2 bary,
                                       SurfaceInteraction& si) const {
  // The same ray in the group's space: Embree traced it with this direction unnormalised, so t
  // is the same parameter on both.
  Ray local = world_ray;
  local.o = to_object_.apply_point(world_ray.o);
  local.d = to_object_.apply_vector(world_ray.d);
  group_->shapes()[child]->complete_hit(local, t, prim, bary, si);
  si.p = to_world_.apply_point(si.p);
  si.n_geo = unit_or(to_world_.apply_normal(si.n_geo), si.n_geo);
  const Vec3 n = unit_or(to_world_.apply_normal(si.shading.n), si.n_geo);
  // The tangent follows the surface (a vector), made orthogonal to the carried normal again.
  const Vec3 s = to_world_.apply_vector(si.shading.s);
  const Vec3 s_perp = s - n * dot(n, s);
  const float len = norm(s_perp);
  si.shading = len > 1e-6f * norm(s) ? Frame(s_perp / len, cross(n, s_perp / len), n) : Frame(n);
}

void InstanceShape::complete_hit(const Ray&, float, unsigned, Vec2, SurfaceInteraction&) const {
  throw std::logic_error("an instance's hits name the group's shape (complete_child_hit)");
}
ShapeSample InstanceShape::sample_position(Vec2) const {
  throw std::logic_error("an instance holds no emitter to sample");
}
std::string InstanceShape::to_string() const { return "instance of " + group_->to_string(); }

Plugin<ShapeFactory> shapegroup_shape_plugin() {
  return {"shapegroup",
          [](const SceneNode& node, BuildContext& context) -> std::shared_ptr<Shape> {
            return std::const_pointer_cast<ShapeGroup>(context.shape_group(node));
          },
          "Shapes rendered only through `instance`s of the group; its BVH is built once.",
          {{"(child)", "shape", "required", "the shapes of the group, with their bsdfs; no emitters, groups or instances"}}};
}

Plugin<ShapeFactory> instance_shape_plugin() {
  return {"instance",
          [](const SceneNode& node, BuildContext& context) -> std::shared_ptr<Shape> {
            const auto groups = node.children_of("shape");
            if (groups.size() != 1 || groups[0]->type != "shapegroup")
              node.fail("", "needs exactly one referenced shapegroup (<ref id=\"...\"/>)");
            const Transform to_world = node.get_transform("to_world");
            if (!(std::fabs(to_world.determinant3()) > 0) || !std::isfinite(to_world.determinant3()))
              node.fail("to_world", "must be an invertible, finite transform");
            return std::make_shared<InstanceShape>(context.shape_group(*groups[0]), to_world);
          },
          "A shapegroup placed by to_world (an Embree instance of the group's BVH).",
          {{"(child)", "shape", "required", "a reference to the shapegroup"},
           {"to_world", "transform", "identity", "group space to world"}}};
}

}  // namespace spectra
