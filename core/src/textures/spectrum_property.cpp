#include "spectra/textures/spectrum_property.h"

#include <limits>
#include <cmath>
#include <cstdio>

#include "spectra/color/blackbody.h"
#include "spectra/scene/plugin_registry.h"
#include "textures/texture_node.h"

namespace spectra {

namespace {

using Role = SpectrumRole;

std::shared_ptr<Spectrum> from_values(const SceneNode& node, const std::string& name, const std::vector<double>& l,
                                      const std::vector<double>& v) {
  std::vector<float> lf(l.begin(), l.end()), vf(v.begin(), v.end());
  return node.with_parameter(name, [&] { return make_tabulated_spectrum(std::move(lf), std::move(vf)); });
}

// A comma-separated list of finite numbers in a string parameter (Mitsuba's `irregular` and
// `regular` spectra); SceneError naming the parameter and the item otherwise.
std::vector<double> number_list(const SceneNode& s, const std::string& key) {
  const std::string text = s.get_string(key);
  std::vector<double> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    char* stop = nullptr;
    const double v = std::strtod(item.c_str(), &stop);
    while (stop && (*stop == ' ' || *stop == '\t')) ++stop;
    if (stop == item.c_str() || *stop != '\0' || !std::isfinite(v))
      throw SceneError(s.loc, s.describe() + ": parameter '" + key + "': '" + item + "' is not a number");
    out.push_back(v);
    start = end + 1;
  }
  return out;
}

// 1e+20 and 3e+38 rather than std::to_string's 39 digits.
std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// A plain number: for an emitter, D65 of that luminance (white in sRGB), as Mitsuba 3 reads an
// emitter's float and its default (texture_d65); otherwise the same value at every wavelength.
// A `spectrum` value stays equal energy for both, as in Mitsuba. A negative or non-finite
// emission stays as it is, for the check below to name it.
std::shared_ptr<Spectrum> plain_number(float value, Role role) {
  if (role == Role::Illuminant && value >= 0 && std::isfinite(value)) return make_d65_spectrum(value);
  return make_uniform_spectrum(value);
}

std::shared_ptr<Spectrum> read(const SceneNode& node, const std::string& name, float def, Role role) {
  std::shared_ptr<Spectrum> result;
  SourceLocation loc = node.loc;
  if (const Property* p = node.find(name)) {
    loc = p->loc;
    switch (p->type) {
      case PropertyType::Float:
      case PropertyType::Integer:
        result = plain_number(float(p->number), role);
        break;
      case PropertyType::Rgb:
        if (!(p->vec.x >= 0 && p->vec.y >= 0 && p->vec.z >= 0) || !is_finite(p->vec))
          throw SceneError(p->loc, node.describe() + ": parameter '" + name + "': rgb components must be finite and non-negative");
        result = role == Role::Illuminant ? make_rgb_illuminant_spectrum(p->vec) : make_rgb_reflectance_spectrum(p->vec);
        if (role == Role::Reflectance && max_component(p->vec) > 1.0f)
          throw SceneError(p->loc, node.describe() + ": parameter '" + name + "': a reflectance rgb must lie in [0, 1]");
        break;
      case PropertyType::Spectrum:
        result = p->wavelengths_nm.empty() ? make_uniform_spectrum(float(p->values.empty() ? 0.0 : p->values[0]))
                                           : from_values(node, name, p->wavelengths_nm, p->values);
        break;
      default:
        throw SceneError(p->loc, node.describe() + ": parameter '" + name + "' must be a spectrum, rgb or float, not " +
                                     property_type_name(p->type));
    }
  } else if (auto child = node.child_named(name)) {
    loc = child->loc;
    if (child->category == "spectrum") {
      result = spectrum_plugins().build(*child, role);
    } else {
      throw SceneError(child->loc, node.describe() + ": parameter '" + name + "': " + child->category + " '" +
                                       child->type + "' is not supported here yet");
    }
  } else {
    result = plain_number(def, role);
  }
  if (role == Role::Illuminant) {
    // A light cannot emit negative power; it would subtract from the pixels it reaches. Nor
    // more than kMaxEmittedValue, whose products would overflow to Inf and NaN samples.
    for (float l = kLambdaMinNm; l <= kLambdaMaxNm; l += 1) {
      const float v = result->eval(l);
      if (!(v >= 0.0f) || !(v <= kMaxEmittedValue))
        throw SceneError(loc, node.describe() + ": parameter '" + name + "': an emitted spectrum must be finite and " +
                                  "non-negative over 360-830 nm, and at most " + short_number(kMaxEmittedValue) +
                                  " (its products would overflow single precision), got " +
                                  short_number(v) + " at " + std::to_string(int(l)) + " nm");
    }
  }
  if (role == Role::Reflectance) {
    const float m = result->max_value();
    if (!(m <= 1.0f + 1e-4f))
      throw SceneError(loc, node.describe() + ": parameter '" + name + "': a reflectance must not exceed 1 (max " +
                                std::to_string(m) + ")");
    float lo = 0;
    for (float l = kLambdaMinNm; l <= kLambdaMaxNm; l += 5) lo = std::min(lo, result->eval(l));
    if (lo < 0) throw SceneError(loc, node.describe() + ": parameter '" + name + "': a reflectance must not be negative");
  }
  return result;
}

std::string range_text(float lo, float hi) {
  return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

}  // namespace

std::shared_ptr<const Texture> reflectance_texture(const SceneNode& node, const std::string& name, float def) {
  if (const Property* p = node.find(name)) {
    auto spectrum = read(node, name, def, Role::Reflectance);
    // An rgb's scalar view is the luminance of the colour the scene gave, as for a bitmap texel.
    if (p->type == PropertyType::Rgb) return make_constant_texture(std::move(spectrum), luminance(p->vec));
    return make_constant_texture(std::move(spectrum));
  }
  auto child = node.child_named(name);
  if (!child || child->category != "texture") return make_constant_texture(read(node, name, def, Role::Reflectance));
  auto texture = build_texture_node(*child, TextureRole::Reflectance);
  const float lo = texture->min_value(), hi = texture->max_value();
  if (!(lo >= 0.0f && hi <= 1.0f + 1e-4f))
    throw SceneError(child->loc, node.describe() + ": parameter '" + name + "': " + child->describe() +
                                     " takes values in " + range_text(lo, hi) + ", but a reflectance must lie in [0, 1]");
  return texture;
}

std::shared_ptr<const Texture> illuminant_texture_or_null(const SceneNode& node, const std::string& name) {
  if (node.find(name)) return nullptr;
  auto child = node.child_named(name);
  if (!child || child->category != "texture") return nullptr;
  auto texture = build_texture_node(*child, TextureRole::Illuminant);
  if (!(texture->max_value() <= kMaxEmittedValue))
    throw SceneError(child->loc, node.describe() + ": parameter '" + name + "': " + child->describe() +
                                     " reaches " + short_number(texture->max_value()) + ", above the largest emitted value " +
                                     short_number(kMaxEmittedValue) + " (its products would overflow single precision)");
  return texture;
}

std::shared_ptr<const Texture> float_texture(const SceneNode& node, const std::string& name, float def,
                                             float min_allowed, float max_allowed) {
  std::shared_ptr<const Texture> texture;
  SourceLocation loc = node.loc;
  auto constant = [](float v) { return make_constant_texture(make_uniform_spectrum(v), v); };
  if (const Property* p = node.find(name)) {
    loc = p->loc;
    if (p->type == PropertyType::Float || p->type == PropertyType::Integer) {
      texture = constant(float(p->number));
    } else if (p->type == PropertyType::Spectrum && p->wavelengths_nm.empty()) {
      texture = constant(float(p->values.empty() ? 0.0 : p->values[0]));
    } else {
      throw SceneError(p->loc, node.describe() + ": parameter '" + name + "' must be a float or a texture, not " +
                                   (p->type == PropertyType::Spectrum ? std::string("a varying spectrum")
                                                                      : std::string(property_type_name(p->type))));
    }
  } else if (auto child = node.child_named(name)) {
    loc = child->loc;
    if (child->category == "texture") {
      texture = build_texture_node(*child, TextureRole::Float);
    } else if (child->category == "spectrum" && child->type == "uniform") {
      texture = constant(float(child->get_float("value", 1.0)));
    } else {
      throw SceneError(child->loc, node.describe() + ": parameter '" + name + "' must be a float or a texture, not " +
                                       child->describe());
    }
  } else {
    texture = constant(def);
  }
  // Infinite bounds pass only where the parameter allows any value: a mesh_attribute's values
  // are known only on its shape, and such a consumer (blendbsdf's weight) clamps them.
  const float lo = texture->min_value(), hi = texture->max_value();
  if (!(lo >= min_allowed) || !(hi <= max_allowed))
    throw SceneError(loc, node.describe() + ": parameter '" + name + "' takes values in " + range_text(lo, hi) +
                              ", outside the allowed " + range_text(min_allowed, max_allowed));
  return texture;
}

std::shared_ptr<const Texture> unit_weight_texture(const SceneNode& node, const std::string& name, float def) {
  auto texture = float_texture(node, name, def);
  const float lo = texture->min_value(), hi = texture->max_value();
  const bool known = !(lo == -std::numeric_limits<float>::infinity() && hi == std::numeric_limits<float>::infinity());
  if (known && !(lo >= 0 && hi <= 1))
    node.fail(name, "takes values in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], outside the allowed [0, 1]");
  return texture;
}

std::shared_ptr<Spectrum> reflectance_property(const SceneNode& node, const std::string& name, float def) {
  return read(node, name, def, Role::Reflectance);
}
std::shared_ptr<Spectrum> illuminant_property(const SceneNode& node, const std::string& name, float def) {
  return read(node, name, def, Role::Illuminant);
}
std::shared_ptr<Spectrum> unbounded_property(const SceneNode& node, const std::string& name, float def) {
  return read(node, name, def, Role::Unbounded);
}

}  // namespace spectra

namespace spectra {

std::vector<double> number_list_property(const SceneNode& node, const std::string& name) {
  return number_list(node, name);
}

}  // namespace spectra

namespace spectra {

Plugin<SpectrumFactory> uniform_spectrum_plugin() {
  return {"uniform", [](const SceneNode& s, Role) { return make_uniform_spectrum(float(s.get_float("value", 1.0))); },
          "The same value at every wavelength.", {{"value", "float", "1", "the value"}}};
}

Plugin<SpectrumFactory> d65_spectrum_plugin() {
  return {"d65", [](const SceneNode& s, Role) { return make_d65_spectrum(float(s.get_float("scale", 1.0))); },
          "CIE standard illuminant D65 of unit luminance.", {{"scale", "float", "1", "factor on the spectrum"}}};
}

namespace {

std::shared_ptr<Spectrum> srgb(const SceneNode& s, Role role) {
  const Property* p = s.find("color");
  if (!p) s.fail("", "missing parameter 'color'");
  if (s.type == "srgb_d65" || role == Role::Illuminant) return make_rgb_illuminant_spectrum(p->vec);
  return make_rgb_reflectance_spectrum(p->vec);
}

}  // namespace

Plugin<SpectrumFactory> srgb_spectrum_plugin() {
  return {"srgb", srgb,
          "An sRGB colour upsampled (Jakob & Hanika 2019); as an illuminant, times D65.",
          {{"color", "rgb", "required", "linear sRGB components, ≥ 0 (≤ 1 for a reflectance)"}}};
}

Plugin<SpectrumFactory> srgb_d65_spectrum_plugin() {
  return {"srgb_d65", srgb, "An sRGB colour upsampled times D65, whatever the role.",
          {{"color", "rgb", "required", "linear sRGB components, ≥ 0"}}};
}

Plugin<SpectrumFactory> irregular_spectrum_plugin() {
  return {"irregular",
          [](const SceneNode& s, Role) {
            // Mitsuba: comma-separated strings `wavelengths` and `values`.
            const auto l = number_list(s, "wavelengths"), v = number_list(s, "values");
            if (l.size() != v.size()) s.fail("", "'wavelengths' and 'values' differ in length");
            return from_values(s, "values", l, v);
          },
          "Values at given wavelengths, linear in between and 0 outside.",
          {{"wavelengths", "string", "required", "comma-separated wavelengths in nm, increasing"},
           {"values", "string", "required", "comma-separated values, one per wavelength"}}};
}

Plugin<SpectrumFactory> regular_spectrum_plugin() {
  return {"regular",
          [](const SceneNode& s, Role) {
            const double lo = s.get_float("wavelength_min", kLambdaMinNm), hi = s.get_float("wavelength_max", kLambdaMaxNm);
            const std::vector<double> v = number_list(s, "values");
            if (v.size() < 2 || !(hi > lo)) s.fail("", "needs 2+ values over a positive range");
            std::vector<double> l(v.size());
            for (size_t i = 0; i < v.size(); ++i) l[i] = lo + (hi - lo) * double(i) / double(v.size() - 1);
            return from_values(s, "values", l, v);
          },
          "Values at equally spaced wavelengths, linear in between and 0 outside.",
          {{"wavelength_min", "float", "360", "first wavelength, nm"},
           {"wavelength_max", "float", "830", "last wavelength, nm"},
           {"values", "string", "required", "comma-separated values, at least 2"}}};
}

Plugin<SpectrumFactory> blackbody_spectrum_plugin() {
  return {"blackbody",
          [](const SceneNode& s, Role) {
            const double temperature_K = s.get_float("temperature");
            const std::string normalize = s.get_string("normalize", "none");
            const double scale = s.get_float("scale", 1.0);
            BlackbodyNormalization n = BlackbodyNormalization::Raw;
            if (normalize == "peak") n = BlackbodyNormalization::PeakOne;
            else if (normalize == "luminance") n = BlackbodyNormalization::Luminance;
            else if (normalize != "none") s.fail("normalize", "'" + normalize + "' is not one of none, peak, luminance");
            // make_blackbody_spectrum's refusals name the parameter (temperature or scale).
            return make_blackbody_spectrum(temperature_K, n, scale);
          },
          "Planck's law in W·m⁻²·sr⁻¹·nm⁻¹ (blackbody.h), optionally normalised.",
          {{"temperature", "float", "required", "black-body temperature in kelvin, in [1, 1e7]"},
           {"normalize", "string", "none", "none (raw Planck radiance, Mitsuba 3's), peak (maximum over 360–830 nm is 1) "
                                           "or luminance (CIE Y = 1)"},
           {"scale", "float", "1", "factor applied after normalisation, finite and ≥ 0"}}};
}

}  // namespace spectra
