#include "bsdfs/principled_parameters.h"

#include <cmath>

#include "spectra/textures/spectrum_property.h"

namespace spectra {

PrincipledWeight read_principled_weight(const SceneNode& node, const std::string& name, float max_allowed) {
  PrincipledWeight w;
  w.texture = float_texture(node, name, 0.0f, 0.0f, max_allowed);
  w.active = w.texture->max_value() > 0;
  return w;
}

float read_sampling_rate(const SceneNode& node, const std::string& name) {
  const double rate = node.get_float(name, 1.0);
  if (!(rate >= 0) || !std::isfinite(rate)) node.fail(name, "a sampling rate must be finite and ≥ 0");
  return float(rate);
}

PrincipledCommon read_principled_common(const SceneNode& node) {
  PrincipledCommon c;
  // Mitsuba 3's defaults: a mid-grey, mid-rough dielectric.
  c.base_color = reflectance_texture(node, "base_color", 0.5f);
  c.roughness = float_texture(node, "roughness", 0.5f, 0.0f, 1.0f);
  c.anisotropic = read_principled_weight(node, "anisotropic");
  c.spec_trans = read_principled_weight(node, "spec_trans");
  c.spec_tint = read_principled_weight(node, "spec_tint");
  c.sheen = read_principled_weight(node, "sheen");
  c.sheen_tint = read_principled_weight(node, "sheen_tint");
  c.flatness = read_principled_weight(node, "flatness");
  return c;
}

std::vector<ParameterDoc> principled_docs(const std::vector<ParameterDoc>& own) {
  std::vector<ParameterDoc> docs = {{"base_color", "spectrum, rgb, texture", "0.5", "reflectance, in [0, 1]"},
          {"roughness", "float, texture", "0.5", "in [0, 1]; GGX α = roughness² (at least 0.001)"},
          {"anisotropic", "float, texture", "0", "in [0, 1]; αx/αy = 1/(1 − 0.9 anisotropic)"},
          {"spec_tint", "float, texture", "0", "in [0, 1]; tints the dielectric reflection towards base_color"},
          {"sheen", "float, texture", "0", "in [0, 1]; grazing sheen"},
          {"sheen_tint", "float, texture", "0", "in [0, 1]; tints the sheen towards base_color"},
          {"flatness", "float, texture", "0", "in [0, 1]; diffuse → fake subsurface (Hanrahan–Krueger-like)"}};
  docs.insert(docs.end(), own.begin(), own.end());
  return docs;
}

std::string describe_weight(const char* name, const PrincipledWeight& w) {
  return w.active ? std::string(", ") + name + "=" + w.texture->to_string() : std::string();
}

std::string describe_principled_common(const PrincipledCommon& c) {
  return "base_color=" + c.base_color->to_string() + ", roughness=" + c.roughness->to_string() +
         describe_weight("anisotropic", c.anisotropic) + describe_weight("spec_trans", c.spec_trans) +
         describe_weight("spec_tint", c.spec_tint) + describe_weight("sheen", c.sheen) +
         describe_weight("sheen_tint", c.sheen_tint) + describe_weight("flatness", c.flatness);
}

}  // namespace spectra
