#include <cmath>

#include "spectra/shapes/primitives.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

// An exact sphere. Intersection runs in double precision about the centre, which keeps hits on
// small or distant spheres accurate to float precision. Seen from outside it is sampled
// uniformly within its cone of directions (pbrt-v4 §6.2.4), which has far less variance than
// sampling its area.
class SphereShape final : public Shape {
 public:
  SphereShape(Vec3 c, float r, bool flip) : c_(c), r_(r), flip_(flip) {}

  Bounds3 bounds() const override {
    Bounds3 b;
    b.expand(c_ - Vec3(r_, r_, r_));
    b.expand(c_ + Vec3(r_, r_, r_));
    return b;
  }

  std::optional<float> intersect(const Ray& ray) const override {
    const double ox = double(ray.o.x) - c_.x, oy = double(ray.o.y) - c_.y, oz = double(ray.o.z) - c_.z;
    const double dx = ray.d.x, dy = ray.d.y, dz = ray.d.z;
    const double a = dx * dx + dy * dy + dz * dz;
    const double b = ox * dx + oy * dy + oz * dz;  // half of the usual b
    const double c = ox * ox + oy * oy + oz * oz - double(r_) * r_;
    // Discriminant in the form of Hearn & Baker (via pbrt-v4), which avoids cancellation when
    // the ray passes far from the centre.
    const double lx = ox - b / a * dx, ly = oy - b / a * dy, lz = oz - b / a * dz;
    const double disc = a * (double(r_) * r_ - (lx * lx + ly * ly + lz * lz));
    if (disc < 0) return std::nullopt;
    const double root = std::sqrt(disc);
    const double q = b < 0 ? -b + root : -b - root;
    double t0 = c / q, t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > ray.t_min && t0 < ray.t_max) return float(t0);
    if (t1 > ray.t_min && t1 < ray.t_max) return float(t1);
    return std::nullopt;
  }

  void complete_hit(const Ray& ray, float t, unsigned, Vec2, SurfaceInteraction& si) const override {
    Vec3 local = ray.o + ray.d * t - c_;
    // Re-project onto the surface to remove the intersection's float error.
    local = local * (r_ / norm(local));
    fill(local, si);
    si.t = t;
  }

  float surface_area() const override { return 4.0f * kPi * r_ * r_; }

  // Of Mitsuba's u = φ/2π, v = θ/π: ∂p/∂u = 2π r sin θ (−sin φ, cos φ, 0),
  // ∂p/∂v = π r (cos θ cos φ, cos θ sin φ, −sin θ).
  bool has_uv_derivatives() const override { return true; }
  bool uv_derivatives(const SurfaceInteraction& si, Vec3& dp_du, Vec3& dp_dv) const override {
    const Vec3 n = (si.p - c_) / r_;
    const float sin_theta = std::sqrt(std::max(0.0f, 1.0f - n.z * n.z));
    if (!(sin_theta > 1e-6f)) return false;  // the poles: φ is undefined
    const float cos_phi = n.x / sin_theta, sin_phi = n.y / sin_theta;
    dp_du = Vec3(-sin_phi, cos_phi, 0.0f) * (2 * kPi * r_ * sin_theta);
    dp_dv = Vec3(n.z * cos_phi, n.z * sin_phi, -sin_theta) * (kPi * r_);
    return true;
  }

  ShapeSample sample_position(Vec2 u) const override {
    const Vec3 n = warp::square_to_uniform_sphere(u);
    return {c_ + n * r_, flip_ ? -n : n, 1.0f / surface_area()};
  }

  std::optional<ShapeSample> sample_direction(Vec3 ref, Vec2 u) const override {
    const Vec3 to_c = c_ - ref;
    const float dist2 = squared_norm(to_c);
    const float gap = cone_gap(dist2);
    if (!(gap > 0)) return Shape::sample_direction(ref, u);
    // θ from the cone's axis, uniform in cos θ over [cos θmax, 1] (1 − cos θ = u.x · gap), then
    // the point of the sphere that the direction θ meets first, by its angle α at the centre
    // from the axis's near pole (pbrt-v4 §6.2.4, with sin²θ from 1 − cos θ):
    //   cos α = sin²θ / sin θmax + cos θ √(1 − sin²θ / sin²θmax).
    // The point comes from the centre along a normal built to face the reference, so it lies on
    // the visible cap at any distance, where a ray cast would round onto the silhouette.
    const double sin2_max = double(r_) * r_ / dist2;
    const double one_minus_cos = double(u.x) * gap, sin2 = one_minus_cos * (2.0 - one_minus_cos);
    const double cos_theta = 1.0 - one_minus_cos;
    const double cos_alpha = std::clamp(sin2 / std::sqrt(sin2_max) + cos_theta * std::sqrt(std::max(0.0, 1.0 - sin2 / sin2_max)), -1.0, 1.0);
    const double sin_alpha = std::sqrt(std::max(0.0, 1.0 - cos_alpha * cos_alpha));
    const float phi = 2.0f * kPi * u.y;
    const Frame frame(to_c / std::sqrt(dist2));
    const Vec3 n = frame.to_world(Vec3(float(sin_alpha) * std::cos(phi), float(sin_alpha) * std::sin(phi), float(cos_alpha)));
    return ShapeSample{c_ - n * r_, flip_ ? n : -n, warp::square_to_uniform_cone_pdf_by_gap(gap)};
  }

  void surface_at(const ShapeSample& s, SurfaceInteraction& si) const override {
    Vec3 local = s.p - c_;
    local = local * (r_ / norm(local));
    fill(local, si);
  }

  float pdf_direction(Vec3 ref, const SurfaceInteraction& on_shape) const override {
    const float gap = cone_gap(squared_norm(c_ - ref));
    if (!(gap > 0)) return Shape::pdf_direction(ref, on_shape);
    return warp::square_to_uniform_cone_pdf_by_gap(gap);
  }

  std::string to_string() const override {
    return "sphere(center=(" + std::to_string(c_.x) + ", " + std::to_string(c_.y) + ", " +
           std::to_string(c_.z) + "), radius=" + std::to_string(r_) + ")";
  }

 private:
  // 1 − cos θmax of the sphere's cone of directions seen from distance² `dist2` to its centre,
  // or 0 where the cone is not used: from inside (or on) the sphere, where area sampling
  // covers every direction, and below a half-angle of 1e-6 rad, where the cone's density
  // nears float's range. It is formed as sin²θmax / (1 + cos θmax), without the cancellation
  // of 1 − cos θmax, which rounds away entirely below ~0.02° and costs digits long before:
  // small bright lights far away (Veach's MIS scene) are sampled by their cone at any distance,
  // where area sampling would waste half its samples on the back of the sphere.
  float cone_gap(float dist2) const {
    if (!(dist2 > r_ * r_ * 1.0001f)) return 0.0f;
    const float sin2_max = r_ * r_ / dist2;
    if (!(sin2_max > 1e-12f)) return 0.0f;
    return sin2_max / (1.0f + std::sqrt(1.0f - sin2_max));
  }

  void fill(Vec3 local, SurfaceInteraction& si) const {
    const Vec3 n = local / r_;
    si.p = c_ + local;
    si.n_geo = flip_ ? -n : n;
    si.shading = Frame(si.n_geo);
    // Mitsuba's parameterisation: u = φ / 2π, v = θ / π.
    float phi = std::atan2(n.y, n.x);
    if (phi < 0) phi += 2 * kPi;
    si.uv = Vec2(phi * kInvTwoPi, std::acos(std::clamp(n.z, -1.0f, 1.0f)) * kInvPi);
    si.shape = this;
  }

  Vec3 c_;
  float r_;
  bool flip_;
};

}  // namespace

std::unique_ptr<Shape> make_sphere_shape(Vec3 center, float radius, bool flip_normals) {
  return std::make_unique<SphereShape>(center, radius, flip_normals);
}

Plugin<ShapeFactory> sphere_shape_plugin() {
  return {"sphere",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<Shape> {
            const bool flip = node.get_bool("flip_normals", false);
            const Transform to_world = node.get_transform("to_world");
            const Vec3 center = node.get_point("center", Vec3(0, 0, 0));
            const double radius = node.get_float("radius", 1.0);
            if (!(radius > 0)) node.fail("", "radius must be positive, got " + std::to_string(radius));
            // Mitsuba applies to_world to the unit sphere about `center`: it must be a similarity.
            const Vec3 c = to_world.apply_point(center);
            const Vec3 ax = to_world.apply_vector(Vec3(1, 0, 0)), ay = to_world.apply_vector(Vec3(0, 1, 0)),
                       az = to_world.apply_vector(Vec3(0, 0, 1));
            const float sx = norm(ax), sy = norm(ay), sz = norm(az);
            if (std::fabs(sx - sy) > 1e-4f * sx || std::fabs(sx - sz) > 1e-4f * sx)
              node.fail("", "to_world of a sphere must scale uniformly (an ellipsoid is not a sphere)");
            return make_sphere_shape(c, float(radius) * sx, flip);
          },
          "An exact (analytic) sphere.",
          {{"center", "point", "0, 0, 0", "centre in object space"},
           {"radius", "float", "1", "radius in scene units, > 0"},
           {"to_world", "transform", "identity", "object to world; must scale uniformly"},
           {"flip_normals", "boolean", "false", "normals point in"}}};
}

}  // namespace spectra
