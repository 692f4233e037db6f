#pragma once
// Reading the image files that textures and environment maps are made of: PNG (8 or 16 bits
// per channel, grey or RGB, with or without alpha, palette; via libpng), JPEG (baseline or
// progressive, grey or colour; via libjpeg), OpenEXR (half or float; channels R, G, B or a
// single Y; via OpenEXR), BMP (8-bit sRGB like PNG) and Radiance HDR (RGBE, linear; both via
// stb_image). The format is recognised by the file's signature, not its extension.
// Alpha is dropped: no plugin here reads it.
//
// Texel values are returned as stored, without decoding: integer formats give code / (2^bits −
// 1) in [0, 1] and carry the sRGB transfer curve (`srgb_encoded`), which the caller undoes with
// srgb_to_linear unless the scene asks for raw data. EXR and HDR values are linear already. A JPEG whose
// data libjpeg reports as corrupt (it would fill the rest with grey) is refused.
#include <cstdint>
#include <string>
#include <vector>

#include "spectra/scene/input_limits.h"

namespace spectra {

struct BitmapData {
  int width = 0, height = 0;
  int channels = 0;           // 1 (grey, Y) or 3 (RGB)
  std::vector<float> texels;  // row-major, top row first, `channels` floats per texel
  bool srgb_encoded = false;  // PNG, JPEG: yes; EXR: no
  float at(int x, int y, int c) const { return texels[(size_t(y) * width + x) * channels + c]; }
};

// Refuses a file over limits.max_file_bytes before reading it, and an image declaring more than
// limits.max_image_texels texels before allocating anything for it (the message names the
// limit). Throws std::runtime_error "<path>: <reason>" for a missing, unreadable, corrupt,
// truncated or unsupported file (e.g. an EXR without R, G, B or Y channels).
BitmapData load_bitmap_file(const std::string& path, const InputLimits& limits);

// The sRGB electro-optical transfer function (IEC 61966-2-1): c/12.92 up to 0.04045, else
// ((c + 0.055)/1.055)^2.4.
float srgb_to_linear(float encoded);

}  // namespace spectra
