#include "bsdfs/ior_parameter.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bsdfs/ior_spectrum_node.h"
#include "spectra/scene/scene_error.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

// int_ior / ext_ior: a number, a Mitsuba name, "glass:<name>", a `<spectrum>` (uniform or
// tabulated), or a nested sellmeier / cauchy / irregular / uniform spectrum plugin.
std::shared_ptr<const IorSpectrum> ior_parameter(const SceneNode& node, const std::string& name,
                                                 double default_eta) {
  if (auto child = node.child_named(name)) return ior_from_spectrum_node(node, name, *child);
  const Property* p = node.find(name);
  double value = default_eta;
  if (p) {
    switch (p->type) {
      case PropertyType::Float:
      case PropertyType::Integer:
        value = p->number;
        break;
      case PropertyType::Spectrum:
        if (!p->wavelengths_nm.empty()) return ior_from_tabulated_property(node, *p);
        if (p->values.size() != 1) node.fail(name, "needs one uniform value or (nm:index) pairs");
        value = p->values[0];
        break;
      case PropertyType::String: {
        const std::string prefix = "glass:";
        try {
          if (p->text.compare(0, prefix.size(), prefix) == 0) return make_named_glass(p->text.substr(prefix.size()));
          value = named_constant_ior(p->text);
        } catch (const std::invalid_argument& e) {
          node.fail(name, std::string(e.what()) + " (or \"glass:<name>\" with a glass from: " + [] {
            std::string s;
            for (const std::string& g : named_glass_names()) s += (s.empty() ? "" : ", ") + g;
            return s;
          }() + ")");
        }
        break;
      }
      default:
        node.fail(name, std::string("must be a float or a string, not ") + property_type_name(p->type));
    }
  }
  if (!std::isfinite(value) || !(value > 0))
    node.fail(name, "an index of refraction must be finite and positive, got " + format_number(value));
  return make_constant(value);
}

void reject_coated_ext_ior(const SceneNode& node) {
  if (node.has("ext_ior"))
    node.fail("ext_ior", "a coated base takes its exterior index from the coating; set ext_ior on the coating");
}

std::shared_ptr<const IorSpectrum> ext_ior_parameter(const SceneNode& node, bool coated, double default_eta) {
  if (!coated) return ior_parameter(node, "ext_ior", default_eta);
  reject_coated_ext_ior(node);
  return nullptr;
}

std::string ior_forms() {
  return "a number, a Mitsuba name (vacuum, air, water, bk7, diamond, ...), \"glass:<name>\" for a dispersive glass (bk7, fused-silica, sapphire, diamond, water, sf11), a nested sellmeier, cauchy, irregular or uniform spectrum, or a tabulated spectrum";
}

std::vector<ParameterDoc> dielectric_interface_docs(const std::string& transmittance_meaning) {
  return {{"int_ior", "float, string or spectrum", "bk7 (1.5046)", "interior index: " + ior_forms()},
          {"ext_ior", "same", "air (1.000277)", "exterior index, same forms"},
          {"specular_reflectance", "spectrum, rgb, float", "1", "factor on reflection, in [0, 1] (not physical, as Mitsuba)"},
          {"specular_transmittance", "spectrum, rgb, float", "1", transmittance_meaning}};
}

}  // namespace spectra
