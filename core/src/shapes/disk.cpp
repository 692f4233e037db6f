#include <cmath>

#include "spectra/shapes/primitives.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

// The unit disk in z = 0 of its object space, under any affine to_world.
class DiskShape final : public Shape {
 public:
  DiskShape(const Transform& to_world, bool flip)
      : to_world_(to_world), to_object_(to_world.inverse()), flip_(flip) {
    Vec3 n = normalize(to_world.apply_normal(Vec3(0, 0, 1)));
    n_ = flip ? -n : n;
    area_ = kPi * norm(cross(to_world.apply_vector(Vec3(1, 0, 0)), to_world.apply_vector(Vec3(0, 1, 0))));
  }

  Bounds3 bounds() const override {
    Bounds3 b;
    for (float x : {-1.0f, 1.0f})
      for (float y : {-1.0f, 1.0f}) b.expand(to_world_.apply_point(Vec3(x, y, 0)));
    return b;
  }

  std::optional<float> intersect(const Ray& ray) const override {
    const Vec3 o = to_object_.apply_point(ray.o), d = to_object_.apply_vector(ray.d);
    if (d.z == 0) return std::nullopt;
    const float t = -o.z / d.z;
    if (!(t > ray.t_min && t < ray.t_max)) return std::nullopt;
    const float x = o.x + t * d.x, y = o.y + t * d.y;
    if (x * x + y * y > 1.0f) return std::nullopt;
    return t;
  }

  void complete_hit(const Ray& ray, float t, unsigned, Vec2, SurfaceInteraction& si) const override {
    Vec3 local = to_object_.apply_point(ray.o + ray.d * t);
    local.z = 0;
    fill(local, si);
    si.t = t;
  }

  float surface_area() const override { return area_; }

  ShapeSample sample_position(Vec2 u) const override {
    const Vec2 d = warp::square_to_uniform_disk_concentric(u);
    return {to_world_.apply_point(Vec3(d.x, d.y, 0)), n_, 1.0f / area_};
  }

  void surface_at(const ShapeSample& s, SurfaceInteraction& si) const override {
    Vec3 local = to_object_.apply_point(s.p);
    local.z = 0;
    fill(local, si);
  }

  std::string to_string() const override { return "disk(area=" + std::to_string(area_) + ")"; }

 private:
  void fill(Vec3 local, SurfaceInteraction& si) const {
    si.p = to_world_.apply_point(local);
    si.n_geo = n_;
    si.shading = Frame(n_);
    // Mitsuba's parameterisation: u = r, v = φ / 2π.
    float phi = std::atan2(local.y, local.x);
    if (phi < 0) phi += 2 * kPi;
    si.uv = Vec2(std::sqrt(local.x * local.x + local.y * local.y), phi * kInvTwoPi);
    si.shape = this;
  }

  Transform to_world_, to_object_;
  bool flip_;
  Vec3 n_;
  float area_;
};

}  // namespace

std::unique_ptr<Shape> make_disk_shape(const Transform& to_world, bool flip_normals) {
  return std::make_unique<DiskShape>(to_world, flip_normals);
}

Plugin<ShapeFactory> disk_shape_plugin() {
  return {"disk",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<Shape> {
            const bool flip = node.get_bool("flip_normals", false);
            return make_disk_shape(node.get_transform("to_world"), flip);
          },
          "The exact unit disk in the z = 0 plane, normal +z, placed by to_world.",
          {{"to_world", "transform", "identity", "object to world"},
           {"flip_normals", "boolean", "false", "turn the normal around"}}};
}

}  // namespace spectra
