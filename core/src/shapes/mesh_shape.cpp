#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "spectra/shapes/shape.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/shapes/mesh.h"
#include "spectra/shapes/primitives.h"

namespace spectra {

namespace {

class MeshShape final : public Shape {
 public:
  MeshShape(TriangleMesh m, bool flip_normals, bool face_normals, std::string description)
      : mesh_(std::move(m)), flip_(flip_normals), description_(std::move(description)) {
    if (face_normals) mesh_.normals.clear();
    const size_t n = mesh_.triangle_count();
    // Unit face normals, once: every hit and every light sample needs one.
    face_normals_.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const uint32_t* idx = &mesh_.indices[3 * i];
      const Vec3 c = cross(mesh_.positions[idx[1]] - mesh_.positions[idx[0]],
                           mesh_.positions[idx[2]] - mesh_.positions[idx[0]]);
      const float len = norm(c);
      // Needle triangles whose cross product underflows still get a valid unit vector.
      const Vec3 unit = len > 0 ? c / len : Vec3(0, 0, 1);
      face_normals_[i] = flip_normals ? -unit : unit;
    }
    if (!mesh_.uvs.empty()) compute_dp_du();
    cdf_.resize(n);
    double total = 0;
    for (size_t i = 0; i < n; ++i) {
      total += triangle_area(i);
      cdf_[i] = total;
    }
    area_ = float(total);
    if (!(area_ > 0)) area_ = 0;
    for (const Vec3& p : mesh_.positions) bounds_.expand(p);
  }

  const TriangleMesh* mesh() const override { return &mesh_; }
  Bounds3 bounds() const override { return bounds_; }

  void complete_hit(const Ray& ray, float t, unsigned prim, Vec2 bary,
                    SurfaceInteraction& si) const override {
    const uint32_t* idx = &mesh_.indices[3 * size_t(prim)];
    const Vec3 &p0 = mesh_.positions[idx[0]], &p1 = mesh_.positions[idx[1]],
               &p2 = mesh_.positions[idx[2]];
    const float b1 = bary.x, b2 = bary.y, b0 = 1.0f - b1 - b2;
    si.t = t;
    // Interpolating the vertices is more accurate than o + t·d far from the origin.
    si.p = p0 * b0 + p1 * b1 + p2 * b2;
    (void)ray;
    const Vec3 ng = face_normals_[prim];
    si.n_geo = ng;
    Vec3 ns = ng;
    if (!mesh_.normals.empty()) {
      const Vec3 n = mesh_.normals[idx[0]] * b0 + mesh_.normals[idx[1]] * b1 +
                     mesh_.normals[idx[2]] * b2;
      const float len = norm(n);
      if (len > 0) ns = flip_ ? -(n / len) : n / len;
    }
    if (!mesh_.uvs.empty()) {
      si.uv = mesh_.uvs[idx[0]] * b0 + mesh_.uvs[idx[1]] * b1 + mesh_.uvs[idx[2]] * b2;
    } else {
      si.uv = Vec2(b1, b2);
    }
    si.shading = shading_frame(ns, prim);
    si.prim_index = prim;
    si.shape = this;
  }

  float surface_area() const override { return area_; }

  ShapeSample sample_position(Vec2 u) const override {
    // Pick a triangle by area, then reuse the remainder of u.x for the point inside it.
    const double target = double(u.x) * cdf_.back();
    size_t i = std::lower_bound(cdf_.begin(), cdf_.end(), target) - cdf_.begin();
    i = std::min(i, cdf_.size() - 1);
    const double lo = i == 0 ? 0.0 : cdf_[i - 1];
    const double width = cdf_[i] - lo;
    const float ux = width > 0 ? float(std::min((target - lo) / width, 0.99999994)) : 0.0f;
    const Vec2 b = warp::square_to_uniform_triangle(Vec2(ux, u.y));
    const uint32_t* idx = &mesh_.indices[3 * i];
    const Vec3 &p0 = mesh_.positions[idx[0]], &p1 = mesh_.positions[idx[1]],
               &p2 = mesh_.positions[idx[2]];
    ShapeSample s;
    s.p = p0 * (1.0f - b.x - b.y) + p1 * b.x + p2 * b.y;
    s.n = face_normals_[i];
    s.pdf = 1.0f / area_;
    s.prim = unsigned(i);
    s.bary = b;
    return s;
  }

  void surface_at(const ShapeSample& s, SurfaceInteraction& si) const override {
    complete_hit(Ray(), 0.0f, s.prim, s.bary, si);
  }

  std::string to_string() const override {
    return description_ + " (" + std::to_string(mesh_.triangle_count()) + " triangles)";
  }

 private:
  double triangle_area(size_t i) const {
    const uint32_t* idx = &mesh_.indices[3 * i];
    const Vec3 e1 = mesh_.positions[idx[1]] - mesh_.positions[idx[0]];
    const Vec3 e2 = mesh_.positions[idx[2]] - mesh_.positions[idx[0]];
    return 0.5 * double(norm(cross(e1, e2)));
  }

  // ∂p/∂u of each triangle (world space), from its positions and uvs: solving
  // p1 − p0 = Δu1·∂p/∂u + Δv1·∂p/∂v, p2 − p0 = Δu2·∂p/∂u + Δv2·∂p/∂v (pbrt-v4 §6.5.3).
  // Anisotropic BSDFs (morpho) orient along it. A triangle whose uvs are degenerate gets 0.
  void compute_dp_du() {
    const size_t n = mesh_.triangle_count();
    dp_du_.assign(n, Vec3());
    for (size_t i = 0; i < n; ++i) {
      const uint32_t* idx = &mesh_.indices[3 * i];
      const Vec3 dp1 = mesh_.positions[idx[1]] - mesh_.positions[idx[0]];
      const Vec3 dp2 = mesh_.positions[idx[2]] - mesh_.positions[idx[0]];
      const Vec2 duv1 = mesh_.uvs[idx[1]] - mesh_.uvs[idx[0]];
      const Vec2 duv2 = mesh_.uvs[idx[2]] - mesh_.uvs[idx[0]];
      const float det = duv1.x * duv2.y - duv1.y * duv2.x;
      if (!(std::fabs(det) > 1e-12f)) continue;
      const Vec3 d = (dp1 * duv2.y - dp2 * duv1.y) / det;
      if (is_finite(d)) dp_du_[i] = d;
    }
  }

  // The shading frame: s follows ∂p/∂u made orthogonal to the shading normal (Gram–Schmidt, as
  // Mitsuba 3's mesh does), t = n × s. Without uvs, or where ∂p/∂u is degenerate or parallel to
  // n, any frame around n will do: isotropic BSDFs do not depend on it.
  Frame shading_frame(Vec3 ns, unsigned prim) const {
    if (dp_du_.empty()) return Frame(ns);
    const Vec3 d = dp_du_[prim];
    const Vec3 s = d - ns * dot(ns, d);
    const float len = norm(s);
    if (!(len > 1e-6f * norm(d))) return Frame(ns);
    const Vec3 su = s / len;
    return Frame(su, cross(ns, su), ns);
  }

  TriangleMesh mesh_;
  bool flip_;
  std::vector<Vec3> dp_du_;  // per triangle, empty without uvs
  std::string description_;
  std::vector<Vec3> face_normals_;
  std::vector<double> cdf_;
  float area_ = 0;
  Bounds3 bounds_;
};

}  // namespace

std::unique_ptr<Shape> make_mesh_shape(TriangleMesh world_mesh, bool flip_normals,
                                       bool face_normals, std::string description) {
  if (world_mesh.indices.empty()) throw std::invalid_argument(description + ": mesh has no triangles");
  return std::make_unique<MeshShape>(std::move(world_mesh), flip_normals, face_normals,
                                     std::move(description));
}

namespace {

// obj, ply and serialized: a triangle mesh read from a file.
std::shared_ptr<Shape> build_mesh_file_shape(const SceneNode& node, BuildContext&) {
  const bool flip = node.get_bool("flip_normals", false);
  const Transform to_world = node.get_transform("to_world");
  const std::string path = node.get_path("filename");
  const bool face_normals = node.get_bool("face_normals", false);
  const bool flip_uv = node.get_bool("flip_tex_coords", true);
  const int shape_index = int(node.get_int("shape_index", 0));
  TriangleMesh m = node.type == "obj"   ? load_obj(path, node.limits)
                   : node.type == "ply" ? load_ply(path, node.limits)
                                        : load_serialized(path, shape_index, node.limits);
  if (node.type == "obj" && !flip_uv)
    for (Vec2& uv : m.uvs) uv.y = 1.0f - uv.y;
  // As Mitsuba 3: a mesh without normals is smooth-shaded unless it asks for flat faces.
  if (m.normals.empty() && !face_normals && !m.face_normals) compute_vertex_normals(m);
  return make_mesh_shape(transform_mesh(std::move(m), to_world), flip, face_normals, node.describe());
}

std::vector<ParameterDoc> mesh_file_parameters(bool obj, bool serialized) {
  std::vector<ParameterDoc> p = {
      {"filename", "string", "required", "the mesh file, relative to the scene folder"},
      {"to_world", "transform", "identity", "object to world"},
      {"face_normals", "boolean", "false", "flat shading; otherwise the file's normals, or smooth ones computed"},
      {"flip_normals", "boolean", "false", "turn the normals around"}};
  if (obj) p.push_back({"flip_tex_coords", "boolean", "true", "v → 1 − v, as Mitsuba 3"});
  if (serialized) p.push_back({"shape_index", "integer", "0", "which mesh of the file"});
  return p;
}

}  // namespace

Plugin<ShapeFactory> obj_shape_plugin() {
  return {"obj", build_mesh_file_shape, "A Wavefront OBJ triangle mesh.", mesh_file_parameters(true, false)};
}

Plugin<ShapeFactory> ply_shape_plugin() {
  return {"ply", build_mesh_file_shape, "A PLY triangle mesh (ASCII or binary).", mesh_file_parameters(false, false)};
}

Plugin<ShapeFactory> serialized_shape_plugin() {
  return {"serialized", build_mesh_file_shape, "A mesh of Mitsuba's zlib-compressed serialized format.",
          mesh_file_parameters(false, true)};
}

}  // namespace spectra
