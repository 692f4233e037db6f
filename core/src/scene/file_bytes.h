#pragma once
// Reading a whole input file into memory, for the binary mesh readers: they check every count
// against the bytes actually present before they allocate anything. The size limit and the
// format's magic are checked first, from the file's size and first bytes, so that a large file
// of the wrong kind (a sparse 3 GB "PLY") costs nothing before it is refused.
#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace spectra {

// The reason to refuse a file of `size` bytes under InputLimits::max_file_bytes, or "" when it
// fits: one wording for every reader (meshes, images), naming the limit a server can raise.
inline std::string file_size_excess(uint64_t size, uint64_t max_file_bytes) {
  if (size <= max_file_bytes) return "";
  return "the file has " + std::to_string(size) + " bytes, more than max_file_bytes = " +
         std::to_string(max_file_bytes);
}

struct FileFormat {
  std::string kind;        // "PLY file": the start of every error message
  std::string_view magic;  // the bytes the file must start with
  std::string not_magic;   // the reason given when it does not, e.g. "no 'ply' magic"
};

// The one form of a file reader's refusal, std::runtime_error "<kind> \"<path>\": <reason>"
// ("\"<path>\": <reason>" for an empty kind): SceneNode::with_parameter turns it into the error of
// the parameter that named the file.
[[noreturn]] inline void fail_file(const std::string& kind, const std::string& path, const std::string& reason) {
  throw std::runtime_error((kind.empty() ? std::string() : kind + " ") + "\"" + path + "\": " + reason);
}

// Throws std::runtime_error "<kind> \"<path>\": <reason>" when the file cannot be read, is
// larger than `max_file_bytes` or does not start with the format's magic; the last two are
// found before more than the magic is read.
inline std::vector<uint8_t> read_whole_file(const std::string& path, const FileFormat& format,
                                            uint64_t max_file_bytes) {
  auto fail = [&](const std::string& reason) { fail_file(format.kind, path, reason); };
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail("file not found");
  if (std::filesystem::is_directory(path, ec)) fail("is a directory, not a file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) fail(std::string("cannot open: ") + std::strerror(errno));
  const std::streamoff size = in.tellg();
  if (size < 0) fail("cannot determine the file size");
  if (const std::string excess = file_size_excess(uint64_t(size), max_file_bytes); !excess.empty())
    fail(excess);
  std::vector<uint8_t> bytes(std::min<size_t>(size_t(size), format.magic.size()));
  in.seekg(0);
  if (!bytes.empty() && !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size())))
    fail("read error");
  if (bytes.size() < format.magic.size() ||
      std::memcmp(bytes.data(), format.magic.data(), format.magic.size()) != 0)
    fail(format.not_magic);
  bytes.resize(static_cast<size_t>(size));
  const std::streamsize rest = std::streamsize(bytes.size() - format.magic.size());
  if (rest > 0 && !in.read(reinterpret_cast<char*>(bytes.data() + format.magic.size()), rest))
    fail("read error");
  return bytes;
}

}  // namespace spectra
