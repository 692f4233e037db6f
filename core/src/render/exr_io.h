#pragma once
// Internal: the one OpenEXR writer behind write_exr, write_exr_channels and write_spectral_exr.
// Channels are float32 slices with arbitrary strides, so interleaved buffers (RGB triples,
// spectral bins per pixel) are written without copying them into planes.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace spectra::detail {

struct ExrSliceView {
  std::string name;
  const float* first = nullptr;  // pixel (0, 0)
  size_t pixel_stride = 1;       // floats between horizontally adjacent pixels
};

// Writes a width × height scanline EXR (ZIP compression) whose channels are `slices`, row
// stride width·pixel_stride, plus string attributes. `what` names the caller in messages.
// Throws std::invalid_argument for bad sizes or names, std::runtime_error naming the path when
// OpenEXR fails.
void write_float_exr(const std::string& what, const std::string& path, int width, int height,
                     const std::vector<ExrSliceView>& slices,
                     const std::map<std::string, std::string>& attributes);

// Validates image dimensions for writing; throws std::invalid_argument naming `what` and path.
void check_image_size(const std::string& what, const std::string& path, int width, int height,
                      size_t floats, size_t floats_per_pixel);

}  // namespace spectra::detail
