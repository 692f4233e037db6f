// `cylinder`: Mitsuba 3's open cylinder (src/shapes/cylinder.cpp there), with its parameters
// and conventions: the centreline from p0 to p1 of radius `radius`, no end caps, normals pointing
// out (in with flip_normals), under a to_world that may rotate, mirror, translate, scale
// uniformly and scale along the axis. Traced exactly (Embree user geometry, a quadratic in double precision in the
// cylinder's frame), sampled uniformly by area.
//
// Its frame is Mitsuba's: the axis a = (p1 − p0)/|p1 − p0| and the orthonormal basis (s, t) that
// Frame(a) builds around it (Duff et al. 2017, as Mitsuba's coordinate_system), all under to_world.
// A point at angle φ from s towards t and height z along a has
//   uv = (φ / 2π, z / length),   ∂p/∂u = 2π r (−sin φ s + cos φ t),   ∂p/∂v = length · a,
// and its normal is ∂p/∂u × ∂p/∂v normalised: outward, or inward with flip_normals. A mirroring
// to_world keeps it outward, as the meshes' (primitives.h). The shading frame's tangent follows
// ∂p/∂u, as Mitsuba's.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/shapes/primitives.h"

namespace spectra {

namespace {

class CylinderShape final : public Shape {
 public:
  CylinderShape(Vec3 base, Vec3 s, Vec3 t, Vec3 axis, float radius, float length, bool flip)
      : base_(base), s_(s), t_(t), a_(axis), r_(radius), length_(length) {
    normal_sign_ = flip ? -1.0f : 1.0f;  // times the outward radial direction
  }

  Bounds3 bounds() const override {
    // The box of the two end circles: a circle of radius r about unit axis a reaches r √(1 − a_i²)
    // along coordinate i.
    const Vec3 reach(r_ * std::sqrt(std::max(0.0f, 1 - a_.x * a_.x)), r_ * std::sqrt(std::max(0.0f, 1 - a_.y * a_.y)),
                     r_ * std::sqrt(std::max(0.0f, 1 - a_.z * a_.z)));
    const Vec3 top = base_ + a_ * length_;
    Bounds3 b;
    for (const Vec3 c : {base_, top}) {
      b.expand(c - reach);
      b.expand(c + reach);
    }
    return b;
  }

  std::optional<float> intersect(const Ray& ray) const override {
    const double ox = double(ray.o.x) - base_.x, oy = double(ray.o.y) - base_.y, oz = double(ray.o.z) - base_.z;
    const double lox = ox * s_.x + oy * s_.y + oz * s_.z, loy = ox * t_.x + oy * t_.y + oz * t_.z,
                 loz = ox * a_.x + oy * a_.y + oz * a_.z;
    const double ldx = double(ray.d.x) * s_.x + double(ray.d.y) * s_.y + double(ray.d.z) * s_.z,
                 ldy = double(ray.d.x) * t_.x + double(ray.d.y) * t_.y + double(ray.d.z) * t_.z,
                 ldz = double(ray.d.x) * a_.x + double(ray.d.y) * a_.y + double(ray.d.z) * a_.z;
    const double a = ldx * ldx + ldy * ldy;
    if (!(a > 0)) return std::nullopt;  // parallel to the axis: an open tube is never hit
    const double b = ldx * lox + ldy * loy;  // half of the usual b
    const double c = lox * lox + loy * loy - double(r_) * r_;
    // The discriminant from the ray's closest approach to the axis (as the sphere's, after
    // Hearn & Baker via pbrt-v4), which keeps far-off rays free of cancellation.
    const double px = lox - b / a * ldx, py = loy - b / a * ldy;
    const double disc = a * (double(r_) * r_ - (px * px + py * py));
    if (disc < 0) return std::nullopt;
    const double root = std::sqrt(disc);
    const double q = b < 0 ? -b + root : -b - root;
    double t0 = q != 0 ? c / q : -b / a, t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
    for (const double t : {t0, t1}) {
      if (!(t > ray.t_min && t < ray.t_max)) continue;
      const double z = loz + t * ldz;
      if (z >= 0 && z <= length_) return float(t);
    }
    return std::nullopt;
  }

  void complete_hit(const Ray& ray, float t, unsigned, Vec2, SurfaceInteraction& si) const override {
    const Vec3 p = ray.o + ray.d * t - base_;
    fill(dot(p, s_), dot(p, t_), dot(p, a_), si);
    si.t = t;
  }

  void surface_at(const ShapeSample& sample, SurfaceInteraction& si) const override {
    const Vec3 p = sample.p - base_;
    fill(dot(p, s_), dot(p, t_), dot(p, a_), si);
  }

  float surface_area() const override { return 2.0f * kPi * r_ * length_; }

  // Uniform by area, as Mitsuba's: φ = 2π u.y, z = u.x · length.
  ShapeSample sample_position(Vec2 u) const override {
    const float phi = 2.0f * kPi * u.y;
    const Vec3 radial = s_ * std::cos(phi) + t_ * std::sin(phi);
    return {base_ + radial * r_ + a_ * (u.x * length_), radial * normal_sign_, 1.0f / surface_area()};
  }

  std::string to_string() const override {
    return "cylinder(radius=" + std::to_string(r_) + ", length=" + std::to_string(length_) + ")";
  }

 private:
  // The surface point of local coordinates (x, y) in the s–t plane and z along the axis, with
  // (x, y) moved onto the circle to remove the intersection's float error.
  void fill(float x, float y, float z, SurfaceInteraction& si) const {
    float phi = std::atan2(y, x);
    if (phi < 0) phi += 2 * kPi;
    const float cos_phi = std::cos(phi), sin_phi = std::sin(phi);
    const Vec3 radial = s_ * cos_phi + t_ * sin_phi;
    si.p = base_ + radial * r_ + a_ * z;
    si.n_geo = radial * normal_sign_;
    // ∂p/∂u's direction; the frame's t is n × s, so that (s, t, n) is right-handed either way.
    const Vec3 tangent = t_ * cos_phi - s_ * sin_phi;
    si.shading = Frame(tangent, cross(si.n_geo, tangent), si.n_geo);
    si.uv = Vec2(phi * kInvTwoPi, z / length_);
    si.shape = this;
  }

  Vec3 base_, s_, t_, a_;
  float r_, length_;
  float normal_sign_;
};

}  // namespace

std::unique_ptr<Shape> make_cylinder_shape(Vec3 p0, Vec3 p1, float radius, bool flip_normals,
                                           const Transform& to_world) {
  const Vec3 d = p1 - p0;
  const float length = norm(d);
  if (!(length > 0)) throw std::invalid_argument("p0 and p1 must differ");
  if (!(radius > 0)) throw std::invalid_argument("radius must be positive, got " + std::to_string(radius));
  // Mitsuba's object frame, then to_world. It may scale the section and the axis differently
  // (Mitsuba reads the radius and the length off the scale along s and along a), but the section
  // must stay a circle across the axis: M s and M t orthogonal and of one length, M a orthogonal
  // to both.
  const Frame local(d / length);
  const Vec3 s = to_world.apply_vector(local.s), t = to_world.apply_vector(local.t),
             a = to_world.apply_vector(local.n);
  const float k = norm(s), k_axis = norm(a);
  const float tol = 1e-4f * k;
  if (!(k > 0 && k_axis > 0) || std::fabs(norm(t) - k) > tol || std::fabs(dot(s, t)) > tol * k ||
      std::fabs(dot(s, a)) > tol * k_axis || std::fabs(dot(t, a)) > tol * k_axis)
    throw std::invalid_argument("to_world of a cylinder may rotate, mirror, translate, scale uniformly and scale "
                                "along the axis only (a section that is not a circle across the axis is not a "
                                "cylinder)");
  return std::make_unique<CylinderShape>(to_world.apply_point(p0), s / k, t / k, a / k_axis, radius * k,
                                         length * k_axis, flip_normals);
}

Plugin<ShapeFactory> cylinder_shape_plugin() {
  return {"cylinder",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<Shape> {
            const bool flip = node.get_bool("flip_normals", false);
            const Vec3 p0 = node.get_point("p0", Vec3(0, 0, 0)), p1 = node.get_point("p1", Vec3(0, 0, 1));
            if (!(squared_norm(p1 - p0) > 0)) node.fail("p1", "must differ from p0 (a cylinder needs a length)");
            const double radius = node.get_float("radius", 1.0);
            if (!(radius > 0) || !std::isfinite(radius))
              node.fail("radius", "must be positive, got " + std::to_string(radius));
            const Transform to_world = node.get_transform("to_world");
            return node.with_parameter("to_world", [&] { return make_cylinder_shape(p0, p1, float(radius), flip, to_world); });
          },
          "An exact open cylinder (no end caps) about the segment p0-p1.",
          {{"p0", "point", "0, 0, 0", "start of the centreline, object space"},
           {"p1", "point", "0, 0, 1", "end of the centreline, object space; must differ from p0"},
           {"radius", "float", "1", "radius in object-space units, > 0"},
           {"flip_normals", "boolean", "false", "normals point in"},
           {"to_world", "transform", "identity",
            "object to world; rotations, mirrors, translations, uniform scales and scales along the axis"}}};
}

}  // namespace spectra
