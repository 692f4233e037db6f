#include "spectra/render/scene_builder.h"

#include <map>
#include <set>

#include "spectra/bsdfs/diffuse.h"
#include "spectra/render/camera.h"
#include "spectra/render/integrator.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/color/spectrum.h"
#include "spectra/scene/scene_error.h"
#include "spectra/shapes/instance.h"
#include "textures/mesh_attribute.h"

namespace spectra {

namespace {

using NodePtr = std::shared_ptr<SceneNode>;

// The one walk over a scene description. Each plugin is built by its category's registry
// (plugin_registry.h); the walk decides only what goes where. build() makes a new RenderScene;
// rebuild() takes the same walk over a scene built from a description with the same geometry
// key and builds only its BSDFs and emitters (scene_builder.h).
class Builder final : public BuildContext {
 public:
  Builder(const SceneDescription& d, RenderScene* rebuilt, const CancelToken* cancel)
      : desc_(d), rebuilt_(rebuilt), cancel_(cancel) {}

  std::unique_ptr<RenderScene> build() {
    scene_ = std::make_unique<RenderScene>();
    walk();
    scene_->warnings = std::move(warnings_);
    scene_->geometry_key = geometry_key(desc_);
    scene_->commit(cancel_);
    return std::move(scene_);
  }

  // On any error `rebuilt_` is left as it was: replace_materials comes last.
  void rebuild() {
    walk();
    rebuilt_->replace_materials(std::move(bsdfs_), std::move(area_emitters_), std::move(emitters_));
  }

  std::shared_ptr<const Bsdf> bsdf(const SceneNode& node) override {
    auto cached = bsdf_cache_.find(&node);
    if (cached != bsdf_cache_.end()) return cached->second;
    std::shared_ptr<const Bsdf> built = bsdf_plugins().build(node, *this);
    bsdf_cache_[&node] = built;
    return built;
  }

  void warn(const std::string& message) override { warnings_.push_back(message); }

  std::shared_ptr<const ShapeGroup> shape_group(const SceneNode& node) override {
    auto cached = group_cache_.find(&node);
    if (cached != group_cache_.end()) return cached->second;
    std::vector<std::shared_ptr<Shape>> shapes;
    for (const NodePtr& child : node.children) {
      if (child->category != "shape")
        child->fail("", "a shapegroup holds only shapes (each shape's bsdf goes inside it)");
      if (child->type == "shapegroup" || child->type == "instance")
        child->fail("", "a shapegroup cannot hold a shapegroup or an instance");
      child->used = true;
      std::shared_ptr<Shape> shape = shape_plugins().build(*child, *this);
      shape->id = child->id;
      auto [bsdf, emitter] = materials(*child, *shape);
      if (emitter)
        child->fail("", "an emitter inside a shapegroup is not supported, as in Mitsuba 3: place the light outside the group");
      shape->bsdf = std::move(bsdf);
      shapes.push_back(std::move(shape));
    }
    if (shapes.empty()) node.fail("", "a shapegroup needs at least one shape");
    auto group = std::make_shared<const ShapeGroup>(std::move(shapes));
    group_cache_[&node] = group;
    return group;
  }

 private:
  bool rebuilding() const { return rebuilt_ != nullptr; }

  void walk() {
    const SceneNode& root = *desc_.root;
    NodePtr sensor_node, integrator_node;
    for (const NodePtr& child : root.children) {
      const std::string& c = child->category;
      // Declarations (bsdf, texture, spectrum, area emitters) count as used only when something
      // refers to them.
      const bool declaration = (c == "sampler" || c == "film" || c == "rfilter") && !child->id.empty();
      if (c != "bsdf" && c != "texture" && c != "spectrum" && c != "emitter" && !declaration) child->used = true;
      if (c == "shape") {
        if (cancel_ && cancel_->cancelled()) throw Cancelled();
        shape(*child);
      } else if (c == "emitter" && child->type == "area" && !child->id.empty()) {
        // Declared for reference by id (Mitsuba's cbox-spectral does this); each shape that
        // refers to it gets its own instance, which is built with the shape.
        continue;
      } else if (c == "emitter") {
        child->used = true;
        scene_emitter(emitter_plugins().build(*child, nullptr, *this));
      } else if (c == "sensor") {
        if (sensor_node) child->fail("", "a scene may have only one sensor");
        sensor_node = child;
      } else if (c == "integrator") {
        if (integrator_node) child->fail("", "a scene may have only one integrator");
        integrator_node = child;
      } else if (c == "bsdf" || c == "texture" || c == "spectrum") {
        // Declared for reference by id; built when a shape uses it.
      } else if (declaration) {
        // A sampler, film or rfilter declared by id for the sensor to `ref` (Mitsuba allows any
        // object at scene level): the sensor builds it where it is referenced.
      } else if (c == "sampler" || c == "film" || c == "rfilter") {
        throw SceneError(child->loc, "a " + c + " at scene level needs an id that the sensor refers to "
                                     "(<ref id=\"...\"/>), or it goes inside the sensor");
      } else {
        throw SceneError(child->loc, "'" + c + "' objects are not supported at scene level");
      }
    }
    if (!sensor_node) throw SceneError(root.loc, "the scene has no sensor");
    if (rebuilding()) {
      // Equal to what the scene was validated and built from (same geometry key).
      mark_used_except_materials(*sensor_node);
      if (integrator_node) mark_used_except_materials(*integrator_node);
    } else {
      sensor(*sensor_node);
      scene_->integrator = integrator_node ? integrator_plugins().build(*integrator_node)
                                           : make_path_integrator(-1, 5, false);
    }
    root.used = true;
    root.check_all_used();
  }

  void scene_emitter(std::shared_ptr<Emitter> emitter) {
    if (rebuilding()) emitters_.push_back(std::move(emitter));
    else scene_->add_emitter(std::move(emitter));
  }

  void shape(const SceneNode& node) {
    if (rebuilding()) {
      if (shape_index_ >= rebuilt_->shapes().size())
        throw std::invalid_argument("rebuild_materials: the scene has fewer shapes than the description");
      // A group's materials are part of the geometry key (geometry_key.cpp): unchanged here.
      if (node.type == "shapegroup") mark_all_used(node);
      else mark_used_except_materials(node);
      auto [bsdf, emitter] = materials(node, *rebuilt_->shapes()[shape_index_++]);
      bsdfs_.push_back(std::move(bsdf));
      area_emitters_.push_back(emitter);
      if (emitter) emitters_.push_back(std::move(emitter));
      return;
    }
    std::shared_ptr<Shape> shape = shape_plugins().build(node, *this);
    shape->id = node.id;
    auto [bsdf, emitter] = materials(node, *shape);
    shape->bsdf = std::move(bsdf);
    shape->emitter = std::move(emitter);
    scene_->add_shape(std::move(shape));
  }

  // The BSDF and area emitter nested in (or referenced by) a shape node.
  std::pair<std::shared_ptr<const Bsdf>, std::shared_ptr<const Emitter>> materials(const SceneNode& node,
                                                                                   const Shape& shape) {
    std::shared_ptr<const Bsdf> bsdf_built;
    std::shared_ptr<const Emitter> emitter;
    for (const NodePtr& child : node.children) {
      if (child->category == "bsdf") {
        if (bsdf_built) node.fail("", "a shape takes one bsdf");
        child->used = true;
        bsdf_built = bsdf(*child);
        check_mesh_attributes(*child, node, shape);
      } else if (child->category == "emitter") {
        if (emitter) node.fail("", "a shape takes one emitter");
        child->used = true;
        emitter = emitter_plugins().build(*child, &shape, *this);
      }
    }
    if (!bsdf_built) {
      // Mitsuba's default: a diffuse BSDF of reflectance 0.5.
      if (!default_bsdf_) default_bsdf_ = make_diffuse_bsdf(make_uniform_spectrum(0.5f));
      bsdf_built = default_bsdf_;
    }
    return {bsdf_built, emitter};
  }

  // Every mesh_attribute texture under a shape's BSDF must find its attribute on that shape,
  // and a bumpmap the shape's uv derivatives (a BSDF may be shared by shapes with and without
  // them), so that a render never reads what is missing.
  static void check_mesh_attributes(const SceneNode& bsdf_node, const SceneNode& shape_node, const Shape& shape) {
    std::vector<const SceneNode*> stack = {&bsdf_node};
    std::set<const SceneNode*> seen;
    while (!stack.empty()) {
      const SceneNode* n = stack.back();
      stack.pop_back();
      if (!seen.insert(n).second) continue;
      if (n->category == "bsdf" && n->type == "bumpmap" && !shape.has_uv_derivatives())
        throw SceneError(n->loc, "bsdf 'bumpmap' needs the surface's uv derivatives, which " + shape.to_string() +
                                     " does not give (meshes and spheres do); used by the " + shape_node.describe() +
                                     " at " + shape_node.loc.to_string());
      if (n->category == "texture" && n->type == "mesh_attribute") {
        const std::string problem = mesh_attribute_problem(*n, shape);
        if (!problem.empty())
          throw SceneError(n->loc, problem + "; used by the " + shape_node.describe() + " at " + shape_node.loc.to_string());
      }
      for (const NodePtr& c : n->children) stack.push_back(c.get());
    }
  }

  void sensor(const SceneNode& node) {
    NodePtr film_node, sampler_node;
    for (const NodePtr& child : node.children) {
      if (child->category == "film") film_node = child, child->used = true;
      if (child->category == "sampler") sampler_node = child, child->used = true;
    }
    sensor_plugins().require(node);  // an unknown sensor is reported before its film
    scene_->film = film_node ? film_plugins().build(*film_node, *this) : FilmSettings{};
    scene_->camera = sensor_plugins().build(node, scene_->film);
    scene_->sampler = sampler_node ? sampler_plugins().build(*sampler_node, *this) : SamplerSettings{};
  }

  static void mark_all_used(const SceneNode& node) {
    node.used = true;
    for (const Property& p : node.properties) p.used = true;
    for (const NodePtr& child : node.children) mark_all_used(*child);
  }

  static void mark_used_except_materials(const SceneNode& node) {
    node.used = true;
    for (const Property& p : node.properties) p.used = true;
    for (const NodePtr& child : node.children)
      if (child->category != "bsdf" && child->category != "emitter") mark_used_except_materials(*child);
  }

  const SceneDescription& desc_;
  RenderScene* rebuilt_;                 // the scene rebuild() updates; null for build()
  const CancelToken* cancel_;      // checked before each shape and by the BVH build; may be null
  std::unique_ptr<RenderScene> scene_;   // what build() makes
  std::map<const SceneNode*, std::shared_ptr<const Bsdf>> bsdf_cache_;
  std::map<const SceneNode*, std::shared_ptr<const ShapeGroup>> group_cache_;
  std::shared_ptr<const Bsdf> default_bsdf_;
  std::vector<std::string> warnings_;
  // What rebuild() gives the scene: per shape, then the scene's emitters in the scene's order.
  size_t shape_index_ = 0;
  std::vector<std::shared_ptr<const Bsdf>> bsdfs_;
  std::vector<std::shared_ptr<const Emitter>> area_emitters_, emitters_;
};

// Each build claims what it loads afresh: a description built twice is not counted twice.
void restart_scene_bytes(const SceneDescription& description) {
  if (description.limits.scene_bytes_claimed) description.limits.scene_bytes_claimed->store(0);
}

}  // namespace

std::unique_ptr<RenderScene> build_scene(const SceneDescription& description, const CancelToken* cancel) {
  if (!description.root) throw SceneError("empty scene description");
  restart_scene_bytes(description);
  return Builder(description, nullptr, cancel).build();
}

void rebuild_materials(RenderScene& scene, const SceneDescription& description) {
  if (!description.root) throw SceneError("empty scene description");
  if (scene.geometry_key != geometry_key(description))
    throw std::invalid_argument("rebuild_materials: the description changes more than materials and emitters");
  restart_scene_bytes(description);
  Builder(description, &scene, nullptr).rebuild();
}

std::string supported_plugins(const std::string& category) {
  static const std::map<std::string, std::function<std::string()>> registries = {
      {"bsdf", [] { return bsdf_plugins().supported(); }},
      {"emitter", [] { return emitter_plugins().supported(); }},
      {"shape", [] { return shape_plugins().supported(); }},
      {"sensor", [] { return sensor_plugins().supported(); }},
      {"film", [] { return film_plugins().supported(); }},
      {"rfilter", [] { return rfilter_plugins().supported(); }},
      {"sampler", [] { return sampler_plugins().supported(); }},
      {"integrator", [] { return integrator_plugins().supported(); }},
      {"spectrum", [] { return spectrum_plugins().supported(); }},
      {"texture", [] { return texture_plugins().supported(); }},
  };
  auto it = registries.find(category);
  return it == registries.end() ? "none" : it->second();
}

}  // namespace spectra
