#include "bsdfs/microfacet_parameter.h"

#include <cmath>
#include <sstream>

#include "spectra/scene/scene_error.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

float roughness(const SceneNode& node, const std::string& name) {
  if (auto child = node.child_named(name))
    node.fail(name, "a nested " + child->category + " is not supported; give a float");
  const double alpha = node.get_float(name);
  if (!std::isfinite(alpha) || !(alpha >= 0)) {
    std::ostringstream s;
    s << "must be a finite roughness >= 0, got " << alpha;
    node.fail(name, s.str());
  }
  return float(alpha);
}

}  // namespace

MicrofacetDistribution microfacet_parameter(const SceneNode& node, bool anisotropic) {
  const std::string distribution = node.get_string("distribution", "beckmann");
  if (distribution != "ggx" && distribution != "beckmann")
    node.fail("distribution", "'" + distribution + "' is not supported (supported: ggx, beckmann)");
  const MicrofacetType type = distribution == "beckmann" ? MicrofacetType::Beckmann : MicrofacetType::Ggx;
  const bool sample_visible = node.get_bool("sample_visible", true);
  const auto given = [&](const char* name) { return node.has(name) || node.child_named(name) != nullptr; };
  const bool has_u = given("alpha_u"), has_v = given("alpha_v");
  if (!anisotropic && (has_u || has_v))
    node.fail(has_u ? "alpha_u" : "alpha_v",
              "anisotropic roughness is not supported by " + node.type + " (as in Mitsuba 3); use 'alpha'");
  if (given("alpha")) {
    if (has_u || has_v)
      throw SceneError(node.loc, node.describe() + ": parameter 'alpha': give either 'alpha' or 'alpha_u'/'alpha_v', not both");
    const float alpha = roughness(node, "alpha");
    return MicrofacetDistribution(alpha, alpha, sample_visible, type);
  }
  if (has_u != has_v)
    throw SceneError(node.loc, node.describe() + ": parameter '" + std::string(has_u ? "alpha_u" : "alpha_v") +
                                   "' needs '" + (has_u ? "alpha_v" : "alpha_u") + "' too (anisotropic roughness)");
  if (has_u) return MicrofacetDistribution(roughness(node, "alpha_u"), roughness(node, "alpha_v"), sample_visible, type);
  return MicrofacetDistribution(0.1f, 0.1f, sample_visible, type);  // Mitsuba 3's default roughness
}

std::vector<ParameterDoc> microfacet_parameter_docs(bool anisotropic) {
  std::vector<ParameterDoc> p = {{"distribution", "string", "beckmann", "beckmann (as Mitsuba 3) or ggx (microfacet.h)"},
                                 {"alpha", "float", "0.1", "isotropic roughness (≥ 0, raised to 1e-4)"}};
  if (anisotropic)
    p.push_back({"alpha_u, alpha_v", "float", "—",
                 "anisotropic roughness along the tangent / bitangent; both or neither, not with alpha"});
  p.push_back({"sample_visible", "boolean", "true", "sample visible normals (Heitz 2018) or D(m) cos θm"});
  return p;
}

}  // namespace spectra
