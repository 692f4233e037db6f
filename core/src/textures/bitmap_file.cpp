#include "spectra/textures/bitmap_file.h"

#include <png.h>
// jpeglib.h needs FILE and size_t declared before it.
#include <cstdio>
#include <jpeglib.h>
#include <csetjmp>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "textures/exr_header_check.h"
#include "scene/file_bytes.h"
#include "textures/png_chunk_check.h"
#include "textures/png_errors.h"
#include "textures/stb_image_file.h"
#include "textures/texel_budget.h"

namespace spectra {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& reason) { fail_file("", path, reason); }

// ------------------------------------------------------------------------------------ PNG

using detail::PngStatus;
using detail::png_error_handler;
using detail::png_warning_handler;

// What decode_png leaves for its caller. The buffers belong to the caller: libpng reports
// errors by longjmp back into decode_png, so that function owns no C++ object whose destructor
// the jump could skip.
struct PngOut {
  std::vector<png_byte>* bytes;
  std::vector<png_bytep>* rows;
  png_uint_32 width = 0, height = 0;
  int channels = 0, bit_depth = 0;
};

bool decode_png(std::FILE* file, const InputLimits& limits, PngOut* out, PngStatus* status) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, status, png_error_handler,
                                           png_warning_handler);
  if (!png) {
    std::snprintf(status->message, sizeof status->message, "cannot create the libpng reader");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::snprintf(status->message, sizeof status->message, "cannot create the libpng info");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  const png_uint_32 w = png_get_image_width(png, info), h = png_get_image_height(png, info);
  if (const std::string excess = texel_excess(w, h, limits); !excess.empty()) {
    std::snprintf(status->message, sizeof status->message, "%s", excess.c_str());
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  const int color_type = png_get_color_type(png, info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  png_set_strip_alpha(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  out->width = w;
  out->height = h;
  out->channels = png_get_channels(png, info);
  out->bit_depth = png_get_bit_depth(png, info);
  const size_t row_bytes = png_get_rowbytes(png, info);
  out->bytes->resize(row_bytes * h);
  out->rows->resize(h);
  for (png_uint_32 y = 0; y < h; ++y) (*out->rows)[y] = out->bytes->data() + y * row_bytes;
  png_read_image(png, out->rows->data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

BitmapData load_png(const std::string& path, const InputLimits& limits) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) fail(path, std::string("cannot open: ") + std::strerror(errno));
  try {
    check_png_chunk_lengths(path);
  } catch (const std::runtime_error& e) {
    fail(path, e.what());
  }
  std::vector<png_byte> bytes;
  std::vector<png_bytep> rows;
  PngOut out{&bytes, &rows};
  PngStatus status;
  if (!decode_png(file.get(), limits, &out, &status)) fail(path, std::string("PNG: ") + status.message);
  if (out.channels != 1 && out.channels != 3)
    fail(path, "PNG with " + std::to_string(out.channels) + " channels after dropping alpha");
  BitmapData d;
  d.width = int(out.width);
  d.height = int(out.height);
  d.channels = out.channels;
  d.srgb_encoded = true;
  const size_t n = size_t(d.width) * d.height * d.channels;
  d.texels.resize(n);
  if (out.bit_depth == 16) {
    // PNG stores 16-bit samples big-endian.
    for (size_t i = 0; i < n; ++i) d.texels[i] = float((bytes[2 * i] << 8) | bytes[2 * i + 1]) / 65535.0f;
  } else {
    for (size_t i = 0; i < n; ++i) d.texels[i] = float(bytes[i]) / 255.0f;
  }
  return d;
}

// ----------------------------------------------------------------------------------- JPEG

struct JpegStatus {
  jpeg_error_mgr manager;  // first, so that libjpeg's error pointer is also ours
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX + 32] = "unknown libjpeg error";
  char warning[JMSG_LENGTH_MAX] = "";
};

void jpeg_error_exit(j_common_ptr info) {
  auto* status = reinterpret_cast<JpegStatus*>(info->err);
  (*info->err->format_message)(info, status->message);
  std::longjmp(status->jump, 1);
}

// Warnings (corrupt or truncated data, which libjpeg papers over) are kept and refused later.
void jpeg_emit_message(j_common_ptr info, int level) {
  auto* status = reinterpret_cast<JpegStatus*>(info->err);
  if (level < 0) {
    if (info->err->num_warnings++ == 0) (*info->err->format_message)(info, status->warning);
  }
}

struct JpegOut {
  std::vector<unsigned char>* bytes;
  unsigned width = 0, height = 0;
  int channels = 0;
};

// As decode_png: the buffers belong to the caller, since errors longjmp back here.
bool decode_jpeg(std::FILE* file, const InputLimits& limits, JpegOut* out, JpegStatus* status) {
  jpeg_decompress_struct info;
  info.err = jpeg_std_error(&status->manager);
  status->manager.error_exit = jpeg_error_exit;
  status->manager.emit_message = jpeg_emit_message;
  if (setjmp(status->jump)) {
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_stdio_src(&info, file);
  jpeg_read_header(&info, TRUE);
  if (const std::string excess = texel_excess(info.image_width, info.image_height, limits); !excess.empty()) {
    std::snprintf(status->message, sizeof status->message, "%s", excess.c_str());
    jpeg_destroy_decompress(&info);
    return false;
  }
  info.out_color_space = info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_start_decompress(&info);
  out->width = info.output_width;
  out->height = info.output_height;
  out->channels = info.output_components;
  const size_t row_bytes = size_t(out->width) * size_t(out->channels);
  out->bytes->resize(row_bytes * out->height);
  while (info.output_scanline < info.output_height) {
    JSAMPROW row = out->bytes->data() + size_t(info.output_scanline) * row_bytes;
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  const long warnings = info.err->num_warnings;
  jpeg_destroy_decompress(&info);
  if (warnings > 0) {
    std::snprintf(status->message, sizeof status->message, "corrupt data (%s)", status->warning);
    return false;
  }
  return true;
}

BitmapData load_jpeg(const std::string& path, const InputLimits& limits) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::vector<unsigned char> bytes;
  JpegOut out{&bytes};
  JpegStatus status;
  if (!decode_jpeg(file.get(), limits, &out, &status)) fail(path, std::string("JPEG: ") + status.message);
  if (out.channels != 1 && out.channels != 3)
    fail(path, "JPEG with " + std::to_string(out.channels) + " channels");
  BitmapData d;
  d.width = int(out.width);
  d.height = int(out.height);
  d.channels = out.channels;
  d.srgb_encoded = true;
  d.texels.resize(bytes.size());
  for (size_t i = 0; i < bytes.size(); ++i) d.texels[i] = float(bytes[i]) / 255.0f;
  return d;
}

// ------------------------------------------------------------------------------------ EXR

BitmapData load_exr(const std::string& path, const InputLimits& limits) {
  try {
    check_exr_header_sizes(path);
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const int64_t w = int64_t(window.max.x) - window.min.x + 1, h = int64_t(window.max.y) - window.min.y + 1;
    if (w <= 0 || h <= 0) fail(path, "EXR with an empty data window");
    if (const std::string excess = texel_excess(w, h, limits); !excess.empty()) fail(path, excess);
    const Imf::ChannelList& list = file.header().channels();
    std::vector<std::string> names;
    if (list.findChannel("R") && list.findChannel("G") && list.findChannel("B")) {
      names = {"R", "G", "B"};
    } else if (list.findChannel("Y")) {
      names = {"Y"};
    } else {
      std::string all;
      for (auto it = list.begin(); it != list.end(); ++it) all += std::string(all.empty() ? "" : ", ") + it.name();
      fail(path, "EXR has neither R, G, B nor Y channels (channels: " + (all.empty() ? "none" : all) + ")");
    }
    for (const std::string& name : names) {
      const Imf::Channel* c = list.findChannel(name);
      if (c->xSampling != 1 || c->ySampling != 1) fail(path, "EXR channel '" + name + "' is subsampled");
    }
    BitmapData d;
    d.width = int(w);
    d.height = int(h);
    d.channels = int(names.size());
    d.texels.assign(size_t(w) * size_t(h) * names.size(), 0.0f);
    Imf::FrameBuffer frame_buffer;
    const size_t stride = sizeof(float) * names.size();
    for (size_t c = 0; c < names.size(); ++c)
      frame_buffer.insert(names[c], Imf::Slice::Make(Imf::FLOAT, d.texels.data() + c, window, stride,
                                                     stride * size_t(w)));
    file.setFrameBuffer(frame_buffer);
    if (!file.isComplete()) fail(path, "EXR is incomplete (truncated?)");
    file.readPixels(window.min.y, window.max.y);
    return d;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind("\"" + path + "\"", 0) == 0) throw;
    fail(path, "EXR: " + what);
  } catch (const std::exception& e) {
    fail(path, std::string("EXR: ") + e.what());
  }
}

}  // namespace

float srgb_to_linear(float encoded) {
  const double c = encoded;
  return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

BitmapData load_bitmap_file(const std::string& path, const InputLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "file not found (or not a regular file)");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) fail(path, "cannot determine the file size: " + ec.message());
  if (const std::string excess = file_size_excess(size, limits.max_file_bytes); !excess.empty())
    fail(path, excess);
  unsigned char magic[8] = {};
  {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) fail(path, std::string("cannot open: ") + std::strerror(errno));
    if (std::fread(magic, 1, sizeof magic, file.get()) != sizeof magic) fail(path, "too short for an image file");
  }
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static const unsigned char kExr[4] = {0x76, 0x2f, 0x31, 0x01};
  if (std::memcmp(magic, kPng, 8) == 0) return load_png(path, limits);
  if (std::memcmp(magic, kExr, 4) == 0) return load_exr(path, limits);
  if (magic[0] == 0xff && magic[1] == 0xd8 && magic[2] == 0xff) return load_jpeg(path, limits);
  if (is_bmp_signature(magic, sizeof magic)) return load_bmp(path, limits);
  if (is_radiance_hdr_signature(magic, sizeof magic)) return load_radiance_hdr(path, limits);
  fail(path, "not a PNG, JPEG, OpenEXR, BMP or Radiance HDR file");
}

}  // namespace spectra
