#include "spectra/render/image.h"

#include <png.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "textures/exr_header_check.h"
#include "render/exr_io.h"
#include "textures/png_errors.h"

namespace spectra {

namespace {

// Refuse to allocate for absurd headers (a corrupt or hostile file): 2^28 pixels is the film's
// own limit and already 3 GiB of RGB floats.
constexpr int64_t kMaxReadPixels = int64_t(1) << 28;

std::string channel_list(const Imf::ChannelList& channels) {
  std::string s;
  for (auto it = channels.begin(); it != channels.end(); ++it) {
    if (!s.empty()) s += ", ";
    s += it.name();
  }
  return s.empty() ? "none" : s;
}

// `path`, once its header's declared attribute sizes fit in the file (exr_header_check.h).
const char* checked(const std::string& path) {
  check_exr_header_sizes(path);
  return path.c_str();
}

// Opens `path`, checks the data window, and reads the requested channels into the given
// interleaved buffer. Errors are thrown as plain std::runtime_error with the reason only; the
// callers add the path.
struct OpenedExr {
  Imf::InputFile file;
  Imath::Box2i window;
  int width = 0, height = 0;
  explicit OpenedExr(const std::string& path) : file(checked(path)) {
    window = file.header().dataWindow();
    const int64_t w = int64_t(window.max.x) - window.min.x + 1;
    const int64_t h = int64_t(window.max.y) - window.min.y + 1;
    if (w <= 0 || h <= 0 || w * h > kMaxReadPixels)
      throw std::runtime_error("unsupported data window of " + std::to_string(w) + " × " +
                               std::to_string(h) + " pixels");
    width = int(w);
    height = int(h);
  }
  const Imf::Channel& channel(const std::string& name) {
    const Imf::Channel* c = file.header().channels().findChannel(name);
    if (!c)
      throw std::runtime_error("no '" + name + "' channel (channels: " +
                               channel_list(file.header().channels()) + ")");
    if (c->xSampling != 1 || c->ySampling != 1)
      throw std::runtime_error("channel '" + name + "' is subsampled, which is not supported");
    return *c;
  }
  void read(Imf::FrameBuffer& frame_buffer) {
    file.setFrameBuffer(frame_buffer);
    if (!file.isComplete()) throw std::runtime_error("the file is incomplete (truncated?)");
    file.readPixels(window.min.y, window.max.y);
  }
};

[[noreturn]] void rethrow_read_error(const char* what, const std::string& path,
                                     const std::exception& e) {
  throw std::runtime_error(std::string(what) + ": cannot read '" + path + "': " + e.what());
}

}  // namespace

namespace detail {

void check_image_size(const std::string& what, const std::string& path, int width, int height,
                      size_t floats, size_t floats_per_pixel) {
  if (width <= 0 || height <= 0 || int64_t(width) * height > kMaxReadPixels)
    throw std::invalid_argument(what + " '" + path + "': invalid image size " +
                                std::to_string(width) + " × " + std::to_string(height));
  const size_t expected = size_t(width) * size_t(height) * floats_per_pixel;
  if (floats != expected)
    throw std::invalid_argument(what + " '" + path + "': " + std::to_string(floats) +
                                " floats given, " + std::to_string(expected) + " expected for " +
                                std::to_string(width) + " × " + std::to_string(height) + " × " +
                                std::to_string(floats_per_pixel));
}

void write_float_exr(const std::string& what, const std::string& path, int width, int height,
                     const std::vector<ExrSliceView>& slices,
                     const std::map<std::string, std::string>& attributes) {
  Imf::Header header(width, height);
  header.compression() = Imf::ZIP_COMPRESSION;
  for (const auto& [name, value] : attributes) {
    if (name.empty() || header.find(name) != header.end())
      throw std::invalid_argument(what + " '" + path + "': attribute name '" + name +
                                  "' is empty or reserved by OpenEXR");
    header.insert(name, Imf::StringAttribute(value));
  }
  Imf::FrameBuffer frame_buffer;
  for (const ExrSliceView& s : slices) {
    if (s.name.empty() || header.channels().findChannel(s.name))
      throw std::invalid_argument(what + " '" + path + "': channel name '" + s.name +
                                  "' is empty or given twice");
    header.channels().insert(s.name, Imf::Channel(Imf::FLOAT));
    const size_t x_stride = sizeof(float) * s.pixel_stride;
    // OpenEXR's Slice takes a mutable pointer for both directions; output never writes to it.
    frame_buffer.insert(s.name, Imf::Slice(Imf::FLOAT,
                                           reinterpret_cast<char*>(const_cast<float*>(s.first)),
                                           x_stride, x_stride * size_t(width)));
  }
  bool opened = false;
  try {
    Imf::OutputFile file(path.c_str(), header);
    opened = true;
    file.setFrameBuffer(frame_buffer);
    file.writePixels(height);
  } catch (const std::exception& e) {
    if (opened) std::remove(path.c_str());  // no half-written image left behind
    throw std::runtime_error(what + ": cannot write '" + path + "': " + e.what());
  }
}

}  // namespace detail

Vec3 RgbImage::mean() const {
  const size_t n = size_t(std::max(width, 0)) * size_t(std::max(height, 0));
  if (n == 0 || pixels.size() < 3 * n) return {};
  double sum[3] = {0, 0, 0};
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) sum[c] += pixels[3 * i + c];
  return {float(sum[0] / n), float(sum[1] / n), float(sum[2] / n)};
}

const std::vector<float>* ExrChannels::find(const std::string& name) const {
  for (size_t i = 0; i < names.size() && i < planes.size(); ++i)
    if (names[i] == name) return &planes[i];
  return nullptr;
}

void write_exr(const std::string& path, const RgbImage& image,
               const std::map<std::string, std::string>& attributes) {
  detail::check_image_size("write_exr", path, image.width, image.height, image.pixels.size(), 3);
  std::vector<detail::ExrSliceView> slices;
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) slices.push_back({names[c], image.pixels.data() + c, 3});
  detail::write_float_exr("write_exr", path, image.width, image.height, slices, attributes);
}

void write_exr_channels(const std::string& path, const ExrChannels& channels,
                        const std::map<std::string, std::string>& attributes) {
  if (channels.names.size() != channels.planes.size() || channels.names.empty())
    throw std::invalid_argument("write_exr_channels '" + path + "': " +
                                std::to_string(channels.names.size()) + " names for " +
                                std::to_string(channels.planes.size()) + " planes");
  std::vector<detail::ExrSliceView> slices;
  for (size_t i = 0; i < channels.names.size(); ++i) {
    detail::check_image_size("write_exr_channels", path, channels.width, channels.height,
                             channels.planes[i].size(), 1);
    slices.push_back({channels.names[i], channels.planes[i].data(), 1});
  }
  detail::write_float_exr("write_exr_channels", path, channels.width, channels.height, slices,
                          attributes);
}

RgbImage read_exr(const std::string& path) {
  try {
    OpenedExr exr(path);
    RgbImage image;
    image.width = exr.width;
    image.height = exr.height;
    image.pixels.assign(3 * size_t(exr.width) * size_t(exr.height), 0.0f);
    Imf::FrameBuffer frame_buffer;
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
      exr.channel(names[c]);
      frame_buffer.insert(names[c],
                          Imf::Slice::Make(Imf::FLOAT, image.pixels.data() + c, exr.window,
                                           3 * sizeof(float), 3 * sizeof(float) * exr.width));
    }
    exr.read(frame_buffer);
    return image;
  } catch (const std::exception& e) {
    rethrow_read_error("read_exr", path, e);
  }
}

ExrChannels read_exr_channels(const std::string& path) {
  try {
    OpenedExr exr(path);
    ExrChannels channels;
    channels.width = exr.width;
    channels.height = exr.height;
    const Imf::ChannelList& list = exr.file.header().channels();
    for (auto it = list.begin(); it != list.end(); ++it) {
      exr.channel(it.name());
      channels.names.push_back(it.name());
    }
    channels.planes.resize(channels.names.size());
    Imf::FrameBuffer frame_buffer;
    for (size_t i = 0; i < channels.names.size(); ++i) {
      channels.planes[i].assign(size_t(exr.width) * size_t(exr.height), 0.0f);
      frame_buffer.insert(channels.names[i],
                          Imf::Slice::Make(Imf::FLOAT, channels.planes[i].data(), exr.window,
                                           sizeof(float), sizeof(float) * exr.width));
    }
    exr.read(frame_buffer);
    return channels;
  } catch (const std::exception& e) {
    rethrow_read_error("read_exr_channels", path, e);
  }
}

std::map<std::string, std::string> read_exr_string_attributes(const std::string& path) {
  try {
    Imf::InputFile file(checked(path));
    std::map<std::string, std::string> attributes;
    const Imf::Header& header = file.header();
    for (auto it = header.begin(); it != header.end(); ++it)
      if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
        attributes[it.name()] = s->value();
    return attributes;
  } catch (const std::exception& e) {
    rethrow_read_error("read_exr_string_attributes", path, e);
  }
}

// ---------------------------------------------------------------------------------------------
// PNG preview

namespace {

// IEC 61966-2-1 encoding of a linear value, after clamping to [0, 1]; NaN maps to 0.
double srgb_encode(double v) {
  if (!(v > 0.0)) return 0.0;
  if (v >= 1.0) return 1.0;
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

using detail::PngStatus;
using detail::png_error_handler;
using detail::png_warning_handler;

// libpng reports errors by longjmp, so this function holds no C++ object whose destructor the
// jump could skip. Returns false with status->message set on failure.
bool encode_png(std::FILE* file, int width, int height, png_bytep* rows, PngStatus* status) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, status, png_error_handler,
                              png_warning_handler);
  if (!png) {
    std::snprintf(status->message, sizeof status->message, "cannot create the libpng writer");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(status->message, sizeof status->message, "cannot create the libpng info");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_png_preview(const std::string& path, const RgbImage& image, float exposure_stops) {
  detail::check_image_size("write_png_preview", path, image.width, image.height,
                           image.pixels.size(), 3);
  if (!std::isfinite(exposure_stops))
    throw std::invalid_argument("write_png_preview '" + path + "': exposure_stops must be finite");
  const double scale = std::exp2(double(exposure_stops));
  const size_t row_bytes = 3 * size_t(image.width);
  std::vector<png_byte> bytes(row_bytes * size_t(image.height));
  for (size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = png_byte(std::lround(255.0 * srgb_encode(double(image.pixels[i]) * scale)));
  std::vector<png_bytep> rows(size_t(image.height));
  for (int y = 0; y < image.height; ++y) rows[y] = bytes.data() + size_t(y) * row_bytes;

  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file)
    throw std::runtime_error("write_png_preview: cannot open '" + path +
                             "' for writing: " + std::strerror(errno));
  PngStatus status;
  bool ok = encode_png(file, image.width, image.height, rows.data(), &status);
  if (std::fclose(file) != 0 && ok) {
    ok = false;
    std::snprintf(status.message, sizeof status.message, "%s", std::strerror(errno));
  }
  if (!ok) {
    std::remove(path.c_str());
    throw std::runtime_error("write_png_preview: cannot write '" + path + "': " +
                             status.message);
  }
}

}  // namespace spectra
