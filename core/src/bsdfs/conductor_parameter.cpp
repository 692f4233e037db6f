#include "bsdfs/conductor_parameter.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "spectra/scene/scene_error.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

// n and k must be finite and non-negative where paths sample them.
void check_non_negative(const Spectrum& s, const char* name, const std::string& prefix) {
  for (float l = kLambdaMinNm; l <= kLambdaMaxNm; l += 1.0f) {
    const float v = s.eval(l);
    if (!(v >= 0) || !std::isfinite(v)) {
      std::ostringstream msg;
      msg << prefix << "parameter '" << name << "' must be finite and non-negative over 360-830 nm, got " << v << " at "
          << l << " nm";
      throw std::invalid_argument(msg.str());
    }
  }
}

}  // namespace

void check_conductor_index(const ConductorIndex& index, const std::string& plugin) {
  const std::string prefix = plugin.empty() ? "" : plugin + ": ";
  if (bool(index.eta) != bool(index.k)) throw std::invalid_argument(prefix + "eta and k must be given together");
  if (!index.eta) return;
  check_non_negative(*index.eta, "eta", prefix);
  check_non_negative(*index.k, "k", prefix);
}

ConductorIndex conductor_index_parameter(const SceneNode& node) {
  const bool has_index = node.has("eta") || node.has("k") || node.child_named("eta") || node.child_named("k");
  const bool has_material = node.has("material");
  const std::string material = node.get_string("material", "none");
  // The library's refusals (an unknown material, a negative n or k) name the parameter.
  return node.with_parameter("", [&] {
    ConductorIndex index;
    if (has_material && material != "none") {
      if (has_index) node.fail("", "give either 'material' or 'eta'/'k', not both");
      index = named_conductor_index(material);
    } else if (has_index) {
      index = {unbounded_property(node, "eta", 0.0f), unbounded_property(node, "k", 1.0f)};
    }
    check_conductor_index(index);
    return index;
  });
}

std::vector<ParameterDoc> conductor_index_docs() {
  return {{"material", "string", "none", "Au, Ag, Cu, Al (tables in core/data/conductors), or none = ideal mirror"},
          {"eta", "spectrum, float", "0", "real part n(λ) of the index (instead of material)"},
          {"k", "spectrum, float", "1", "imaginary part k(λ) ≥ 0 (instead of material)"},
          {"specular_reflectance", "spectrum, rgb, float", "1", "factor in [0, 1] (not physical, as Mitsuba)"}};
}

}  // namespace spectra
