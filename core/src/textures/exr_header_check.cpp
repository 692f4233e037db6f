#include "textures/exr_header_check.h"

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace spectra {

namespace {

constexpr uint32_t kExrMagic = 20000630;       // 0x762f3101, little-endian on disk
constexpr uint32_t kMultiPartFlag = 1u << 12;  // the version field's "multipart" bit
// Attribute and type names are at most 255 bytes (with the long-names bit; 31 without).
constexpr int kMaxNameBytes = 256;

class HeaderReader {
 public:
  explicit HeaderReader(const std::string& path) : in_(path, std::ios::binary) {
    if (!in_) throw std::runtime_error("cannot open the file");
    in_.seekg(0, std::ios::end);
    size_ = uint64_t(in_.tellg());
    in_.seekg(0);
  }

  uint32_t u32() {
    unsigned char b[4];
    if (!in_.read(reinterpret_cast<char*>(b), 4)) throw std::runtime_error("the OpenEXR header is cut short");
    return uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
  }

  // A null-terminated name; "" is the null byte that ends a header (or the list of headers).
  std::string name() {
    std::string s;
    for (int i = 0; i < kMaxNameBytes; ++i) {
      const int c = in_.get();
      if (c == std::char_traits<char>::eof()) throw std::runtime_error("the OpenEXR header is cut short");
      if (c == 0) return s;
      s += char(c);
    }
    throw std::runtime_error("an OpenEXR header attribute name is longer than 255 bytes");
  }

  // Moves past `bytes` more bytes, refusing to when the file has fewer.
  void skip(uint64_t bytes, const std::string& attribute) {
    const uint64_t remaining = size_ - uint64_t(in_.tellg());
    if (bytes > remaining)
      throw std::runtime_error("OpenEXR header attribute '" + attribute + "' declares " + std::to_string(bytes) +
                               " bytes, but the file has only " + std::to_string(remaining) + " after it");
    in_.seekg(std::streamoff(bytes), std::ios::cur);
  }

  // Moves past an attribute's value the way OpenEXR 3.1's Header::readFrom reads it: a known
  // type of fixed size takes its size whatever the file declares, a channel list runs to its
  // empty name, and the rest (string, vectors, unknown types) take the declared size, which is
  // what OpenEXR allocates. A string vector's strings and a preview's pixels are sized again
  // inside; each must fit in the file.
  void skip_value(const std::string& attribute, const std::string& type) {
    const uint32_t declared = u32();
    if (declared > uint32_t(INT32_MAX))  // the size field is a signed int in the format
      throw std::runtime_error("OpenEXR header attribute '" + attribute + "' has a negative size");
    if (const int fixed = fixed_size(type); fixed > 0) return skip(uint64_t(fixed), attribute);
    if (type == "chlist") {
      // Each channel: its name, then pixel type, pLinear + 3 reserved bytes, x and y sampling.
      while (!name().empty()) skip(16, attribute);
      return;
    }
    if (type == "preview") {
      const uint64_t width = u32(), height = u32();
      return skip(4 * width * height, attribute);
    }
    if (type == "stringvector") {
      // OpenEXR reads a length and then that many bytes while it has read less than the
      // declared size, so the last length may come from past the vector's end: as here.
      const uint64_t end = uint64_t(in_.tellg()) + declared;
      while (uint64_t(in_.tellg()) < end) skip(u32(), attribute);
      return;
    }
    skip(declared, attribute);
  }

 private:
  // The bytes OpenEXR reads for a value of a fixed-size type (OpenEXR file layout, "Attribute
  // data types"), 0 for the others.
  static int fixed_size(const std::string& type) {
    static const std::pair<const char*, int> kSizes[] = {
        {"box2i", 16}, {"box2f", 16}, {"chromaticities", 32}, {"compression", 1}, {"double", 8},
        {"envmap", 1}, {"float", 4}, {"int", 4}, {"keycode", 28}, {"lineOrder", 1}, {"m33f", 36},
        {"m33d", 72}, {"m44f", 64}, {"m44d", 128}, {"rational", 8}, {"tiledesc", 9}, {"timecode", 8},
        {"v2i", 8}, {"v2f", 8}, {"v2d", 16}, {"v3i", 12}, {"v3f", 12}, {"v3d", 24}, {"deepImageState", 1}};
    for (const auto& [name, size] : kSizes)
      if (type == name) return size;
    return 0;
  }

  std::ifstream in_;
  uint64_t size_ = 0;
};

}  // namespace

void check_exr_header_sizes(const std::string& path) {
  HeaderReader r(path);
  if (r.u32() != kExrMagic) return;  // not OpenEXR: OpenEXR's own message says so
  const uint32_t version = r.u32();
  const bool multi_part = (version & kMultiPartFlag) != 0;
  for (;;) {
    std::string attribute = r.name();
    if (attribute.empty()) return;  // single part: the header's end; multi part: no more headers
    do {
      const std::string type = r.name();
      r.skip_value(attribute, type);
      attribute = r.name();
    } while (!attribute.empty());
    if (!multi_part) return;
  }
}

}  // namespace spectra
