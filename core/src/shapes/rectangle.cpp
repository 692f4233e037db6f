// `rectangle`: two triangles for Embree, sampled by solid angle with the area-preserving
// parameterisation of spherical rectangles of Ureña, Fajardo and King 2013 ("An Area-Preserving
// Parametrization for Spherical Rectangles", EGSR), §3–4. Next-event estimation towards a
// rectangular light then has a constant pdf 1/Ω over the light's solid angle Ω, instead of
// area sampling's dist²/cos, which removes most of its variance near the light.
#include <cmath>

#include "spectra/shapes/primitives.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

// The solid angle is a difference of angles near π/2, so it is computed in double precision.
// Below this solid angle (sr) even double round-off would show, and the light is small enough
// that area sampling has no more variance than solid-angle sampling.
constexpr double kMinSolidAngle = 1e-9;
// Approximate solid angle (sr) above which the spherical parameterisation is used.
constexpr float kSolidAngleSwitch = 0.3f;

struct D3 {
  double x, y, z;
};
D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 normalize(D3 a) {
  const double l = std::sqrt(dot(a, a));
  return {a.x / l, a.y / l, a.z / l};
}
double dot_d(Vec3 a, Vec3 b) { return double(a.x) * b.x + double(a.y) * b.y + double(a.z) * b.z; }

class RectangleShape final : public Shape {
 public:
  RectangleShape(const Transform& to_world, bool flip, std::string description)
      : mesh_(make_mesh_shape(transform_mesh(make_rectangle_mesh(), to_world), flip, false,
                              std::move(description))) {
    corner_ = to_world.apply_point(Vec3(-1, -1, 0));
    const Vec3 ex = to_world.apply_vector(Vec3(2, 0, 0)), ey = to_world.apply_vector(Vec3(0, 2, 0));
    ex_len_ = norm(ex);
    ey_len_ = norm(ey);
    x_ = ex / ex_len_;
    y_ = ey / ey_len_;
    // A shear turns the rectangle into a parallelogram, which the parameterisation cannot take.
    rectangular_ = std::fabs(dot_d(x_, y_)) < 1e-5;
    normal_ = mesh_->sample_position(Vec2(0.5f, 0.5f)).n;
    inv_area_ = 1.0f / mesh_->surface_area();
    center_ = corner_ + x_ * (0.5f * ex_len_) + y_ * (0.5f * ey_len_);
  }

  const TriangleMesh* mesh() const override { return mesh_->mesh(); }
  Bounds3 bounds() const override { return mesh_->bounds(); }
  void complete_hit(const Ray& ray, float t, unsigned prim, Vec2 bary, SurfaceInteraction& si) const override {
    mesh_->complete_hit(ray, t, prim, bary, si);
    si.shape = this;
  }
  float surface_area() const override { return mesh_->surface_area(); }
  // Uniform over the parallelogram corner + u·ex + v·ey: the same density as picking one of the
  // two triangles by area, without the search.
  ShapeSample sample_position(Vec2 u) const override {
    ShapeSample s;
    s.p = corner_ + x_ * (u.x * ex_len_) + y_ * (u.y * ey_len_);
    s.n = normal_;
    s.pdf = inv_area_;
    return s;
  }

  std::optional<ShapeSample> sample_direction(Vec3 ref, Vec2 u) const override {
    SphericalRectangle q;
    if (!setup(ref, q)) return Shape::sample_direction(ref, u);
    // Eq. 9–11: invert the solid angle of the sub-rectangle [x0, xu] for u.x ...
    const double au = u.x * q.S + q.k;
    const double fu = (std::cos(au) * q.b0 - q.b1) / std::sin(au);
    double cu = std::copysign(1.0, fu) / std::sqrt(fu * fu + q.b0 * q.b0);
    cu = std::clamp(cu, -1.0, 1.0);
    double xu = -(cu * q.z0) / std::sqrt(std::max(1e-300, 1.0 - cu * cu));
    xu = std::clamp(xu, q.x0, q.x1);
    // ... then the height along the chosen line for u.y (eq. 12–13).
    const double d = std::sqrt(xu * xu + q.z0 * q.z0);
    const double h0 = q.y0 / std::sqrt(d * d + q.y0 * q.y0), h1 = q.y1 / std::sqrt(d * d + q.y1 * q.y1);
    const double hv = h0 + u.y * (h1 - h0), hv2 = hv * hv;
    const double yv = hv2 < 1.0 - 1e-12 ? hv * d / std::sqrt(1.0 - hv2) : q.y1;
    ShapeSample s;
    s.p = ref + x_ * float(xu) + y_ * float(std::clamp(yv, q.y0, q.y1)) + q.z * float(q.z0);
    s.n = normal_;
    s.pdf = float(1.0 / q.S);
    return s;
  }

  float pdf_direction(Vec3 ref, const SurfaceInteraction& on_shape) const override {
    SphericalRectangle q;
    if (!setup(ref, q)) return Shape::pdf_direction(ref, on_shape);
    return float(1.0 / q.S);
  }

  // uv = (a, b) for p = corner + a·ex + b·ey (the mesh's uvs: (0, 0) at local (−1, −1)), solved
  // with the edges' Gram matrix so that a sheared rectangle gets it right too.
  void surface_at(const ShapeSample& s, SurfaceInteraction& si) const override {
    const Vec3 d = s.p - corner_;
    const double xy = dot_d(x_, y_), dx = dot_d(d, x_), dy = dot_d(d, y_), det = 1.0 - xy * xy;
    const double a = (dx - xy * dy) / det, b = (dy - xy * dx) / det;
    si.p = s.p;
    si.n_geo = normal_;
    si.shading = Frame(normal_);
    si.uv = Vec2(float(a / ex_len_), float(b / ey_len_));
    si.shape = this;
  }

  std::string to_string() const override { return "rectangle: " + mesh_->to_string(); }

 private:
  struct SphericalRectangle {
    Vec3 z;
    double x0, y0, z0, x1, y1;
    double b0, b1, k, S;
  };


  // The spherical rectangle seen from `ref` (§3), or false when it is degenerate.
  bool setup(Vec3 ref, SphericalRectangle& q) const {
    if (!rectangular_) return false;
    // Area · cos / dist² seen from ref: the solid angle of a small light.
    const Vec3 to_center = center_ - ref;
    // Compared squared, A·|n·d| > Ω·dist³ needs no square root.
    const float dist2 = squared_norm(to_center);
    const float projected = ex_len_ * ey_len_ * spectra::dot(normal_, to_center);
    if (!(projected * projected > kSolidAngleSwitch * kSolidAngleSwitch * dist2 * dist2 * dist2)) return false;
    Vec3 z = cross(x_, y_);
    const Vec3 d = corner_ - ref;
    q.x0 = dot_d(d, x_);
    q.y0 = dot_d(d, y_);
    q.z0 = dot_d(d, z);
    if (q.z0 > 0) q.z0 = -q.z0, z = -z;
    q.z = z;
    if (q.z0 > -1e-7 * (1.0 + std::fabs(q.x0) + std::fabs(q.y0))) return false;  // in the plane
    q.x1 = q.x0 + ex_len_;
    q.y1 = q.y0 + ey_len_;
    const D3 v00{q.x0, q.y0, q.z0}, v01{q.x0, q.y1, q.z0}, v10{q.x1, q.y0, q.z0}, v11{q.x1, q.y1, q.z0};
    const D3 n0 = normalize(cross(v00, v10)), n1 = normalize(cross(v10, v11)),
             n2 = normalize(cross(v11, v01)), n3 = normalize(cross(v01, v00));
    auto angle = [](D3 a, D3 b) { return std::acos(std::clamp(-dot(a, b), -1.0, 1.0)); };
    const double g0 = angle(n0, n1), g1 = angle(n1, n2), g2 = angle(n2, n3), g3 = angle(n3, n0);
    q.b0 = n0.z;
    q.b1 = n2.z;
    q.k = 2.0 * M_PI - g2 - g3;
    q.S = g0 + g1 - q.k;
    return q.S > kMinSolidAngle && std::isfinite(q.S);
  }

  std::unique_ptr<Shape> mesh_;
  Vec3 corner_, x_, y_, normal_, center_;
  float ex_len_, ey_len_, inv_area_;
  bool rectangular_;
};

}  // namespace

std::unique_ptr<Shape> make_rectangle_shape(const Transform& to_world, bool flip_normals,
                                            std::string description) {
  return std::make_unique<RectangleShape>(to_world, flip_normals, std::move(description));
}

Plugin<ShapeFactory> rectangle_shape_plugin() {
  return {"rectangle",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<Shape> {
            const bool flip = node.get_bool("flip_normals", false);
            return make_rectangle_shape(node.get_transform("to_world"), flip, node.describe());
          },
          "The square [-1, 1]² in the z = 0 plane, normal +z, placed by to_world.",
          {{"to_world", "transform", "identity", "object to world"},
           {"flip_normals", "boolean", "false", "turn the normal (and the emitting side) around"}}};
}

}  // namespace spectra
