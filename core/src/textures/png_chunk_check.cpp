#include "textures/png_chunk_check.h"

#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace spectra {

void check_png_chunk_lengths(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open the file");
  in.seekg(0, std::ios::end);
  const uint64_t size = uint64_t(in.tellg());
  uint64_t at = 8;  // after the signature, which the caller has checked
  while (at + 8 <= size) {
    unsigned char header[8];
    in.seekg(std::streamoff(at));
    if (!in.read(reinterpret_cast<char*>(header), 8)) return;
    const uint32_t length = uint32_t(header[0]) << 24 | uint32_t(header[1]) << 16 | uint32_t(header[2]) << 8 | header[3];
    const std::string type(reinterpret_cast<const char*>(header + 4), 4);
    const uint64_t after = size - (at + 8);
    // A chunk's data and its 4-byte CRC follow the header.
    if (uint64_t(length) + 4 > after)
      throw std::runtime_error("PNG chunk '" + type + "' declares " + std::to_string(length) +
                               " bytes, but the file has only " + std::to_string(after) + " after it");
    if (type == "IEND") return;
    at += 8 + uint64_t(length) + 4;
  }
}

}  // namespace spectra
