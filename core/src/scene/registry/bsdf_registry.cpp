// The bsdf plugins a scene may name, in the order the reference lists them. Each is defined in
// its own file (core/src/bsdfs); a new one is a declaration and an entry here (plugin_registry.h).
#include "spectra/bsdfs/conductor.h"
#include "spectra/bsdfs/dielectric.h"
#include "spectra/bsdfs/principled.h"
#include "spectra/bsdfs/roughconductor.h"
#include "spectra/bsdfs/roughdielectric.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

Plugin<BsdfFactory> diffuse_plugin();
Plugin<BsdfFactory> twosided_plugin();
Plugin<BsdfFactory> blendbsdf_plugin();
Plugin<BsdfFactory> bumpmap_plugin();
Plugin<BsdfFactory> mask_plugin();
Plugin<BsdfFactory> conductor_plugin();
Plugin<BsdfFactory> roughconductor_plugin();
Plugin<BsdfFactory> dielectric_plugin();
Plugin<BsdfFactory> roughdielectric_plugin();
Plugin<BsdfFactory> thindielectric_plugin();
Plugin<BsdfFactory> plastic_plugin();
Plugin<BsdfFactory> roughplastic_plugin();
Plugin<BsdfFactory> thinfilm_plugin();
Plugin<BsdfFactory> multilayer_plugin();
Plugin<BsdfFactory> layer_plugin();
Plugin<BsdfFactory> morpho_plugin();
Plugin<BsdfFactory> principled_plugin();
Plugin<BsdfFactory> principledthin_plugin();

const PluginRegistry<BsdfFactory>& bsdf_plugins() {
  static const PluginRegistry<BsdfFactory> registry("bsdf", {
      diffuse_plugin(),
      twosided_plugin(),
      blendbsdf_plugin(),
      bumpmap_plugin(),
      mask_plugin(),
      conductor_plugin(),
      roughconductor_plugin(),
      dielectric_plugin(),
      roughdielectric_plugin(),
      thindielectric_plugin(),
      plastic_plugin(),
      roughplastic_plugin(),
      thinfilm_plugin(),
      multilayer_plugin(),
      layer_plugin(),
      morpho_plugin(),
      principled_plugin(),
      principledthin_plugin()});
  return registry;
}

const PluginRegistry<CoatedBaseFactory>& coated_base_plugins() {
  // The plugins above that can lie under a thinfilm or multilayer coating (coated_base.h).
  static const PluginRegistry<CoatedBaseFactory> registry(
      "coated base bsdf",
      {{"dielectric", [](const SceneNode& n, std::shared_ptr<const FresnelTerm> t) { return build_dielectric_bsdf(n, std::move(t)); }},
       {"conductor", [](const SceneNode& n, std::shared_ptr<const FresnelTerm> t) { return build_conductor_bsdf(n, std::move(t)); }},
       {"roughdielectric",
        [](const SceneNode& n, std::shared_ptr<const FresnelTerm> t) { return build_roughdielectric_bsdf(n, std::move(t)); }},
       {"roughconductor",
        [](const SceneNode& n, std::shared_ptr<const FresnelTerm> t) { return build_roughconductor_bsdf(n, std::move(t)); }},
       {"principled",
        [](const SceneNode& n, std::shared_ptr<const FresnelTerm> t) { return build_principled_bsdf(n, std::move(t)); }}});
  return registry;
}

}  // namespace spectra
