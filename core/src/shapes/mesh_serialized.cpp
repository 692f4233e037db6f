// Mitsuba's `.serialized` triangle meshes (Mitsuba 0.5, 2 and 3).
//
// Format, as documented in Mitsuba 3's src/shapes/serialized.cpp and Mitsuba 0.5's
// TriMesh::loadCompressed (src/librender/trimesh.cpp); everything is little endian:
//   uint16 0x041C (format id), uint16 version (3 or 4), then a zlib stream holding
//     uint32 flags: 0x0001 vertex normals, 0x0002 texture coordinates, 0x0008 vertex colours,
//                   0x0010 use face normals, 0x1000 single precision, 0x2000 double precision
//     version 4 only: the shape name, a NUL-terminated UTF-8 string
//     uint64 vertex count, uint64 triangle count
//     positions (xyz per vertex), normals, texcoords (uv), colours (rgb) as float or double,
//       the optional arrays present only when flagged
//     triangles, 3 x uint32 each (Mitsuba 3 documents uint64 beyond 2^32 vertices; such meshes
//       cannot be indexed with our 32-bit indices and are rejected)
// A file may hold several shapes back to back (each with its own uncompressed 4-byte header).
// It ends with a dictionary: the file offset of every shape (uint64 in version 4, uint32 in
// version 3), then a uint32 shape count.
//
// Texture coordinates are not flipped (Mitsuba does not flip them either). When flag 0x0010 is
// set, Mitsuba discards the vertex normals and shades with face normals; we drop them too, so the
// mesh comes back without normals.
//
// Robustness: the dictionary and every header are validated against the file size; a shape's
// compressed bytes are delimited by the dictionary; and before anything is allocated the sizes
// the header claims are checked against the 1032:1 ceiling of deflate (one length/distance pair,
// at least two bits, yields at most 258 bytes: zlib technical details, zlib.net/zlib_tech.html).
// Arrays then grow chunk by chunk as data actually decompresses.
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/file_bytes.h"
#include "spectra/shapes/mesh.h"

namespace spectra {
namespace {

constexpr uint16_t kFormatId = 0x041C;
constexpr uint32_t kHasNormals = 0x0001;
constexpr uint32_t kHasTexcoords = 0x0002;
constexpr uint32_t kHasColors = 0x0008;
constexpr uint32_t kFaceNormals = 0x0010;
constexpr uint32_t kSinglePrecision = 0x1000;
constexpr uint32_t kDoublePrecision = 0x2000;
constexpr uint64_t kDeflateMaxRatio = 1032;
constexpr size_t kMaxNameBytes = 1 << 16;

[[noreturn]] void fail(const std::string& path, const std::string& reason) { fail_file("serialized mesh file", path, reason); }


uint16_t le16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
uint32_t le32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
         (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
uint64_t le64(const uint8_t* p) { return le32(p) | (static_cast<uint64_t>(le32(p + 4)) << 32); }
float lef32(const uint8_t* p) {
  const uint32_t bits = le32(p);
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}
double lef64(const uint8_t* p) {
  const uint64_t bits = le64(p);
  double d;
  std::memcpy(&d, &bits, 8);
  return d;
}

// A valid shape header (format id and version) at `offset`, or 0.
uint16_t header_version(const std::vector<uint8_t>& bytes, uint64_t offset) {
  if (offset > bytes.size() || bytes.size() - offset < 4) return 0;
  if (le16(&bytes[offset]) != kFormatId) return 0;
  const uint16_t version = le16(&bytes[offset + 2]);
  return (version == 3 || version == 4) ? version : 0;
}

// Shape start offsets and the end of the last shape, from the end-of-file dictionary. False when
// the file has no consistent dictionary (some writers omit it for single-shape files).
bool read_dictionary(const std::vector<uint8_t>& bytes, uint16_t version,
                     std::vector<uint64_t>* offsets, uint64_t* data_end) {
  const size_t size = bytes.size();
  if (size < 8) return false;
  const uint32_t count = le32(&bytes[size - 4]);
  const size_t entry = version == 4 ? 8 : 4;
  if (count == 0 || count > (size - 4) / entry) return false;
  const size_t dict_start = size - 4 - static_cast<size_t>(count) * entry;
  offsets->resize(count);
  for (uint32_t i = 0; i < count; ++i) {
    const uint8_t* p = &bytes[dict_start + i * entry];
    (*offsets)[i] = version == 4 ? le64(p) : le32(p);
  }
  if ((*offsets)[0] != 0) return false;
  for (uint32_t i = 0; i < count; ++i) {
    const uint64_t next = i + 1 < count ? (*offsets)[i + 1] : dict_start;
    if ((*offsets)[i] >= next || next - (*offsets)[i] < 5) return false;  // header + data
    if (header_version(bytes, (*offsets)[i]) == 0) return false;
  }
  *data_end = dict_start;
  return true;
}

class Inflater {
 public:
  Inflater(const std::string& path, const uint8_t* data, size_t size)
      : path_(path), next_(data), remaining_(size) {
    std::memset(&zs_, 0, sizeof(zs_));
    if (inflateInit(&zs_) != Z_OK) fail(path_, "cannot initialise zlib");
  }
  ~Inflater() { inflateEnd(&zs_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;

  // zlib counts input in uInt, so a large shape is fed in chunks of at most 1 GiB.
  void refill_input() {
    if (zs_.avail_in != 0 || remaining_ == 0) return;
    const size_t chunk = std::min<size_t>(remaining_, 1u << 30);
    zs_.next_in = const_cast<Bytef*>(next_);
    zs_.avail_in = static_cast<uInt>(chunk);
    next_ += chunk;
    remaining_ -= chunk;
  }

  void read(uint8_t* out, size_t n, const std::string& what) {
    while (n > 0) {
      if (ended_) fail(path_, "compressed data ends before the " + what);
      refill_input();
      const size_t want = std::min<size_t>(n, 1u << 30);
      zs_.next_out = out;
      zs_.avail_out = static_cast<uInt>(want);
      const int ret = inflate(&zs_, Z_NO_FLUSH);
      const size_t produced = want - zs_.avail_out;
      out += produced;
      n -= produced;
      if (ret == Z_STREAM_END) {
        ended_ = true;
      } else if (ret == Z_BUF_ERROR || (ret == Z_OK && produced == 0)) {
        if (zs_.avail_in == 0 && remaining_ == 0)
          fail(path_, "compressed data is truncated in the " + what);
      } else if (ret != Z_OK) {
        fail(path_, "corrupt compressed data in the " + what + " (zlib: " +
                        (zs_.msg ? zs_.msg : "error " + std::to_string(ret)) + ")");
      }
    }
  }

  // Runs the stream to its end so that zlib verifies the Adler-32 checksum of everything read;
  // a shape with more data than its header declares is inconsistent.
  void finish(const std::string& what) {
    uint8_t extra = 0;
    if (!ended_) {
      while (!ended_) {
        zs_.next_out = &extra;
        zs_.avail_out = 1;
        refill_input();
        const int ret = inflate(&zs_, Z_NO_FLUSH);
        if (zs_.avail_out == 0) fail(path_, what + " holds more data than its header declares");
        if (ret == Z_STREAM_END) {
          ended_ = true;
        } else if (ret == Z_BUF_ERROR || ret == Z_OK) {
          if (zs_.avail_in == 0 && remaining_ == 0)
            fail(path_, "compressed data of the " + what + " is truncated (no end of stream)");
        } else {
          fail(path_, "corrupt compressed data in the " + what + " (zlib: " +
                          (zs_.msg ? zs_.msg : "error " + std::to_string(ret)) + ")");
        }
      }
    }
  }

  uint32_t u32(const std::string& what) {
    uint8_t b[4];
    read(b, 4, what);
    return le32(b);
  }
  uint64_t u64(const std::string& what) {
    uint8_t b[8];
    read(b, 8, what);
    return le64(b);
  }

 private:
  const std::string& path_;
  z_stream zs_;
  const uint8_t* next_;
  size_t remaining_;
  bool ended_ = false;
};

constexpr size_t kChunkItems = 1 << 15;

// Reads `count` items of `dim` reals into `out` (nullptr: read and discard), growing it as the data
// arrives. Set(item, k, value) stores one component.
template <typename T, typename Set>
void read_reals(Inflater& z, bool double_precision, size_t count, int dim, std::vector<T>* out,
                Set set, const std::string& what) {
  const size_t real_size = double_precision ? 8 : 4;
  std::vector<uint8_t> buffer(std::min(count, kChunkItems) * dim * real_size);
  for (size_t done = 0; done < count;) {
    const size_t n = std::min(kChunkItems, count - done);
    z.read(buffer.data(), n * dim * real_size, what);
    if (out) {
      out->resize(done + n);
      const uint8_t* p = buffer.data();
      for (size_t i = 0; i < n; ++i) {
        for (int k = 0; k < dim; ++k, p += real_size)
          set((*out)[done + i], k,
              double_precision ? static_cast<float>(lef64(p)) : lef32(p));
      }
    }
    done += n;
  }
}

}  // namespace

TriangleMesh load_serialized(const std::string& path, int shape_index, const InputLimits& limits) {
  if (shape_index < 0) fail(path, "shape_index " + std::to_string(shape_index) + " is negative");
  static const char kMagic[2] = {char(kFormatId & 0xff), char(kFormatId >> 8)};
  const std::vector<uint8_t> bytes = read_whole_file(
      path,
      {"serialized mesh file", std::string_view(kMagic, 2),
       "not a Mitsuba serialized mesh (format id is not 0x041C)"},
      limits.max_file_bytes);
  if (bytes.size() < 4) fail(path, "file is too short for a header");
  const uint16_t file_version = le16(bytes.data() + 2);
  if (file_version != 3 && file_version != 4)
    fail(path, "unsupported version " + std::to_string(file_version) + " (expected 3 or 4)");

  std::vector<uint64_t> offsets;
  uint64_t data_end = 0;
  uint64_t begin = 0, end = bytes.size();
  if (read_dictionary(bytes, file_version, &offsets, &data_end)) {
    if (static_cast<size_t>(shape_index) >= offsets.size())
      fail(path, "shape_index " + std::to_string(shape_index) + " is out of range (the file has " +
                     std::to_string(offsets.size()) + " shapes)");
    begin = offsets[shape_index];
    end = static_cast<size_t>(shape_index) + 1 < offsets.size() ? offsets[shape_index + 1]
                                                                  : data_end;
  } else if (shape_index != 0) {
    fail(path, "shape_index " + std::to_string(shape_index) +
                   " needs the end-of-file dictionary, which is missing or inconsistent");
  }
  const uint16_t version = header_version(bytes, begin);
  if (version == 0) fail(path, "shape " + std::to_string(shape_index) + " has an invalid header");
  const size_t compressed_bytes = static_cast<size_t>(end - begin - 4);
  Inflater z(path, bytes.data() + begin + 4, compressed_bytes);

  const std::string shape = "shape " + std::to_string(shape_index);
  const uint32_t flags = z.u32(shape + " flags");
  if ((flags & kSinglePrecision) && (flags & kDoublePrecision))
    fail(path, shape + " is flagged both single and double precision");
  const bool double_precision = (flags & kDoublePrecision) != 0;
  if (version == 4) {  // the shape name: only skipped, the scene names shapes by id
    size_t length = 0;
    for (uint8_t c = 1; c != 0; ++length) {
      if (length > kMaxNameBytes) fail(path, shape + " name is not NUL-terminated");
      z.read(&c, 1, shape + " name");
    }
  }
  const uint64_t vertex_count = z.u64(shape + " vertex count");
  const uint64_t triangle_count = z.u64(shape + " triangle count");
  if (vertex_count > 0xffffffffull)
    fail(path, shape + " has " + std::to_string(vertex_count) +
                   " vertices; more than 2^32-1 cannot be indexed with 32-bit indices");
  if (triangle_count == 0) fail(path, shape + " has no triangles");
  if (triangle_count > (uint64_t(1) << 58))
    fail(path, shape + " declares an impossible triangle count " + std::to_string(triangle_count));
  const int reals_per_vertex = 3 + ((flags & kHasNormals) ? 3 : 0) +
                               ((flags & kHasTexcoords) ? 2 : 0) + ((flags & kHasColors) ? 3 : 0);
  const uint64_t needed = vertex_count * reals_per_vertex * (double_precision ? 8 : 4) +
                          triangle_count * 12;
  if (needed / kDeflateMaxRatio > compressed_bytes)
    fail(path, shape + " declares " + std::to_string(vertex_count) + " vertices and " +
                   std::to_string(triangle_count) + " triangles (" + std::to_string(needed) +
                   " bytes), more than its " + std::to_string(compressed_bytes) +
                   " compressed bytes can hold (truncated or corrupt file?)");

  // A deflate stream can still declare 1032 times its size: the budget is what the caller
  // allows one mesh, checked before a byte is inflated.
  if (needed > limits.max_mesh_bytes)
    fail(path, shape + " declares " + std::to_string(vertex_count) + " vertices and " +
                   std::to_string(triangle_count) + " triangles (" + std::to_string(needed) +
                   " bytes once decompressed), more than max_mesh_bytes = " +
                   std::to_string(limits.max_mesh_bytes));
  if (const std::string excess = claim_scene_bytes(limits, needed, shape + "'s declared vertex and index arrays");
      !excess.empty())
    fail(path, excess);

  TriangleMesh mesh;
  const size_t n = static_cast<size_t>(vertex_count);
  const auto set3 = [](Vec3& v, int k, float x) { v[k] = x; };
  const auto set2 = [](Vec2& v, int k, float x) { (k == 0 ? v.x : v.y) = x; };
  read_reals(z, double_precision, n, 3, &mesh.positions, set3, shape + " positions");
  mesh.face_normals = (flags & kFaceNormals) != 0;
  if (flags & kHasNormals)
    read_reals(z, double_precision, n, 3, (flags & kFaceNormals) ? nullptr : &mesh.normals, set3,
               shape + " normals");
  if (flags & kHasTexcoords)
    read_reals(z, double_precision, n, 2, &mesh.uvs, set2, shape + " texture coordinates");
  if (flags & kHasColors)
    read_reals<Vec3>(z, double_precision, n, 3, nullptr, set3, shape + " vertex colours");

  const size_t index_count = static_cast<size_t>(triangle_count) * 3;
  std::vector<uint8_t> buffer(std::min(index_count, kChunkItems) * 4);
  for (size_t done = 0; done < index_count;) {
    const size_t m = std::min(kChunkItems, index_count - done);
    z.read(buffer.data(), m * 4, shape + " triangles");
    mesh.indices.resize(done + m);
    for (size_t i = 0; i < m; ++i) {
      const uint32_t index = le32(&buffer[4 * i]);
      if (index >= vertex_count)
        fail(path, shape + " triangle " + std::to_string((done + i) / 3) + " references vertex " +
                       std::to_string(index) + ", out of range (the shape has " +
                       std::to_string(vertex_count) + " vertices)");
      mesh.indices[done + i] = index;
    }
    done += m;
  }

  z.finish(shape);

  for (size_t i = 0; i < mesh.positions.size(); ++i)
    if (!is_finite(mesh.positions[i]))
      fail(path, shape + " vertex " + std::to_string(i) + " has a non-finite position");
  for (size_t i = 0; i < mesh.normals.size(); ++i)
    if (!is_finite(mesh.normals[i]))
      fail(path, shape + " vertex " + std::to_string(i) + " has a non-finite normal");
  return mesh;
}

}  // namespace spectra
