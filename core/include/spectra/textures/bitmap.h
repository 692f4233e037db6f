#pragma once
// `bitmap`: an image texture, as Mitsuba 3's plugin. Texture coordinates (after to_uv) put
// (0, 0) at the top left corner of the image and (1, 1) at the bottom right; texel (x, y) covers
// [x/W, (x+1)/W] × [y/H, (y+1)/H]. (Mitsuba's OBJ loader flips v for this; so does ours.)
//   - nearest: the texel under (u, v);
//   - bilinear: texel centres sit at ((x + ½)/W, (y + ½)/H) and the four around (u, v) are
//     blended. For an RGB reflectance the four texels' spectra are blended (Mitsuba 3 does the
//     same), so the result stays a valid reflectance.
// Indices outside the image wrap: repeat (tile), mirror (reflect at every edge) or clamp.
//
// Colour (Mitsuba 3's semantics): integer formats (PNG) are sRGB-encoded and decoded to linear
// unless `raw`. An RGB texel used as a reflectance becomes the Jakob–Hanika 2019 spectrum of its
// linear colour; the sigmoid coefficients are fitted once per texel at load. A grey texel is a
// uniform spectrum. As a scalar (eval_float; a film thickness, say) a bitmap must be grey, or RGB
// with raw = true, in which case its luminance is used; Mitsuba refuses the other cases as well.
// A reflectance texel outside [0, 1] (or any NaN/infinite texel) is refused, naming the texel.
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <texture type="bitmap" name="reflectance">
//     <string name="filename" value="textures/wood.png"/>
//     <string name="filter_type" value="nearest"/>
//   </texture>
#include <memory>
#include <string>

#include "spectra/textures/texture.h"
#include "spectra/textures/bitmap_file.h"

namespace spectra {

enum class BitmapFilter { Bilinear, Nearest };
enum class BitmapWrap { Repeat, Mirror, Clamp };

struct BitmapOptions {
  BitmapFilter filter = BitmapFilter::Bilinear;
  BitmapWrap wrap = BitmapWrap::Repeat;
  bool raw = false;
  UvTransform to_uv;
  std::string name;  // for to_string and messages (the file name)
};

// Throws std::invalid_argument naming the first bad texel (x, y) and its value.
std::shared_ptr<const Texture> make_reflectance_bitmap(const BitmapData& data, const BitmapOptions& options);
std::shared_ptr<const Texture> make_float_bitmap(const BitmapData& data, const BitmapOptions& options);
// Emitted radiance: an RGB texel as an illuminant (RgbIlluminantSpectrum: its sigmoid scaled,
// times D65), a grey one as its value times D65. Texels must be finite and non-negative.
std::shared_ptr<const Texture> make_illuminant_bitmap(const BitmapData& data, const BitmapOptions& options);

// The largest image a bitmap texture loads is InputLimits::max_image_texels of the scene
// (input_limits.h); the reflectance form keeps 16 bytes per texel.

}  // namespace spectra
