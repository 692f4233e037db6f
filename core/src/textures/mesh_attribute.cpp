// `mesh_attribute`: Mitsuba 3's texture that reads a mesh's own per-vertex or per-face data
// (src/textures/mesh_attribute.cpp), here the attributes of a PLY file (mesh.h, MeshAttribute):
// `name` is "vertex_<base>" or "face_<base>", a vertex attribute is interpolated with the hit's
// barycentric coordinates, a face attribute is constant over its triangle; `scale` multiplies it.
//   - as a float: one channel's value, or the luminance of three (linear sRGB);
//   - as a reflectance: one channel as a uniform spectrum, three as the Jakob–Hanika spectrum of
//     that colour; both clamped to [0, 1], which Mitsuba does not check.
// The scene builder checks that every shape using it has the attribute (scene_builder.cpp), so
// a lookup never misses; a point that is not on a mesh reads 0.
#include <algorithm>
#include <cmath>
#include <limits>

#include "spectra/color/rgb_to_spectrum.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/shapes/shape.h"
#include "spectra/textures/texture.h"
#include "textures/mesh_attribute.h"

namespace spectra {

namespace {

// Barycentric coordinates of p in triangle (a, b, c), by the normal equations of
// p − a = b1 (b − a) + b2 (c − a); the centre for a degenerate triangle.
Vec3 barycentrics(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 e1 = b - a, e2 = c - a, d = p - a;
  const float d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2), d1 = dot(d, e1), d2 = dot(d, e2);
  const float det = d11 * d22 - d12 * d12;
  if (!(std::fabs(det) > 0)) return Vec3(1.0f / 3, 1.0f / 3, 1.0f / 3);
  const float b1 = (d22 * d1 - d12 * d2) / det, b2 = (d11 * d2 - d12 * d1) / det;
  return Vec3(1 - b1 - b2, b1, b2);
}

class MeshAttributeTexture final : public Texture {
 public:
  MeshAttributeTexture(std::string name, float scale, bool reflectance)
      : name_(std::move(name)), scale_(scale), reflectance_(reflectance) {}

  SampledSpectrum eval(const SurfaceInteraction& si, const SampledWavelengths& w) const override {
    float v[3] = {};
    const int channels = lookup(si, v);
    if (channels == 3) return RgbToSpectrumTable::srgb().fetch(Vec3(v[0], v[1], v[2])).sample(w);
    return SampledSpectrum(bounded(v[0]));
  }
  float eval_float(const SurfaceInteraction& si) const override {
    float v[3] = {};
    const int channels = lookup(si, v);
    const float f = channels == 3 ? luminance(Vec3(v[0], v[1], v[2])) : v[0];
    return reflectance_ ? bounded(f) : f;
  }
  // As a float the values are the file's, known only once a shape is given.
  float min_value() const override { return reflectance_ ? 0.0f : -std::numeric_limits<float>::infinity(); }
  float max_value() const override { return reflectance_ ? 1.0f : std::numeric_limits<float>::infinity(); }
  std::string to_string() const override { return "mesh_attribute(" + name_ + ", scale " + std::to_string(scale_) + ")"; }

 private:
  float bounded(float v) const { return reflectance_ ? std::clamp(v, 0.0f, 1.0f) : v; }

  // Fills up to three channels, scaled; returns the attribute's channel count (0 when missing).
  int lookup(const SurfaceInteraction& si, float* out) const {
    const TriangleMesh* mesh = si.shape ? si.shape->mesh() : nullptr;
    const MeshAttribute* a = mesh ? mesh->attribute(name_) : nullptr;
    if (!a || si.prim_index >= mesh->triangle_count()) return 0;
    const int n = std::min(a->channels, 3);
    if (a->per_face) {
      for (int c = 0; c < n; ++c) out[c] = scale_ * a->values[size_t(si.prim_index) * size_t(a->channels) + size_t(c)];
      return a->channels;
    }
    const uint32_t* idx = &mesh->indices[3 * size_t(si.prim_index)];
    const Vec3 b = barycentrics(si.p, mesh->positions[idx[0]], mesh->positions[idx[1]], mesh->positions[idx[2]]);
    for (int c = 0; c < n; ++c) {
      const auto at = [&](int k) { return a->values[size_t(idx[k]) * size_t(a->channels) + size_t(c)]; };
      out[c] = scale_ * (b.x * at(0) + b.y * at(1) + b.z * at(2));
    }
    return a->channels;
  }

  std::string name_;
  float scale_;
  bool reflectance_;
};

}  // namespace

Plugin<TextureFactory> mesh_attribute_texture_plugin() {
  return {"mesh_attribute",
          [](const SceneNode& node, TextureRole role) -> std::shared_ptr<const Texture> {
            const std::string name = node.get_string("name", "");
            if (name.rfind("vertex_", 0) != 0 && name.rfind("face_", 0) != 0)
              node.fail("name", "must name a vertex_… or face_… attribute of the mesh, got '" + name + "'");
            const double scale = node.get_float("scale", 1.0);
            if (!std::isfinite(scale)) node.fail("scale", "must be finite");
            if (role == TextureRole::Illuminant)
              node.fail("", "a mesh attribute cannot be an emitted radiance here; use it as a reflectance or a float");
            return std::make_shared<MeshAttributeTexture>(name, float(scale), role == TextureRole::Reflectance);
          },
          "A mesh's own per-vertex or per-face data (a PLY file's extra properties), by name.",
          {{"name", "string", "required", "vertex_<name> or face_<name> (PLY properties <name>_0, <name>_1, … or <name>)"},
           {"scale", "float", "1", "multiplies the value"}}};
}

std::string mesh_attribute_problem(const SceneNode& texture, const Shape& shape) {
  const std::string name = texture.get_string("name", "");
  const TriangleMesh* mesh = shape.mesh();
  const MeshAttribute* a = mesh ? mesh->attribute(name) : nullptr;
  if (!a) {
    std::string has;
    if (mesh)
      for (const MeshAttribute& m : mesh->attributes) has += (has.empty() ? "" : ", ") + m.name;
    return "texture 'mesh_attribute' reads '" + name + "', which " + shape.to_string() + " does not have (" +
           (mesh ? (has.empty() ? "it has no attributes" : "it has: " + has) : "not a mesh") + ")";
  }
  if (a->channels != 1 && a->channels != 3)
    return "texture 'mesh_attribute' reads '" + name + "', of " + std::to_string(a->channels) +
           " channels; it reads 1 or 3";
  return "";
}

}  // namespace spectra
