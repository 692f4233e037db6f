#pragma once
// What decoding an image may cost, checked from its header before anything is allocated for it:
// shared by every image reader (bitmap_file.cpp, stb_image_file.cpp).
#include <cstdint>
#include <string>

#include "spectra/scene/input_limits.h"

namespace spectra {

// What one texel costs while it loads: up to three floats kept, and the decoder's buffer of up
// to three 16-bit samples (or one float per channel).
constexpr uint64_t kBytesPerTexel = 3 * sizeof(float) + 3 * sizeof(uint16_t);

// Why an image of w × h texels, as its header declares, may not be decoded, or "": checked
// against max_image_texels and claimed against the scene's max_scene_bytes before decoding.
std::string texel_excess(int64_t w, int64_t h, const InputLimits& limits);

}  // namespace spectra
