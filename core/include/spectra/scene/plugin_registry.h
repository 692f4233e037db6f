#pragma once
// The plugins a scene may name: one registry per category (bsdf, emitter, shape, ...), each an
// explicit list of {name → factory, parameter table} written in one function
// (core/src/scene/registry/). Dispatch, the "supported: ..." of an unknown-plugin error, and the plugin
// reference docs/plugins.md (generated, checked by plugin_reference_test) all read these lists,
// so none of them is kept in step by hand.
//
// A new plugin is its own file, which defines `Plugin<...> foo_plugin()` (name, factory,
// parameter table), and one line naming foo_plugin() in its category's list. There is no static
// self-registration: with a static library the linker drops the object files nothing refers to,
// and their registrations with them (Nori's NORI_REGISTER_CLASS has this problem).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "spectra/scene/scene_description.h"

namespace spectra {

class Bsdf;
class Emitter;
class FresnelTerm;
class Integrator;
class Camera;
class Shape;
class ShapeGroup;
class Spectrum;
class Texture;
struct FilmSettings;
struct PixelFilter;
struct SamplerSettings;

// One row of a plugin's parameter table, as docs/plugins.md prints it.
struct ParameterDoc {
  std::string name, type, default_value, meaning;
};

template <typename Factory>
struct Plugin {
  Plugin(std::string name_, Factory build_, std::string summary_ = {}, std::vector<ParameterDoc> parameters_ = {},
         std::vector<std::string> aliases_ = {})
      : name(std::move(name_)), build(std::move(build_)), summary(std::move(summary_)),
        parameters(std::move(parameters_)), aliases(std::move(aliases_)) {}

  std::string name;
  Factory build;
  std::string summary;                  // one sentence for the reference
  std::vector<ParameterDoc> parameters;
  std::vector<std::string> aliases;     // other names (Mitsuba's) of the same plugin
};

template <typename Factory>
class PluginRegistry {
 public:
  PluginRegistry(std::string category, std::vector<Plugin<Factory>> plugins)
      : category_(std::move(category)), plugins_(std::move(plugins)) {}

  const std::string& category() const { return category_; }
  const std::vector<Plugin<Factory>>& plugins() const { return plugins_; }

  // By name or alias; nullptr when none has it.
  const Plugin<Factory>* find(const std::string& type) const {
    for (const Plugin<Factory>& p : plugins_) {
      if (p.name == type) return &p;
      for (const std::string& a : p.aliases)
        if (a == type) return &p;
    }
    return nullptr;
  }

  // Every name, aliases after the plugin they stand for: "independent, sobol (also ldsampler)".
  std::string supported() const {
    std::string s;
    for (const Plugin<Factory>& p : plugins_) {
      s += (s.empty() ? "" : ", ") + p.name;
      std::string also;
      for (const std::string& a : p.aliases) also += (also.empty() ? "" : ", ") + a;
      if (!also.empty()) s += " (also " + also + ")";
    }
    return s.empty() ? "none" : s;
  }

  // The plugin `node` names; SceneError at the node for an unknown type.
  const Plugin<Factory>& require(const SceneNode& node) const {
    const Plugin<Factory>* plugin = find(node.type);
    if (!plugin)
      throw SceneError(node.loc, "unknown " + category_ + " plugin '" + node.type + "' (supported: " + supported() + ")");
    return *plugin;
  }

  // Builds `node` with the plugin it names. What a library call below the plugin's builder
  // refuses (std::invalid_argument, or std::runtime_error from a file) becomes a SceneError at
  // the node (SceneNode::with_parameter).
  template <typename... Args>
  auto build(const SceneNode& node, Args&&... args) const {
    const Plugin<Factory>& plugin = require(node);
    return node.with_parameter("", [&] { return plugin.build(node, std::forward<Args>(args)...); });
  }

 private:
  std::string category_;
  std::vector<Plugin<Factory>> plugins_;
};

// What a plugin's builder may ask of the scene walk (scene_builder.cpp).
class BuildContext {
 public:
  virtual ~BuildContext() = default;
  // A nested or referenced BSDF, built once however many shapes use it.
  virtual std::shared_ptr<const Bsdf> bsdf(const SceneNode& node) = 0;
  // A `shapegroup` node's shapes with their materials, built once however many instances use it.
  // Contexts that build no scene (a test's BSDF builder) refuse it.
  virtual std::shared_ptr<const ShapeGroup> shape_group(const SceneNode& node) {
    node.fail("", "a shapegroup is built only within a scene");
  }
  // Accepted-but-ignored input, with its file:line (RenderScene::warnings).
  virtual void warn(const std::string& message) = 0;
};

// What a texture is read as: a reflectance in [0, 1], a float, or an emitted radiance (an RGB
// texel upsampled as Mitsuba 3 does, unbounded and without D65: make_illuminant_bitmap).
enum class TextureRole { Reflectance, Float, Illuminant };
enum class SpectrumRole { Reflectance, Illuminant, Unbounded };

using BsdfFactory = std::function<std::shared_ptr<const Bsdf>(const SceneNode&, BuildContext&)>;
// The bases a thinfilm or multilayer coating may lie on, given the coating's Fresnel term.
using CoatedBaseFactory = std::function<std::unique_ptr<Bsdf>(const SceneNode&, std::shared_ptr<const FresnelTerm>)>;
// `shape` is the shape an emitter is nested in, or null at scene level.
using EmitterFactory = std::function<std::shared_ptr<Emitter>(const SceneNode&, const Shape* shape, BuildContext&)>;
using ShapeFactory = std::function<std::shared_ptr<Shape>(const SceneNode&, BuildContext&)>;
using TextureFactory = std::function<std::shared_ptr<const Texture>(const SceneNode&, TextureRole)>;
using SpectrumFactory = std::function<std::shared_ptr<Spectrum>(const SceneNode&, SpectrumRole)>;
using SensorFactory = std::function<std::unique_ptr<Camera>(const SceneNode&, const FilmSettings&)>;
using FilmFactory = std::function<FilmSettings(const SceneNode&, BuildContext&)>;
using RfilterFactory = std::function<PixelFilter(const SceneNode&)>;
using SamplerFactory = std::function<SamplerSettings(const SceneNode&, BuildContext&)>;
using IntegratorFactory = std::function<std::unique_ptr<Integrator>(const SceneNode&)>;

const PluginRegistry<BsdfFactory>& bsdf_plugins();
const PluginRegistry<CoatedBaseFactory>& coated_base_plugins();
const PluginRegistry<EmitterFactory>& emitter_plugins();
const PluginRegistry<ShapeFactory>& shape_plugins();
const PluginRegistry<TextureFactory>& texture_plugins();
const PluginRegistry<SpectrumFactory>& spectrum_plugins();
const PluginRegistry<SensorFactory>& sensor_plugins();
const PluginRegistry<FilmFactory>& film_plugins();
const PluginRegistry<RfilterFactory>& rfilter_plugins();
const PluginRegistry<SamplerFactory>& sampler_plugins();
const PluginRegistry<IntegratorFactory>& integrator_plugins();

// docs/plugins.md: every category's plugins with their summaries and parameter tables.
std::string plugin_reference_markdown();

}  // namespace spectra
