#pragma once
// A float RGB image (linear sRGB) and its files: OpenEXR (float32 R,G,B with string header
// attributes), an 8-bit sRGB PNG preview, and reading EXRs back (references, env maps, tests).
#include <map>
#include <string>
#include <vector>

#include "spectra/math/vector.h"

namespace spectra {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<float> pixels;  // row-major, top row first, 3 floats per pixel
  Vec3 at(int x, int y) const {
    const float* p = &pixels[3 * (size_t(y) * width + x)];
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, Vec3 c) {
    float* p = &pixels[3 * (size_t(y) * width + x)];
    p[0] = c.x, p[1] = c.y, p[2] = c.z;
  }
  Vec3 mean() const;
};

// Writes float32 R,G,B (ZIP compression). `attributes` become string header attributes (e.g.
// "spectra" → JSON of scene parameters and render stats). Throws std::runtime_error naming the
// path on failure, std::invalid_argument (also naming it) for an image whose pixel count does
// not match its size or an attribute name that is empty or one of OpenEXR's own.
void write_exr(const std::string& path, const RgbImage& image,
               const std::map<std::string, std::string>& attributes = {});

// Reads the R,G,B channels of any EXR (half or float) as float. Throws std::runtime_error naming
// the path and the reason on failure.
RgbImage read_exr(const std::string& path);
std::map<std::string, std::string> read_exr_string_attributes(const std::string& path);

// 8-bit sRGB preview: multiplies by 2^exposure_stops, applies the sRGB transfer curve
// (IEC 61966-2-1), clamps to [0, 1] and rounds; NaN and negative values become 0. The file
// carries an sRGB chunk. Throws std::runtime_error naming the path on failure,
// std::invalid_argument for an inconsistent image or a non-finite exposure.
void write_png_preview(const std::string& path, const RgbImage& image, float exposure_stops = 0);

// Any number of named float channels (for AOVs, spectral layouts and tests). Planes are
// row-major, top row first, width·height floats each, in the order of `names`.
struct ExrChannels {
  int width = 0, height = 0;
  std::vector<std::string> names;
  std::vector<std::vector<float>> planes;
  // The plane called `name`, or nullptr.
  const std::vector<float>* find(const std::string& name) const;
};
// Writes float32 channels with ZIP compression. Throws std::invalid_argument for inconsistent
// sizes or bad/duplicate names, std::runtime_error naming the path when writing fails.
void write_exr_channels(const std::string& path, const ExrChannels& channels,
                        const std::map<std::string, std::string>& attributes = {});
// Reads every channel as float, in the file's (alphabetical) order. Throws std::runtime_error
// naming the path and the reason on failure.
ExrChannels read_exr_channels(const std::string& path);

}  // namespace spectra
