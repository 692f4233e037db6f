#pragma once
// Texture: a material parameter that varies over a surface, looked up at the hit's texture
// coordinates (SurfaceInteraction::uv). A texture is built for one role by the readers of
// spectrum_property.h, which also wrap a plain spectrum or float as a constant texture, so a
// plugin holds one Texture per parameter whatever the scene wrote:
//   - `eval` gives the spectral value at the hero wavelengths (a reflectance, ...);
//   - `eval_float` gives the scalar value (a film thickness in nm, a roughness, ...): the value
//     itself for scalar data, the luminance Y of colour data (Y of linear sRGB, 0.2126 R +
//     0.7152 G + 0.0722 B; for a spectrum, its Y under D65, so a white reflectance gives 1).
// Bounds (min_value, max_value) hold for both over the whole surface and every wavelength in
// [360, 830] nm; the readers check them (a reflectance must stay in [0, 1]).
//
// Plugins (Mitsuba 3 names and parameters): `checkerboard` (textures/checkerboard.h) and
// `bitmap` (textures/bitmap.h).
#include <memory>
#include <string>

#include "spectra/math/ray.h"
#include "spectra/color/sampled_spectrum.h"
#include "spectra/color/sampled_wavelengths.h"
#include "spectra/color/spectrum.h"
#include "spectra/math/transform.h"

namespace spectra {

// The texel grid of an image texture, as Mitsuba 3's Texture::resolution: what a projector
// takes its aspect ratio and sampling grid from. 1 × 1 for a texture without texels.
struct TexelResolution {
  int width = 1, height = 1;
};

class Texture {
 public:
  virtual ~Texture() = default;
  virtual TexelResolution resolution() const { return {}; }
  // ∂/∂u and ∂/∂v of eval_float at si.uv (per unit of uv), for bump maps (Mitsuba's
  // eval_1_grad). The default takes central differences a hundredth of a texel wide, which is
  // exact inside a bilinear cell and for the constant pieces of nearest or procedural textures.
  virtual Vec2 eval_float_gradient(const SurfaceInteraction& si) const;
  virtual SampledSpectrum eval(const SurfaceInteraction& si, const SampledWavelengths& w) const = 0;
  virtual float eval_float(const SurfaceInteraction& si) const = 0;
  virtual float min_value() const = 0;
  virtual float max_value() const = 0;
  virtual std::string to_string() const = 0;
};

// A spectrum that is the same everywhere on the surface. `scalar` is what eval_float returns
// (the float a scene gave, or the spectrum's luminance: see luminance_under_d65).
std::shared_ptr<const Texture> make_constant_texture(std::shared_ptr<Spectrum> spectrum,
                                                     float scalar);
// The common case: a constant spectral texture whose scalar is the spectrum's luminance.
std::shared_ptr<const Texture> make_constant_texture(std::shared_ptr<Spectrum> spectrum);

// Y of a reflectance spectrum under D65, ∫ s·D65·ȳ dλ / ∫ D65·ȳ dλ over the 1 nm CIE table:
// 1 for a white reflectance, the value itself for a uniform spectrum.
float luminance_under_d65(const Spectrum& s);
// Y of linear sRGB (IEC 61966-2-1, the Y row of its RGB → XYZ matrix).
inline float luminance(Vec3 rgb) { return 0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z; }

// Mitsuba 3's `to_uv`: an affine map of texture coordinates, u' = a·u + b·v + c and
// v' = d·u + e·v + f. A scene gives it as a 4×4 `transform`; as Mitsuba documents for to_uv,
// the z row and column are dropped, so `scale`, `translate` and `rotate z` act on (u, v).
struct UvTransform {
  float a = 1, b = 0, c = 0, d = 0, e = 1, f = 0;
  static UvTransform from_transform(const Transform& t);
  Vec2 apply(Vec2 uv) const { return {a * uv.x + b * uv.y + c, d * uv.x + e * uv.y + f}; }
  bool is_identity() const { return a == 1 && b == 0 && c == 0 && d == 0 && e == 1 && f == 0; }
};

}  // namespace spectra
