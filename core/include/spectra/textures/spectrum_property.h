#pragma once
// Reads a spectral parameter of a plugin in any of the forms Mitsuba 3 accepts: a float, an
// `rgb`, a `spectrum` property (uniform, λ:value pairs or a file), or a nested spectrum plugin
// (`uniform`, `regular`, `irregular`, `d65`, `srgb`, `blackbody`). The role decides what `rgb` means:
// a reflectance is upsampled and bounded to [0, 1]; an illuminant is upsampled times D65. For an
// illuminant a plain float (and the default) is D65 of that luminance, as Mitsuba 3's
// texture_d65; a `spectrum` value is the same at every wavelength for both roles.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "spectra/scene/scene_description.h"
#include "spectra/color/spectrum.h"
#include "spectra/textures/texture.h"

namespace spectra {

// The largest spectral value an emitter may have anywhere in 360–830 nm (radiance in
// W·m⁻²·sr⁻¹·nm⁻¹, intensity in W·sr⁻¹·nm⁻¹, after every scale). A path sample multiplies it by
// throughputs, 1/pdf and the CIE matching functions in single precision: 1e20 leaves 10^18 of
// headroom below FLT_MAX, where a radiance of 3e38 overflowed to Inf and NaN samples. The
// brightest physical sources are far below (the Sun ~2e4, a 10^6 K blackbody ~5e15).
constexpr float kMaxEmittedValue = 1e20f;

// SceneError when a reflectance could exceed 1 or is negative.
std::shared_ptr<Spectrum> reflectance_property(const SceneNode& node, const std::string& name,
                                               float default_value);
// SceneError when the spectrum is negative, not finite or above kMaxEmittedValue somewhere.
std::shared_ptr<Spectrum> illuminant_property(const SceneNode& node, const std::string& name,
                                              float default_value);
// An unbounded, non-emissive spectral parameter (e.g. an index of refraction).
std::shared_ptr<Spectrum> unbounded_property(const SceneNode& node, const std::string& name,
                                             float default_value);

// A parameter that may vary over the surface: any of the forms above (wrapped as a constant
// texture, which costs one indirection per lookup) or a nested or referenced `<texture>`
// (checkerboard, bitmap). SceneError, at the parameter's file:line, when a reflectance could
// leave [0, 1].
std::shared_ptr<const Texture> reflectance_texture(const SceneNode& node, const std::string& name,
                                                   float default_value);
// An emitted radiance that may vary over the surface: illuminant_property's forms, or a nested
// or referenced `<texture>` read as an illuminant (TextureRole::Illuminant). Null when the
// parameter is not a texture, so that the caller keeps its uniform spectrum's faster path.
// SceneError, at the texture's file:line, when its values could exceed kMaxEmittedValue.
std::shared_ptr<const Texture> illuminant_texture_or_null(const SceneNode& node, const std::string& name);
// A scalar parameter that may vary over the surface (a film thickness in nm, a roughness): a
// float, a uniform spectrum, or a texture read through eval_float (a bitmap's single channel, or
// the luminance of a raw RGB one). SceneError, at the parameter's file:line, when its values can
// leave [min_allowed, max_allowed]; the message names both ranges.
std::shared_ptr<const Texture> float_texture(const SceneNode& node, const std::string& name,
                                             float default_value,
                                             float min_allowed = -std::numeric_limits<float>::infinity(),
                                             float max_allowed = std::numeric_limits<float>::infinity());
// A weight in [0, 1] (blendbsdf's weight, mask's opacity): float_texture's forms, refused by
// name when its bounds are known and leave [0, 1]; a mesh_attribute's (known only on its shape)
// is let through for the consumer to clamp where it reads it, as Mitsuba clamps.
std::shared_ptr<const Texture> unit_weight_texture(const SceneNode& node, const std::string& name, float default_value);
// A comma-separated list of finite numbers in a string parameter (Mitsuba's `irregular` and
// `regular` spectra, also read for tabulated indices of refraction); SceneError naming the
// parameter and the item otherwise.
std::vector<double> number_list_property(const SceneNode& node, const std::string& name);

}  // namespace spectra
