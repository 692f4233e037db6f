// The InputLimits of the scene loader (spectra/scene/input_limits.h): inputs of a few kilobytes that
// declare gigabytes (an include diamond, a PLY header of empty elements, a PNG of 8192² texels,
// a zlib bomb, a sparse file) are refused from what they declare, before the memory is taken,
// with an error naming the file and the limit.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <iterator>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "png_bytes.h"
#include "spectra/render/image.h"
#include "spectra/shapes/mesh.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"
#include "temp_folder.h"
#include "error_of.h"

namespace spectra {
namespace {

namespace fs = std::filesystem;

using test::error_of;

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

#define EXPECT_ERROR_HAS(message, needle)                                       \
  do {                                                                          \
    const std::string m_ = (message);                                           \
    EXPECT_NE(m_.find(needle), std::string::npos) << "message: '" << m_ << "'"; \
  } while (0)

// d0.xml is the scene; d<k> includes d<k+1> twice, so the scene expands to 2^(levels+1) - 2
// includes from a few hundred bytes of XML.
fs::path write_include_diamond(const fs::path& dir, int levels) {
  for (int k = 0; k < levels; ++k) {
    const std::string next = "d" + std::to_string(k + 1) + ".xml";
    const std::string inc = "<include filename=\"" + next + "\"/>\n";
    write(dir / ("d" + std::to_string(k) + ".xml"),
          "<scene version=\"3.0.0\">\n" + inc + inc + "</scene>\n");
  }
  write(dir / ("d" + std::to_string(levels) + ".xml"),
        "<scene version=\"3.0.0\">\n<shape type=\"sphere\"/>\n</scene>\n");
  return dir / "d0.xml";
}

TEST(SceneInputLimits, IncludeDiamondIsRefusedByTheDefaultLimits) {
  // 2^25 expansions: before the limit this took tens of gigabytes (1.18 GB at 2^16).
  test::TempFolder dir("include_diamond");
  const fs::path scene = write_include_diamond(dir.path(), 24);
  const std::string m = error_of([&] { load_scene_description(scene.string()); });
  EXPECT_ERROR_HAS(m, "include 'd");
  EXPECT_ERROR_HAS(m, "max_included_files = 4096");
  EXPECT_ERROR_HAS(m, ".xml:2");  // file:line of the include that went over
}

TEST(SceneInputLimits, IncludeCountAndExpandedBytesAreParameters) {
  test::TempFolder dir("include_limits");
  const fs::path scene = write_include_diamond(dir.path(), 3);  // 2 + 4 + 8 = 14 includes
  InputLimits limits;
  limits.max_included_files = 14;
  EXPECT_EQ(error_of([&] { load_scene_description(scene.string(), {}, "", limits); }), "");
  limits.max_included_files = 13;
  EXPECT_ERROR_HAS(error_of([&] { load_scene_description(scene.string(), {}, "", limits); }),
                   "max_included_files = 13");

  limits = InputLimits{};
  const auto size = [&](int k) { return fs::file_size(dir.path() / ("d" + std::to_string(k) + ".xml")); };
  const uint64_t expanded = size(0) + 2 * size(1) + 4 * size(2) + 8 * size(3);
  limits.max_xml_bytes = expanded;
  EXPECT_EQ(error_of([&] { load_scene_description(scene.string(), {}, "", limits); }), "");
  limits.max_xml_bytes = expanded - 1;
  const std::string m = error_of([&] { load_scene_description(scene.string(), {}, "", limits); });
  EXPECT_ERROR_HAS(m, "include 'd3.xml'");
  EXPECT_ERROR_HAS(m, "max_xml_bytes = " + std::to_string(expanded - 1));
  // The main file alone counts too, and is not read when it is over.
  limits.max_xml_bytes = size(0) - 1;
  EXPECT_ERROR_HAS(error_of([&] { load_scene_description(scene.string(), {}, "", limits); }),
                   "d0.xml: scene file: the scene's XML");
}

// ---- mesh and image files ------------------------------------------------------------------

// Peak resident memory of this process so far, in bytes (Linux reports ru_maxrss in KiB).
uint64_t peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return uint64_t(usage.ru_maxrss) * 1024;
}

// A file of `bytes` zeros that takes no disk space (a hole), such as a 3 GB "PLY".
fs::path write_sparse(const fs::path& path, uint64_t bytes) {
  write(path, "");
  fs::resize_file(path, bytes);
  return path;
}

const std::string kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
const std::string kTrianglePly =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

// In `dir`, a scene.xml of a 4 × 4 camera and `body` on line 2: build_scene()'s error under
// `limits`, or "".
std::string build_error_with(const fs::path& dir, const std::string& body,
                             const InputLimits& limits) {
  write(dir / "scene.xml",
        "<scene version=\"3.0.0\"><sensor type=\"perspective\"><film type=\"hdrfilm\">"
        "<integer name=\"width\" value=\"4\"/><integer name=\"height\" value=\"4\"/></film>"
        "</sensor>\n" + body + "\n</scene>\n");
  return error_of([&] { build_scene(load_scene_description((dir / "scene.xml").string(), {}, "", limits)); });
}

std::string mesh_shape(const std::string& type, const std::string& file) {
  return "<shape type=\"" + type + "\"><string name=\"filename\" value=\"" + file + "\"/></shape>";
}

// A .serialized shape (version 4, single precision, positions only) of `vertex_count` vertices
// at the origin and `triangle_count` triangles (0, 0, 0): zeros that deflate 1000:1.
std::vector<uint8_t> serialized_zeros(uint64_t vertex_count, uint64_t triangle_count) {
  std::vector<uint8_t> raw = {0x00, 0x10, 0x00, 0x00, 's', 0};  // flags 0x1000, name "s"
  for (uint64_t v : {vertex_count, triangle_count})
    for (int k = 0; k < 8; ++k) raw.push_back(uint8_t(v >> (8 * k)));
  raw.resize(raw.size() + vertex_count * 12 + triangle_count * 12, 0);
  uLongf size = compressBound(uLong(raw.size()));
  std::vector<uint8_t> file = {0x1c, 0x04, 0x04, 0x00};
  std::vector<uint8_t> packed(size);
  EXPECT_EQ(compress2(packed.data(), &size, raw.data(), uLong(raw.size()), 9), Z_OK);
  file.insert(file.end(), packed.begin(), packed.begin() + long(size));
  return file;
}

// First, while the process is small: ru_maxrss only ever grows.
TEST(SceneInputLimits, WrongMagicIsRefusedBeforeTheFileIsRead) {
  test::TempFolder dir("limits_magic");
  const uint64_t big = uint64_t(256) << 20;
  const uint64_t before = peak_rss_bytes();
  const std::string ply = write_sparse(dir.path() / "big.ply", big).string();
  EXPECT_ERROR_HAS(error_of([&] { load_ply(ply); }), "no 'ply' magic");
  const std::string ser = write_sparse(dir.path() / "big.serialized", big).string();
  EXPECT_ERROR_HAS(error_of([&] { load_serialized(ser); }), "format id is not 0x041C");
  // Reading them whole took 256 MiB each.
  EXPECT_LT(peak_rss_bytes() - before, uint64_t(32) << 20);
}

TEST(SceneInputLimits, MeshAndImageFilesOverMaxFileBytesAreRefused) {
  test::TempFolder dir("limits_file_bytes");
  write(dir.path() / "tri.obj", kTriangleObj);
  write(dir.path() / "tri.ply", kTrianglePly);
  write(dir.path() / "tri.serialized", std::string("\x1c\x04\x04\x00", 4) + std::string(60, 'x'));
  test::write_bytes((dir.path() / "grey.png").string(),
                    test::encode_png(4, 4, 1, 8, std::vector<uint32_t>(16, 128)));
  const std::string bitmap =
      "<shape type=\"sphere\"><bsdf type=\"diffuse\"><texture type=\"bitmap\" name=\"reflectance\">"
      "<string name=\"filename\" value=\"grey.png\"/></texture></bsdf></shape>";
  struct Case {
    std::string file, body;
  };
  const Case cases[] = {{"tri.obj", mesh_shape("obj", "tri.obj")},
                        {"tri.ply", mesh_shape("ply", "tri.ply")},
                        {"tri.serialized", mesh_shape("serialized", "tri.serialized")},
                        {"grey.png", bitmap}};
  for (const Case& c : cases) {
    const uint64_t size = fs::file_size(dir.path() / c.file);
    InputLimits limits;
    limits.max_file_bytes = size - 1;
    const std::string m = build_error_with(dir.path(), c.body, limits);
    EXPECT_ERROR_HAS(m, "scene.xml:2");
    EXPECT_ERROR_HAS(m, c.file);
    EXPECT_ERROR_HAS(m, "the file has " + std::to_string(size) + " bytes, more than max_file_bytes = " +
                            std::to_string(size - 1));
    if (c.file != "tri.serialized") {  // the others are valid files, and load at their size
      limits.max_file_bytes = size;
      EXPECT_EQ(build_error_with(dir.path(), c.body, limits), "") << c.file;
    }
  }
  // A sparse OBJ of 64 GB is refused from its size, without reading a line.
  write_sparse(dir.path() / "sparse.obj", uint64_t(64) << 20);
  InputLimits limits;
  limits.max_file_bytes = uint64_t(32) << 20;
  EXPECT_ERROR_HAS(build_error_with(dir.path(), mesh_shape("obj", "sparse.obj"), limits),
                   "more than max_file_bytes = 33554432");
}

TEST(SceneInputLimits, PlyHeaderElementsAndPropertiesAreBounded) {
  test::TempFolder dir("limits_ply_header");
  // A 1.7 MB header of 100,000 empty elements took 11.4 s.
  std::string header = "ply\nformat ascii 1.0\n";
  for (int i = 0; i < 100000; ++i) header += "element e" + std::to_string(i) + " 0\n";
  write(dir.path() / "elements.ply", header + "end_header\n");
  const auto start = std::chrono::steady_clock::now();
  const std::string m = error_of([&] { load_ply((dir.path() / "elements.ply").string()); });
  EXPECT_ERROR_HAS(m, "header line 259: more than max_ply_elements = 256 elements");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);

  std::string props = "ply\nformat ascii 1.0\nelement vertex 0\n";
  for (int i = 0; i < 5000; ++i) props += "property float p" + std::to_string(i) + "\n";
  write(dir.path() / "properties.ply", props + "end_header\n");
  EXPECT_ERROR_HAS(error_of([&] { load_ply((dir.path() / "properties.ply").string()); }),
                   "header line 4100: more than max_ply_properties = 4096 properties");
}

TEST(SceneInputLimits, DeclaredMeshSizesAreCheckedAgainstMaxMeshBytes) {
  test::TempFolder dir("limits_mesh_bytes");
  // 100,000 vertices and 10,000 triangles of zeros: 1.32 MB from a 1.3 KB deflate stream.
  test::write_bytes((dir.path() / "zeros.serialized").string(), serialized_zeros(100000, 10000));
  write(dir.path() / "tri.ply", kTrianglePly);
  InputLimits limits;
  limits.max_mesh_bytes = 1 << 20;
  std::string m = build_error_with(dir.path(), mesh_shape("serialized", "zeros.serialized"), limits);
  EXPECT_ERROR_HAS(m, "scene.xml:2");
  EXPECT_ERROR_HAS(m, "declares 100000 vertices and 10000 triangles (1320000 bytes once "
                      "decompressed), more than max_mesh_bytes = 1048576");
  limits.max_mesh_bytes = 1320000;
  EXPECT_EQ(build_error_with(dir.path(), mesh_shape("serialized", "zeros.serialized"), limits), "");

  // The PLY's 3 vertices and 1 face take 3 · 12 + 12 bytes.
  limits.max_mesh_bytes = 47;
  m = build_error_with(dir.path(), mesh_shape("ply", "tri.ply"), limits);
  EXPECT_ERROR_HAS(m, "tri.ply");
  EXPECT_ERROR_HAS(m, "declares 3 vertices and 1 faces (at least 48 bytes once read), more than "
                      "max_mesh_bytes = 47");
  limits.max_mesh_bytes = 48;
  EXPECT_EQ(build_error_with(dir.path(), mesh_shape("ply", "tri.ply"), limits), "");
}

// A PNG whose header declares `width` × `height` RGB texels, with next to no data.
std::vector<uint8_t> png_declaring(uint32_t width, uint32_t height) {
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> ihdr;
  test::put_be32(ihdr, width);
  test::put_be32(ihdr, height);
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});
  test::put_chunk(png, "IHDR", ihdr);
  test::put_chunk(png, "IDAT", {0x78, 0x01, 0, 0, 0});
  test::put_chunk(png, "IEND", {});
  return png;
}

// `file` with the four big-endian (JPEG) or little-endian (EXR) bytes after `marker` replaced.
std::vector<uint8_t> patched(const std::vector<uint8_t>& file, const std::string& marker, size_t skip,
                             const std::vector<uint8_t>& bytes) {
  std::vector<uint8_t> out = file;
  const std::vector<uint8_t> key(marker.begin(), marker.end());
  const auto at = std::search(out.begin(), out.end(), key.begin(), key.end());
  EXPECT_NE(at, out.end()) << marker;
  if (at == out.end()) return out;
  std::copy(bytes.begin(), bytes.end(), at + long(marker.size() + skip));
  return out;
}

std::vector<uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

TEST(SceneInputLimits, DeclaredImageTexelsAreCheckedAgainstMaxImageTexels) {
  test::TempFolder dir("limits_texels");
  // A 196 KB PNG of 8192² once took 1.83 GB.
  test::write_bytes((dir.path() / "huge.png").string(), png_declaring(8192, 8192));
  test::write_bytes((dir.path() / "grey.png").string(),
                    test::encode_png(16, 16, 1, 8, std::vector<uint32_t>(256, 128)));
  const auto texture = [](const std::string& file) {
    return "<shape type=\"sphere\"><bsdf type=\"diffuse\"><texture type=\"bitmap\" "
           "name=\"reflectance\"><string name=\"filename\" value=\"" + file +
           "\"/></texture></bsdf></shape>";
  };
  const auto envmap = [](const std::string& file) {
    return "<emitter type=\"envmap\"><string name=\"filename\" value=\"" + file + "\"/></emitter>";
  };
  std::string m = build_error_with(dir.path(), texture("huge.png"), InputLimits{});
  EXPECT_ERROR_HAS(m, "scene.xml:2");
  EXPECT_ERROR_HAS(m, "huge.png");
  EXPECT_ERROR_HAS(m, "8192 × 8192 texels exceeds the limit max_image_texels = 33554432");

  // fuzz/crashes-found/png-itxt-chunk-2e9-bytes-oom.png: after the IHDR of a 3 × 3 PNG, an iTXt
  // chunk declaring 2,027,552,774 bytes, which libpng allocated before reading it.
  std::vector<uint8_t> itxt = test::encode_png(3, 3, 1, 8, std::vector<uint32_t>(9, 7));
  const uint8_t chunk[] = {0x78, 0xda, 0x1a, 0x06, 'i', 'T', 'X', 't', 'a', 'b', 'c'};
  itxt.insert(itxt.begin() + 33, std::begin(chunk), std::end(chunk));  // signature 8 + IHDR 25
  itxt.resize(33 + sizeof chunk);
  test::write_bytes((dir.path() / "itxt.png").string(), itxt);
  m = build_error_with(dir.path(), texture("itxt.png"), InputLimits{});
  EXPECT_ERROR_HAS(m, "itxt.png");
  EXPECT_ERROR_HAS(m, "PNG chunk 'iTXt' declares 2027559430 bytes, but the file has only 3 after it");

  // fuzz/crashes-found/exr-string-attribute-oom.exr's shape: a `comments` string declaring
  // 1.9 GB in a file of 56 bytes, which OpenEXR allocated while opening it.
  std::string attribute("\x76\x2f\x31\x01\x02\x00\x00\x00" "comments\0string\0" "\x80\xeb\x3f\x71" "ab", 30);
  test::write_bytes((dir.path() / "attribute.exr").string(), std::vector<uint8_t>(attribute.begin(), attribute.end()));
  m = build_error_with(dir.path(), texture("attribute.exr"), InputLimits{});
  EXPECT_ERROR_HAS(m, "attribute.exr");
  EXPECT_ERROR_HAS(m, "'comments' declares 1900014464 bytes, but the file has only 2 after it");

  // JPEG and OpenEXR headers declaring 65500² and 10000² texels: the JPEG's SOF0 frame header
  // (length, precision, then height and width) and the EXR's dataWindow (box2i: xmin, ymin,
  // xmax, ymax) patched in small valid files.
  const std::vector<uint8_t> jpeg = read_bytes(std::string(SPECTRA_TEST_DATA_DIR) + "/textures/quadrants_16x16.jpg");
  test::write_bytes((dir.path() / "huge.jpg").string(),
                    patched(jpeg, "\xff\xc0", 3, {0xff, 0xdc, 0xff, 0xdc}));  // libjpeg's maximum
  EXPECT_ERROR_HAS(build_error_with(dir.path(), texture("huge.jpg"), InputLimits{}),
                   "65500 × 65500 texels exceeds the limit max_image_texels = 33554432");
  RgbImage small;
  small.width = small.height = 4;
  small.pixels.assign(48, 0.5f);
  write_exr((dir.path() / "small.exr").string(), small);
  // OpenEXR reads the chunk offset table (8 bytes per 16 rows) before the data window can be
  // checked; zeros stand in for it.
  std::vector<uint8_t> exr = patched(read_bytes(dir.path() / "small.exr"),
                                     std::string("dataWindow\0box2i\0", 17), 4 + 8,
                                     {0x0f, 0x27, 0, 0, 0x0f, 0x27, 0, 0});
  exr.resize(exr.size() + 8 * 625, 0);
  test::write_bytes((dir.path() / "huge.exr").string(), exr);
  EXPECT_ERROR_HAS(build_error_with(dir.path(), texture("huge.exr"), InputLimits{}),
                   "10000 × 10000 texels exceeds the limit max_image_texels = 33554432");

  InputLimits limits;
  limits.max_image_texels = 255;
  for (const std::string& body : {texture("grey.png"), envmap("grey.png")})
    EXPECT_ERROR_HAS(build_error_with(dir.path(), body, limits),
                     "16 × 16 texels exceeds the limit max_image_texels = 255");
  limits.max_image_texels = 256;
  for (const std::string& body : {texture("grey.png"), envmap("grey.png")})
    EXPECT_EQ(build_error_with(dir.path(), body, limits), "");
}

// max_scene_bytes bounds the sum over the scene, each part claimed from what it declares: two
// meshes each within max_mesh_bytes, an image within max_image_texels and a film within the
// film limits can still add up to more than a server grants one job.
TEST(SceneInputLimits, DeclaredSizesOfTheWholeSceneAreSummedAgainstMaxSceneBytes) {
  test::TempFolder dir("limits_scene_bytes");
  test::write_bytes((dir.path() / "zeros.serialized").string(), serialized_zeros(100000, 10000));
  const std::string two_meshes =
      mesh_shape("serialized", "zeros.serialized") + mesh_shape("serialized", "zeros.serialized");
  const uint64_t film = 4 * 4 * 44, mesh = 1320000;  // 4 × 4 pixels of 44 bytes
  InputLimits limits;
  limits.max_scene_bytes = film + 2 * mesh;
  EXPECT_EQ(build_error_with(dir.path(), two_meshes, limits), "");
  // The same description built twice is not counted twice.
  const SceneDescription desc = load_scene_description((dir.path() / "scene.xml").string(), {}, "", limits);
  EXPECT_EQ(error_of([&] { build_scene(desc); }), "");
  EXPECT_EQ(error_of([&] { build_scene(desc); }), "");
  limits.max_scene_bytes = film + 2 * mesh - 1;
  std::string m = build_error_with(dir.path(), two_meshes, limits);
  EXPECT_ERROR_HAS(m, "scene.xml:");
  EXPECT_ERROR_HAS(m, "bytes the scene's meshes, images and film already take exceeds max_scene_bytes = " +
                          std::to_string(film + 2 * mesh - 1));

  // The 8192² PNG under a raised texel limit: refused from its header, before decoding
  // (which took 1.83 GB).
  test::write_bytes((dir.path() / "huge.png").string(), png_declaring(8192, 8192));
  limits = InputLimits{};
  limits.max_image_texels = int64_t(1) << 27;
  limits.max_scene_bytes = uint64_t(1) << 30;
  const uint64_t before = peak_rss_bytes();
  m = build_error_with(dir.path(),
                       "<shape type=\"sphere\"><bsdf type=\"diffuse\"><texture type=\"bitmap\" "
                       "name=\"reflectance\"><string name=\"filename\" value=\"huge.png\"/></texture></bsdf></shape>",
                       limits);
  EXPECT_ERROR_HAS(m, "huge.png");
  EXPECT_ERROR_HAS(m, "the 8192 × 8192 image's texels take 1207959552 bytes");
  EXPECT_ERROR_HAS(m, "exceeds max_scene_bytes = 1073741824");
  EXPECT_LT(peak_rss_bytes() - before, uint64_t(64) << 20);

  // A film of 2048² pixels takes 2048² · 44 bytes (more with spectral bins).
  write(dir.path() / "film.xml",
        "<scene version=\"3.0.0\"><sensor type=\"perspective\">\n<film type=\"hdrfilm\">"
        "<integer name=\"width\" value=\"2048\"/><integer name=\"height\" value=\"2048\"/></film>"
        "</sensor></scene>\n");
  limits = InputLimits{};
  limits.max_scene_bytes = uint64_t(2048) * 2048 * 44 - 1;
  m = error_of([&] { build_scene(load_scene_description((dir.path() / "film.xml").string(), {}, "", limits)); });
  EXPECT_ERROR_HAS(m, "film.xml:2");
  EXPECT_ERROR_HAS(m, "the film's pixel buffers take 184549376 bytes");
  limits.max_scene_bytes += 1;
  EXPECT_EQ(error_of([&] { build_scene(load_scene_description((dir.path() / "film.xml").string(), {}, "", limits)); }), "");
}

}  // namespace
}  // namespace spectra
