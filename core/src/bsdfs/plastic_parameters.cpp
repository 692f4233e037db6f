#include "bsdfs/plastic_parameters.h"


#include "bsdfs/ior_parameter.h"
#include "spectra/bsdfs/plastic.h"
#include "spectra/scene/scene_error.h"
#include "spectra/textures/spectrum_property.h"

namespace spectra {

namespace {

// A constant index: Mitsuba's plastics have one η, and a dispersive coating would need the lobe
// tables (roughplastic) per wavelength.
double constant_index(const SceneNode& node, const std::string& name, double default_eta) {
  const auto ior = ior_parameter(node, name, default_eta);
  if (ior->dispersive())
    node.fail(name, "a dispersive index (" + ior->to_string() + ") is not supported by " + node.type +
                        "; give a number or a Mitsuba name");
  return ior->eta(550.0);
}

}  // namespace

PlasticParameters read_plastic_parameters(const SceneNode& node) {
  PlasticParameters p;
  // Mitsuba 3's defaults: polypropylene inside, air outside.
  const double int_ior = constant_index(node, "int_ior", 1.49);
  const double ext_ior = constant_index(node, "ext_ior", 1.000277);
  // The factories (make_plastic_bsdf, make_roughplastic_bsdf) judge the relative index.
  p.eta = float(int_ior / ext_ior);
  p.eta_parameter = node.has("int_ior") || !node.has("ext_ior") ? "int_ior" : "ext_ior";
  p.diffuse_reflectance = reflectance_texture(node, "diffuse_reflectance", 0.5f);
  if (node.has("specular_reflectance") || node.child_named("specular_reflectance"))
    p.specular_reflectance = reflectance_texture(node, "specular_reflectance", 1.0f);
  p.nonlinear = node.get_bool("nonlinear", false);
  return p;
}

}  // namespace spectra
