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

}  // namespace spectra
