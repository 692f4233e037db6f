// Tests for the mesh loaders (OBJ, PLY, Mitsuba .serialized) and write_ply.
//
// Every input is written here by hand: OBJ and ASCII PLY as text, binary PLY byte by byte in
// either byte order (independently of write_ply), and .serialized through zlib's own compress2.
// Expected values are the ones written into the files, or follow from the format rules (fan
// triangulation, (u, 1 - v) for OBJ, first-use vertex numbering). Real meshes from
// /work/shared/thirdparty-scenes are loaded when present.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "spectra/shapes/mesh.h"
#include "shared_data.h"

namespace spectra {
namespace {

namespace fs = std::filesystem;

// Bytes in a chosen byte order, for hand-built binary files.
struct Bytes {
  bool big_endian = false;
  std::vector<uint8_t> data;
  void raw(uint64_t v, int n) {
    for (int k = 0; k < n; ++k) {
      const int shift = 8 * (big_endian ? n - 1 - k : k);
      data.push_back(static_cast<uint8_t>(v >> shift));
    }
  }
  void u8(uint8_t v) { raw(v, 1); }
  void i8(int8_t v) { raw(static_cast<uint8_t>(v), 1); }
  void u16(uint16_t v) { raw(v, 2); }
  void i16(int16_t v) { raw(static_cast<uint16_t>(v), 2); }
  void u32(uint32_t v) { raw(v, 4); }
  void i32(int32_t v) { raw(static_cast<uint32_t>(v), 4); }
  void u64(uint64_t v) { raw(v, 8); }
  void f32(float f) {
    uint32_t v;
    std::memcpy(&v, &f, 4);
    raw(v, 4);
  }
  void f64(double d) {
    uint64_t v;
    std::memcpy(&v, &d, 8);
    raw(v, 8);
  }
  void text(const std::string& s) { data.insert(data.end(), s.begin(), s.end()); }
  void append(const std::vector<uint8_t>& b) { data.insert(data.end(), b.begin(), b.end()); }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no exception)";
}

// The error names the file and contains `reason`.
#define EXPECT_LOAD_ERROR(statement, file, reason)                      \
  do {                                                                  \
    const std::string message = error_of([&] { (void)(statement); });   \
    EXPECT_NE(message.find(file), std::string::npos) << message;        \
    EXPECT_NE(message.find(reason), std::string::npos) << message;      \
  } while (0)

void expect_vec3(Vec3 a, Vec3 b) {
  EXPECT_FLOAT_EQ(a.x, b.x);
  EXPECT_FLOAT_EQ(a.y, b.y);
  EXPECT_FLOAT_EQ(a.z, b.z);
}
void expect_vec2(Vec2 a, Vec2 b) {
  EXPECT_FLOAT_EQ(a.x, b.x);
  EXPECT_FLOAT_EQ(a.y, b.y);
}

void expect_valid(const TriangleMesh& m, const std::string& what) {
  EXPECT_GT(m.triangle_count(), 0u) << what;
  EXPECT_EQ(m.indices.size() % 3, 0u) << what;
  for (uint32_t i : m.indices) ASSERT_LT(i, m.positions.size()) << what;
  for (const Vec3& p : m.positions) ASSERT_TRUE(is_finite(p)) << what;
  EXPECT_TRUE(m.normals.empty() || m.normals.size() == m.positions.size()) << what;
  EXPECT_TRUE(m.uvs.empty() || m.uvs.size() == m.positions.size()) << what;
}

class MeshTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("spectra_mesh_test_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& content) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  std::string write(const std::string& name, const std::vector<uint8_t>& content) {
    return write(name, std::string(content.begin(), content.end()));
  }
  fs::path dir_;
};

// ---------------------------------------------------------------------------------------------
// OBJ

TEST_F(MeshTest, ObjQuadAndTriangleWithUvsAndNormals) {
  const std::string path = write("quad.obj",
                                 "# a quad and a triangle\n"
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
                                 "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.25 0.75\n"
                                 "vn 0 0 1\n"
                                 "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
                                 "f 2/2/1 5/5/1 3/3/1\n");
  const TriangleMesh m = load_obj(path);
  // Vertices in order of first use; the quad is fanned around its first corner.
  ASSERT_EQ(m.positions.size(), 5u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 1, 4, 2}));
  expect_vec3(m.positions[0], {0, 0, 0});
  expect_vec3(m.positions[2], {1, 1, 0});
  expect_vec3(m.positions[4], {2, 0, 0});
  ASSERT_EQ(m.normals.size(), 5u);
  for (const Vec3& n : m.normals) expect_vec3(n, {0, 0, 1});
  // Mitsuba's flip_tex_coords default: (u, 1 - v).
  ASSERT_EQ(m.uvs.size(), 5u);
  expect_vec2(m.uvs[0], {0, 1});
  expect_vec2(m.uvs[1], {1, 1});
  expect_vec2(m.uvs[2], {1, 0});
  expect_vec2(m.uvs[3], {0, 0});
  expect_vec2(m.uvs[4], {0.25f, 0.25f});
}

TEST_F(MeshTest, ObjSplitsVerticesWhoseUvsDiffer) {
  const std::string path = write("seam.obj",
                                 "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                 "vt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\n"
                                 "f 1/1 2/2 3/3\nf 1/4 3/3 2/2\n");
  const TriangleMesh m = load_obj(path);
  ASSERT_EQ(m.positions.size(), 4u);  // position 1 appears with two uvs
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 3, 2, 1}));
  expect_vec3(m.positions[3], {0, 0, 0});
  expect_vec2(m.uvs[0], {0, 1});
  expect_vec2(m.uvs[3], {0.5f, 0.5f});
  EXPECT_TRUE(m.normals.empty());
}

TEST_F(MeshTest, ObjMergesShapesAndDropsPartialNormals) {
  const std::string path = write("groups.obj",
                                 "o first\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\n"
                                 "f 1//1 2//1 3//1\n"
                                 "o second\nf 1 3 4\n");
  const TriangleMesh m = load_obj(path);
  // The second face has no normal, so none are kept, and the corners dedupe by position alone.
  EXPECT_TRUE(m.normals.empty());
  EXPECT_TRUE(m.uvs.empty());
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  expect_vec3(m.positions[3], {0, 1, 0});
}

TEST_F(MeshTest, ObjRelativeIndicesAndPentagonFan) {
  const std::string path = write("pentagon.obj",
                                 "v 0 0 0\nv 2 0 0\nv 3 2 0\nv 1 3 0\nv -1 2 0\n"
                                 "f -5 -4 -3 -2 -1\n");
  const TriangleMesh m = load_obj(path);
  EXPECT_EQ(m.triangle_count(), 3u);
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
  expect_vec3(m.positions[4], {-1, 2, 0});
}

TEST_F(MeshTest, ObjErrorsNameTheFile) {
  const std::string missing = (dir_ / "missing.obj").string();
  EXPECT_LOAD_ERROR(load_obj(missing), missing, "not found");
  const std::string range = write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  EXPECT_LOAD_ERROR(load_obj(range), range, "out of range");
  const std::string normal = write("normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n"
                                                 "f 1//1 2//1 3//4\n");
  EXPECT_LOAD_ERROR(load_obj(normal), normal, "normal 4");
  const std::string zero = write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_LOAD_ERROR(load_obj(zero), zero, "OBJ file");
  const std::string empty = write("empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_LOAD_ERROR(load_obj(empty), empty, "no faces");
  EXPECT_LOAD_ERROR(load_obj(dir_.string()), dir_.string(), "directory");
  // tinyobjloader counts corners in an unsigned char: larger polygons are refused, not garbled.
  std::string big = "o disc\n";
  std::string face = "f";
  for (int i = 0; i < 300; ++i) {
    big += "v " + std::to_string(std::cos(i * 0.02)) + " " + std::to_string(std::sin(i * 0.02)) +
           " 0\n";
    face += " " + std::to_string(i + 1);
  }
  const std::string polygon = write("polygon.obj", big + face + "\n");
  EXPECT_LOAD_ERROR(load_obj(polygon), polygon,
                    "a face of object 'disc' has more than 255 corners");
}

// tinyobjloader reads a non-number as 0 and wraps indices past 2^31: the
// PLY reader refuses NaN, so OBJ must too, and an index is reported as written.
TEST_F(MeshTest, ObjNumbersAreCheckedAsWritten) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::string nan = write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_LOAD_ERROR(load_obj(nan), nan, "line 2: vertex position: 'nan' is not finite");
  const std::string inf = write("inf.obj", tri + "vn 0 0 -inf\nf 1//1 2//1 3//1\n");
  EXPECT_LOAD_ERROR(load_obj(inf), inf, "line 4: normal: '-inf' is not finite");
  const std::string word = write("word.obj", "v 1 x 2\n" + tri + "f 2 3 4\n");
  EXPECT_LOAD_ERROR(load_obj(word), word, "line 1: vertex position: 'x' is not a number");
  const std::string short_v = write("short.obj", "v 1 2\n" + tri + "f 2 3 4\n");
  EXPECT_LOAD_ERROR(load_obj(short_v), short_v, "line 1: vertex position needs 3 numbers, found 2");
  const std::string vt = write("vt.obj", tri + "vt 0.5 nan\nf 1/1 2/1 3/1\n");
  EXPECT_LOAD_ERROR(load_obj(vt), vt, "line 4: texture coordinate: 'nan' is not finite");

  const std::string big = write("big.obj", tri + "f 1 2 2147483648\n");
  EXPECT_LOAD_ERROR(load_obj(big), big, "line 4: face index 2147483648 is out of range");
  const std::string huge = write("huge.obj", tri + "f 1/1/99999999999999999999999 2 3\n");
  EXPECT_LOAD_ERROR(load_obj(huge), huge, "line 4: face index 99999999999999999999999 is out of range");
  const std::string low = write("low.obj", tri + "f -2147483648 2 3\n");
  EXPECT_LOAD_ERROR(load_obj(low), low, "line 4: face index -2147483648 is out of range");
  const std::string junk = write("junk.obj", tri + "f 1 2 3x\n");
  EXPECT_LOAD_ERROR(load_obj(junk), junk, "line 4: face index '3x' is not an integer");

  // What real files write still loads: signs, exponents, relative indices, colours after xyz.
  const TriangleMesh m = load_obj(write("ok.obj", "v +0 0 0 1 0 0\nv 1e0 -0.0 0\nv 0 1. 0\n"
                                                   "vt 0.5\nf -3/1 -2/1 -1/1\n"));
  EXPECT_EQ(m.triangle_count(), 1u);
  expect_vec3(m.positions[1], {1, 0, 0});
}

// ---------------------------------------------------------------------------------------------
// PLY

TEST_F(MeshTest, PlyAsciiWithExtraPropertiesAndElements) {
  const std::string path = write("ascii.ply",
                                 "ply\n"
                                 "format ascii 1.0\n"
                                 "comment written by hand\n"
                                 "obj_info for the test\n"
                                 "element vertex 4\n"
                                 "property float x\nproperty float y\nproperty float z\n"
                                 "property uchar red\n"
                                 "property float s\nproperty float t\n"
                                 "property float nx\nproperty float ny\nproperty float nz\n"
                                 "element edge 1\n"
                                 "property list uchar int vertex_pair\n"
                                 "property uchar crease\n"
                                 "element face 2\n"
                                 "property uchar flags\n"
                                 "property list uchar int vertex_index\n"
                                 "end_header\n"
                                 "0 0 0 255 0 0 0 0 1\n"
                                 "1 0 0 128 1 0 0 0 1\n"
                                 "1e0 1.0 -0.5 0 1 1 0 0 1\n"
                                 "0 +1 0 7 0 1 0.6 0 0.8\n"
                                 "2 0 1 9\n"
                                 "0 4 0 1 2 3\n"
                                 "1 3 3 2 1\n");
  const TriangleMesh m = load_ply(path);
  ASSERT_EQ(m.positions.size(), 4u);
  expect_vec3(m.positions[2], {1, 1, -0.5f});
  expect_vec3(m.positions[3], {0, 1, 0});
  ASSERT_EQ(m.uvs.size(), 4u);  // s t are texture coordinates, not flipped
  expect_vec2(m.uvs[1], {1, 0});
  expect_vec2(m.uvs[3], {0, 1});
  ASSERT_EQ(m.normals.size(), 4u);
  expect_vec3(m.normals[3], {0.6f, 0, 0.8f});
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 3, 2, 1}));
}

TEST_F(MeshTest, PlyAsciiCrlfHeaderWithoutNormalsOrUvs) {
  const std::string path = write("crlf.ply",
                                 "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\n"
                                 "property double x\r\nproperty double y\r\nproperty double z\r\n"
                                 "property float nx\r\n"  // incomplete normal: ignored
                                 "element face 1\r\nproperty list uint8 uint32 vertex_indices\r\n"
                                 "end_header\r\n0 0 0 1\r\n1 0 0 1\r\n0 1 0 1\r\n3 0 1 2\r\n");
  const TriangleMesh m = load_ply(path);
  EXPECT_EQ(m.positions.size(), 3u);
  EXPECT_TRUE(m.normals.empty());
  EXPECT_TRUE(m.uvs.empty());
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
}

// The layout Blender's exporters write (float x y z nx ny nz u v, list uchar int), with a quad
// so that both the fast triangle path and the general polygon path run.
std::vector<uint8_t> blender_layout_ply(bool big_endian) {
  Bytes b;
  b.big_endian = big_endian;
  b.text(std::string("ply\nformat ") +
         (big_endian ? "binary_big_endian" : "binary_little_endian") +
         " 1.0\nelement vertex 5\n"
         "property float x\nproperty float y\nproperty float z\n"
         "property float nx\nproperty float ny\nproperty float nz\n"
         "property float u\nproperty float v\n"
         "element face 2\nproperty list uchar int vertex_indices\nend_header\n");
  const float v[5][8] = {{0, 0, 0, 0, 0, 1, 0, 0},      {1, 0, 0, 0, 0, 1, 1, 0},
                         {1, 1, 0, 0, 0, 1, 1, 1},      {0, 1, 0, 0, 0, 1, 0, 1},
                         {2, 0.5f, -3, 0, 1, 0, 0.5f, 0.25f}};
  for (const auto& row : v)
    for (float x : row) b.f32(x);
  b.u8(3);
  b.i32(1);
  b.i32(4);
  b.i32(2);
  b.u8(4);
  for (int i : {0, 1, 2, 3}) b.i32(i);
  return b.data;
}

void expect_blender_layout_mesh(const TriangleMesh& m) {
  ASSERT_EQ(m.positions.size(), 5u);
  expect_vec3(m.positions[4], {2, 0.5f, -3});
  expect_vec3(m.positions[2], {1, 1, 0});
  ASSERT_EQ(m.normals.size(), 5u);
  expect_vec3(m.normals[4], {0, 1, 0});
  expect_vec3(m.normals[0], {0, 0, 1});
  ASSERT_EQ(m.uvs.size(), 5u);
  expect_vec2(m.uvs[4], {0.5f, 0.25f});
  expect_vec2(m.uvs[2], {1, 1});
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{1, 4, 2, 0, 1, 2, 0, 2, 3}));
}

TEST_F(MeshTest, PlyBinaryLittleEndianBlenderLayout) {
  expect_blender_layout_mesh(load_ply(write("le.ply", blender_layout_ply(false))));
}

TEST_F(MeshTest, PlyBinaryBigEndianBlenderLayout) {
  expect_blender_layout_mesh(load_ply(write("be.ply", blender_layout_ply(true))));
}

// Extra properties become Mitsuba's attributes: color_0..2 of the vertices "vertex_color" (3
// channels), a lone `quality` "vertex_quality", a_1 and a_2 (not numbered from 0) one each;
// weight_0 of the faces "face_weight", copied to both triangles of the quad. Written as ASCII
// and as big-endian binary with an int8 and a double among them; both must read the same values.
std::vector<uint8_t> attribute_ply(bool ascii) {
  Bytes b;
  b.big_endian = true;
  b.text(std::string("ply\nformat ") + (ascii ? "ascii" : "binary_big_endian") +
         " 1.0\nelement vertex 4\n"
         "property float x\nproperty float y\nproperty float z\n"
         "property float color_0\nproperty float color_1\nproperty double color_2\n"
         "property char quality\nproperty float a_1\nproperty float a_2\n"
         "element face 2\nproperty float weight_0\nproperty list uchar int vertex_indices\nend_header\n");
  const double v[4][9] = {{0, 0, 0, 0.1, 0.2, 0.3, -4, 1, 2},
                          {1, 0, 0, 0.4, 0.5, 0.6, 5, 3, 4},
                          {1, 1, 0, 0.7, 0.8, 0.9, 6, 5, 6},
                          {0, 1, 0, 1.0, 1.5, 2.0, 7, 7, 8}};
  for (const auto& row : v) {
    if (ascii) {
      for (double x : row) b.text(std::to_string(x) + " ");
      b.text("\n");
      continue;
    }
    for (int k = 0; k < 5; ++k) b.f32(float(row[k]));
    b.f64(row[5]);
    b.i8(int8_t(row[6]));
    b.f32(float(row[7]));
    b.f32(float(row[8]));
  }
  if (ascii) {
    b.text("0.25 3 0 1 2\n0.75 4 0 1 2 3\n");
  } else {
    b.f32(0.25f);
    b.u8(3);
    for (int i : {0, 1, 2}) b.i32(i);
    b.f32(0.75f);
    b.u8(4);
    for (int i : {0, 1, 2, 3}) b.i32(i);
  }
  return b.data;
}

void expect_attributes(const TriangleMesh& m) {
  ASSERT_EQ(m.triangle_count(), 3u);
  const MeshAttribute* color = m.attribute("vertex_color");
  ASSERT_TRUE(color);
  EXPECT_EQ(color->channels, 3);
  EXPECT_FALSE(color->per_face);
  ASSERT_EQ(color->values.size(), 12u);
  EXPECT_FLOAT_EQ(color->values[3], 0.4f);
  EXPECT_FLOAT_EQ(color->values[11], 2.0f);
  const MeshAttribute* quality = m.attribute("vertex_quality");
  ASSERT_TRUE(quality);
  EXPECT_EQ(quality->values, (std::vector<float>{-4, 5, 6, 7}));
  ASSERT_TRUE(m.attribute("vertex_a_1"));
  ASSERT_TRUE(m.attribute("vertex_a_2"));
  EXPECT_EQ(m.attribute("vertex_a_2")->values, (std::vector<float>{2, 4, 6, 8}));
  EXPECT_FALSE(m.attribute("vertex_a"));
  EXPECT_FALSE(m.attribute("vertex_x"));  // what the mesh reads itself is no attribute
  const MeshAttribute* weight = m.attribute("face_weight");
  ASSERT_TRUE(weight);
  EXPECT_TRUE(weight->per_face);
  EXPECT_EQ(weight->values, (std::vector<float>{0.25f, 0.75f, 0.75f}));  // one per triangle
}

TEST_F(MeshTest, PlyExtraPropertiesBecomeMitsubasAttributes) {
  expect_attributes(load_ply(write("attributes_ascii.ply", attribute_ply(true))));
  expect_attributes(load_ply(write("attributes_binary.ply", attribute_ply(false))));
}

TEST_F(MeshTest, PlyNonFiniteAttributeIsRefusedByName) {
  const std::string path = write("nan_attribute.ply",
                                 "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                 "property float z\nproperty float w\nelement face 1\n"
                                 "property list uchar int vertex_indices\nend_header\n"
                                 "0 0 0 1\n1 0 0 nan\n0 1 0 1\n3 0 1 2\n");
  EXPECT_LOAD_ERROR(load_ply(path), path, "attribute 'vertex_w' of vertex 1 is not finite");
}

// Mixed scalar types, skipped properties inside records, a non-uchar list count.
std::vector<uint8_t> mixed_types_ply(bool big_endian) {
  Bytes b;
  b.big_endian = big_endian;
  b.text(std::string("ply\nformat ") +
         (big_endian ? "binary_big_endian" : "binary_little_endian") +
         " 1.0\ncomment mixed types\nelement vertex 4\n"
         "property double x\nproperty int extra\nproperty double y\nproperty int16 z\n"
         "property short texture_u\nproperty ushort texture_v\nproperty int8 pad\n"
         "element material 2\nproperty list int uchar name\nproperty float gloss\n"
         "element face 2\nproperty list ushort uint vertex_indices\nproperty uchar flags\n"
         "end_header\n");
  const double x[4] = {0.5, 1.5, -2.25, 1e-3};
  const double y[4] = {-1.25, 0, 3, 7};
  const int16_t z[4] = {-3, 0, 12, 32767};
  for (int i = 0; i < 4; ++i) {
    b.f64(x[i]);
    b.i32(-123456);
    b.f64(y[i]);
    b.i16(z[i]);
    b.i16(static_cast<int16_t>(i - 2));
    b.u16(static_cast<uint16_t>(60000 + i));
    b.i8(-1);
  }
  for (int k = 0; k < 2; ++k) {  // material records: a list of k+2 bytes and a float
    b.i32(k + 2);
    for (int j = 0; j < k + 2; ++j) b.u8(static_cast<uint8_t>('a' + j));
    b.f32(0.5f);
  }
  b.u16(3);
  for (uint32_t i : {0u, 1u, 2u}) b.u32(i);
  b.u8(1);
  b.u16(4);
  for (uint32_t i : {0u, 2u, 3u, 1u}) b.u32(i);
  b.u8(0);
  return b.data;
}

void expect_mixed_types_mesh(const TriangleMesh& m) {
  ASSERT_EQ(m.positions.size(), 4u);
  expect_vec3(m.positions[0], {0.5f, -1.25f, -3});
  expect_vec3(m.positions[2], {-2.25f, 3, 12});
  expect_vec3(m.positions[3], {1e-3f, 7, 32767});
  EXPECT_TRUE(m.normals.empty());
  ASSERT_EQ(m.uvs.size(), 4u);
  expect_vec2(m.uvs[0], {-2, 60000});
  expect_vec2(m.uvs[3], {1, 60003});
  EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 1}));
}

TEST_F(MeshTest, PlyBinaryMixedTypesBothByteOrders) {
  expect_mixed_types_mesh(load_ply(write("mixed_le.ply", mixed_types_ply(false))));
  expect_mixed_types_mesh(load_ply(write("mixed_be.ply", mixed_types_ply(true))));
}

TEST_F(MeshTest, WritePlyRoundTrip) {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1.0f / 3, 0, 0}, {0, 1e-7f, -5e6f}, {3, 2, 1}};
  mesh.normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0.6f, 0.8f, 0}};
  mesh.uvs = {{0, 0}, {1, 0}, {0.1f, 0.9f}, {-2, 7}};
  mesh.indices = {0, 1, 2, 2, 1, 3};
  const std::string path = (dir_ / "round.ply").string();
  write_ply(path, mesh);
  const TriangleMesh back = load_ply(path);
  ASSERT_EQ(back.positions.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {  // float -> float: bit exact
    for (int k = 0; k < 3; ++k) EXPECT_EQ(back.positions[i][k], mesh.positions[i][k]);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(back.normals[i][k], mesh.normals[i][k]);
    EXPECT_EQ(back.uvs[i].x, mesh.uvs[i].x);
    EXPECT_EQ(back.uvs[i].y, mesh.uvs[i].y);
  }
  EXPECT_EQ(back.indices, mesh.indices);

  mesh.normals.clear();
  mesh.uvs.clear();
  write_ply(path, mesh);
  const TriangleMesh bare = load_ply(path);
  EXPECT_TRUE(bare.normals.empty());
  EXPECT_TRUE(bare.uvs.empty());
  EXPECT_EQ(bare.indices, mesh.indices);

  mesh.indices.push_back(9);
  mesh.indices.push_back(0);
  mesh.indices.push_back(1);
  EXPECT_LOAD_ERROR(write_ply(path, mesh), path, "out of range");
}

std::string ply_header(const std::string& format, const std::string& body_elements) {
  return "ply\nformat " + format + " 1.0\n" + body_elements + "end_header\n";
}
const char* kTriangleElements =
    "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\n";

TEST_F(MeshTest, PlyErrorsNameTheFile) {
  const std::string missing = (dir_ / "missing.ply").string();
  EXPECT_LOAD_ERROR(load_ply(missing), missing, "not found");

  const std::string not_ply = write("not.ply", "solid cube\nfacet normal 0 0 1\n");
  EXPECT_LOAD_ERROR(load_ply(not_ply), not_ply, "not a PLY file");

  const std::string format =
      write("format.ply", ply_header("binary_middle_endian", kTriangleElements));
  EXPECT_LOAD_ERROR(load_ply(format), format, "unknown format");

  const std::string type = write("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"
                                             "property float128 x\nend_header\n0\n");
  EXPECT_LOAD_ERROR(load_ply(type), type, "header line 4: unknown type 'float128'");

  const std::string no_x =
      write("nox.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"
                       "property float y\nproperty float z\n"
                       "element face 0\nproperty list uchar int vertex_indices\n"
                       "end_header\n0 0\n");
  EXPECT_LOAD_ERROR(load_ply(no_x), no_x, "no 'x' property");

  const std::string no_end = write("noend.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_LOAD_ERROR(load_ply(no_end), no_end, "end_header");

  const std::string orphan = write("orphan.ply", "ply\nformat ascii 1.0\nproperty float x\n"
                                                 "end_header\n");
  EXPECT_LOAD_ERROR(load_ply(orphan), orphan, "property before any element");

  const std::string float_count =
      write("floatcount.ply", "ply\nformat ascii 1.0\nelement face 1\n"
                              "property list float int vertex_indices\nend_header\n");
  EXPECT_LOAD_ERROR(load_ply(float_count), float_count, "list count type");

  const std::string no_list = write("nolist.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"
                                                  "property float x\nproperty float y\n"
                                                  "property float z\nelement face 1\n"
                                                  "property int corners\nend_header\n");
  EXPECT_LOAD_ERROR(load_ply(no_list), no_list, "vertex_indices");

  const std::string range = write("range.ply", ply_header("ascii", kTriangleElements) +
                                                   "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
  EXPECT_LOAD_ERROR(load_ply(range), range, "line 13: face 0 references vertex 5, out of range");

  const std::string text = write("text.ply", ply_header("ascii", kTriangleElements) +
                                                 "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n");
  EXPECT_LOAD_ERROR(load_ply(text), text, "invalid number 'zero'");

  const std::string short_ascii =
      write("shortascii.ply",
            ply_header("ascii", kTriangleElements) + "0 0 0\n1 0 0\n0 1 0\n3 0 1");
  EXPECT_LOAD_ERROR(load_ply(short_ascii), short_ascii, "unexpected end of file");

  const std::string nan = write("nan.ply", ply_header("ascii", kTriangleElements) +
                                               "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  EXPECT_LOAD_ERROR(load_ply(nan), nan, "vertex 1 has a non-finite position");

  const std::string lines = write("lines.ply", ply_header("ascii", kTriangleElements) +
                                                   "0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
  EXPECT_LOAD_ERROR(load_ply(lines), lines, "no triangles");
}

TEST_F(MeshTest, PlyBinaryCorruptionIsAnError) {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  mesh.indices = {0, 1, 2, 2, 1, 3};
  const std::string good = (dir_ / "good.ply").string();
  write_ply(good, mesh);
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  const std::string truncated = write("truncated.ply", bytes.substr(0, bytes.size() - 5));
  EXPECT_LOAD_ERROR(load_ply(truncated), truncated, "truncated");
  const std::string no_faces = write("nofaces.ply", bytes.substr(0, bytes.size() - 26));
  EXPECT_LOAD_ERROR(load_ply(no_faces), no_faces, "truncated");

  // A negative signed index and a huge unsigned list length.
  Bytes b;
  b.text(ply_header("binary_little_endian", kTriangleElements));
  for (int i = 0; i < 9; ++i) b.f32(static_cast<float>(i % 2));
  b.u8(3);
  b.i32(0);
  b.i32(-1);
  b.i32(2);
  const std::string negative = write("negative.ply", b.data);
  EXPECT_LOAD_ERROR(load_ply(negative), negative, "references vertex -1, out of range");

  Bytes l;
  l.text(ply_header("binary_little_endian",
                    "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list uint uint vertex_indices\n"));
  for (int i = 0; i < 9; ++i) l.f32(0);
  l.u32(0xffffffffu);
  l.u32(0);
  const std::string long_list = write("longlist.ply", l.data);
  EXPECT_LOAD_ERROR(load_ply(long_list), long_list, "unexpected end of file");
}

// Counts that would need far more bytes than the file has must fail before any allocation
// (under AddressSanitizer a giant allocation would abort the test). The default max_mesh_bytes
// would refuse these counts first; without it, the bytes actually present still do.
TEST_F(MeshTest, PlyHugeCountsFailWithoutAllocating) {
  InputLimits no_budget;
  no_budget.max_mesh_bytes = UINT64_MAX;
  const std::string vertices =
      "element vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\n";
  Bytes b;
  b.text(ply_header("binary_little_endian", vertices));
  for (int i = 0; i < 12; ++i) b.f32(0);
  const std::string binary = write("huge.ply", b.data);
  EXPECT_LOAD_ERROR(load_ply(binary, no_budget), binary, "declares 4000000000 records");
  const std::string ascii = write("huge_ascii.ply", ply_header("ascii", vertices) + "0 0 0\n");
  EXPECT_LOAD_ERROR(load_ply(ascii, no_budget), ascii, "declares 4000000000 records");
  const std::string faces =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1000000000000\nproperty list uchar int vertex_indices\n";
  Bytes f;
  f.text(ply_header("binary_little_endian", faces));
  for (int i = 0; i < 9; ++i) f.f32(0);
  f.u8(3);
  for (int i = 0; i < 3; ++i) f.i32(i);
  const std::string binary_faces = write("huge_faces.ply", f.data);
  EXPECT_LOAD_ERROR(load_ply(binary_faces, no_budget), binary_faces, "declares 1000000000000 records");
  const std::string ascii_faces =
      write("huge_faces_ascii.ply", ply_header("ascii", faces) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_LOAD_ERROR(load_ply(ascii_faces, no_budget), ascii_faces, "declares 1000000000000 records");
  const std::string many =
      write("many.ply", "ply\nformat ascii 1.0\nelement vertex 5000000000\n"
                        "property float x\nproperty float y\nproperty float z\n"
                        "element face 1\nproperty list uchar int vertex_indices\n"
                        "end_header\n");
  EXPECT_LOAD_ERROR(load_ply(many), many, "32-bit indices");
  const std::string overflow =
      write("overflow.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999999999999\n");
  EXPECT_LOAD_ERROR(load_ply(overflow), overflow, "invalid element count");
  // Elements without properties store nothing, whatever their count.
  const std::string empty_element =
      write("emptyelement.ply", "ply\nformat binary_little_endian 1.0\n"
                                "element nothing 18446744073709551615\n" +
                                    std::string(kTriangleElements) + "end_header\n");
  EXPECT_LOAD_ERROR(load_ply(empty_element), empty_element, "truncated");
}

// A million triangles: a regular grid written by write_ply, positions checked against the grid.
TEST_F(MeshTest, PlyMillionTriangles) {
  constexpr uint32_t kCells = 708;  // 2 * 708^2 = 1,002,528 triangles
  constexpr uint32_t kSide = kCells + 1;
  TriangleMesh grid;
  grid.positions.reserve(kSide * kSide);
  grid.normals.assign(kSide * kSide, Vec3(0, 0, 1));
  for (uint32_t j = 0; j < kSide; ++j)
    for (uint32_t i = 0; i < kSide; ++i) {
      grid.positions.emplace_back(static_cast<float>(i), static_cast<float>(j), 0.0f);
      grid.uvs.emplace_back(i / float(kCells), j / float(kCells));
    }
  for (uint32_t j = 0; j < kCells; ++j)
    for (uint32_t i = 0; i < kCells; ++i) {
      const uint32_t a = j * kSide + i;
      grid.indices.insert(grid.indices.end(),
                          {a, a + 1, a + kSide, a + kSide, a + 1, a + kSide + 1});
    }
  const std::string path = (dir_ / "grid.ply").string();
  write_ply(path, grid);

  const auto start = std::chrono::steady_clock::now();
  const TriangleMesh m = load_ply(path);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ figures  ] load_ply: %zu triangles, %zu vertices, %.1f MB in %.3f s\n",
              m.triangle_count(), m.positions.size(), fs::file_size(path) / 1e6, seconds);

  ASSERT_EQ(m.triangle_count(), size_t(2) * kCells * kCells);
  ASSERT_EQ(m.positions.size(), size_t(kSide) * kSide);
  for (uint32_t j = 0; j < kSide; j += 97)
    for (uint32_t i = 0; i < kSide; i += 89)
      expect_vec3(m.positions[j * kSide + i], {float(i), float(j), 0});
  const size_t last_cell = size_t(kCells) * kCells - 1;
  const uint32_t a = (kCells - 1) * kSide + (kCells - 1);
  EXPECT_EQ(m.indices[6 * last_cell + 5], a + kSide + 1);
  expect_vec2(m.uvs.back(), {1, 1});
}

// ---------------------------------------------------------------------------------------------
// Mitsuba .serialized

struct SerializedShape {
  uint16_t version = 4;
  uint32_t flags = 0x1000;
  std::string name = "shape";
  std::vector<double> positions, normals, uvs, colors;  // flat
  std::vector<uint32_t> indices;
  uint64_t vertex_count_override = 0;  // nonzero: claim this many vertices
};

std::vector<uint8_t> serialized_shape_bytes(const SerializedShape& s) {
  const bool dp = (s.flags & 0x2000) != 0;
  Bytes raw;
  raw.u32(s.flags);
  if (s.version == 4) {
    raw.text(s.name);
    raw.u8(0);
  }
  raw.u64(s.vertex_count_override ? s.vertex_count_override : s.positions.size() / 3);
  raw.u64(s.indices.size() / 3);
  for (const auto* array : {&s.positions, &s.normals, &s.uvs, &s.colors})
    for (double v : *array) dp ? raw.f64(v) : raw.f32(static_cast<float>(v));
  for (uint32_t i : s.indices) raw.u32(i);
  uLongf size = compressBound(raw.data.size());
  std::vector<uint8_t> packed(size);
  EXPECT_EQ(compress2(packed.data(), &size, raw.data.data(), raw.data.size(), 9), Z_OK);
  packed.resize(size);
  Bytes out;
  out.u16(0x041C);
  out.u16(s.version);
  out.append(packed);
  return out.data;
}

std::vector<uint8_t> serialized_file(const std::vector<SerializedShape>& shapes, bool dictionary) {
  Bytes file;
  std::vector<uint64_t> offsets;
  for (const SerializedShape& s : shapes) {
    offsets.push_back(file.data.size());
    file.append(serialized_shape_bytes(s));
  }
  if (dictionary) {
    for (uint64_t o : offsets)
      shapes[0].version == 4 ? file.u64(o) : file.u32(static_cast<uint32_t>(o));
    file.u32(static_cast<uint32_t>(shapes.size()));
  }
  return file.data;
}

SerializedShape plane_shape() {
  SerializedShape s;
  s.flags = 0x1000 | 0x0001 | 0x0002;  // single precision, normals, uvs
  s.name = "plane";
  s.positions = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  s.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  s.uvs = {0, 0, 1, 0, 1, 1, 0, 1};
  s.indices = {0, 1, 2, 0, 2, 3};
  return s;
}

SerializedShape double_shape() {
  SerializedShape s;
  s.flags = 0x2000 | 0x0008;  // double precision, vertex colours (skipped)
  s.name = "triangle in double precision";
  s.positions = {0.125, 2, 3, 4, 5.5, 6, 7, 8, -9.75};
  s.colors = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  s.indices = {2, 1, 0};
  return s;
}

TEST_F(MeshTest, SerializedVersion4MultipleShapes) {
  const std::string path =
      write("two.serialized", serialized_file({plane_shape(), double_shape()}, true));
  const TriangleMesh plane = load_serialized(path, 0);
  ASSERT_EQ(plane.positions.size(), 4u);
  expect_vec3(plane.positions[2], {1, 1, 0});
  ASSERT_EQ(plane.normals.size(), 4u);
  expect_vec3(plane.normals[3], {0, 0, 1});
  ASSERT_EQ(plane.uvs.size(), 4u);
  expect_vec2(plane.uvs[3], {0, 1});  // not flipped
  EXPECT_EQ(plane.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));

  const TriangleMesh tri = load_serialized(path, 1);
  ASSERT_EQ(tri.positions.size(), 3u);
  expect_vec3(tri.positions[0], {0.125f, 2, 3});
  expect_vec3(tri.positions[2], {7, 8, -9.75f});
  EXPECT_TRUE(tri.normals.empty());
  EXPECT_TRUE(tri.uvs.empty());
  EXPECT_EQ(tri.indices, (std::vector<uint32_t>{2, 1, 0}));

  EXPECT_LOAD_ERROR(load_serialized(path, 2), path,
                    "shape_index 2 is out of range (the file has 2 shapes)");
  EXPECT_LOAD_ERROR(load_serialized(path, -1), path, "negative");
}

TEST_F(MeshTest, SerializedVersion3AndMissingDictionary) {
  SerializedShape a = double_shape(), b = plane_shape();
  a.version = b.version = 3;
  const std::string v3 = write("v3.serialized", serialized_file({a, b}, true));
  expect_vec3(load_serialized(v3, 0).positions[1], {4, 5.5f, 6});
  EXPECT_EQ(load_serialized(v3, 1).triangle_count(), 2u);

  const std::string bare = write("bare.serialized", serialized_file({plane_shape()}, false));
  EXPECT_EQ(load_serialized(bare, 0).triangle_count(), 2u);
  EXPECT_LOAD_ERROR(load_serialized(bare, 1), bare, "dictionary");
}

TEST_F(MeshTest, SerializedFaceNormalsFlagDropsVertexNormals) {
  SerializedShape s = plane_shape();
  s.flags |= 0x0010;
  const TriangleMesh m = load_serialized(write("faceted.serialized", serialized_file({s}, true)));
  EXPECT_TRUE(m.normals.empty());
  EXPECT_EQ(m.uvs.size(), 4u);  // the arrays after the skipped normals still line up
  expect_vec2(m.uvs[2], {1, 1});
}

TEST_F(MeshTest, SerializedCorruptionIsAnError) {
  const std::string missing = (dir_ / "missing.serialized").string();
  EXPECT_LOAD_ERROR(load_serialized(missing), missing, "not found");

  std::vector<uint8_t> good = serialized_file({plane_shape()}, false);
  std::vector<uint8_t> magic = good;
  magic[0] = 0x04;  // byte-swapped id, as written by very old Mitsuba versions
  magic[1] = 0x1C;
  const std::string magic_path = write("magic.serialized", magic);
  EXPECT_LOAD_ERROR(load_serialized(magic_path), magic_path, "0x041C");

  std::vector<uint8_t> version = good;
  version[2] = 5;
  const std::string version_path = write("version.serialized", version);
  EXPECT_LOAD_ERROR(load_serialized(version_path), version_path, "unsupported version 5");

  const std::string tiny = write("tiny.serialized", std::vector<uint8_t>{0x1C, 0x04});
  EXPECT_LOAD_ERROR(load_serialized(tiny), tiny, "too short");

  // A mesh large enough that half of its compressed data passes the size check.
  SerializedShape big;
  for (int i = 0; i < 3000; ++i) {
    big.positions.insert(big.positions.end(), {std::sin(i * 1.0), std::cos(i * 2.0), i * 0.1});
    big.indices.insert(big.indices.end(),
                       {uint32_t(i), uint32_t((i + 1) % 3000), uint32_t((i * 7) % 3000)});
  }
  const std::vector<uint8_t> big_bytes = serialized_file({big}, false);
  const std::string truncated = write("truncated.serialized",
      std::vector<uint8_t>(big_bytes.begin(), big_bytes.begin() + big_bytes.size() / 2));
  EXPECT_LOAD_ERROR(load_serialized(truncated), truncated, "truncated");

  std::vector<uint8_t> flipped = big_bytes;
  for (size_t i = flipped.size() / 3; i < flipped.size() / 3 + 16; ++i) flipped[i] ^= 0x5A;
  const std::string corrupt = write("corrupt.serialized", flipped);
  EXPECT_LOAD_ERROR(load_serialized(corrupt), corrupt, "serialized mesh file");

  SerializedShape range = plane_shape();
  range.indices[4] = 7;
  const std::string range_path = write("range.serialized", serialized_file({range}, true));
  EXPECT_LOAD_ERROR(load_serialized(range_path), range_path, "references vertex 7, out of range");

  // A header claiming a billion vertices in a few dozen compressed bytes.
  SerializedShape liar = plane_shape();
  liar.vertex_count_override = 1000000000;
  const std::string liar_path = write("liar.serialized", serialized_file({liar}, true));
  EXPECT_LOAD_ERROR(load_serialized(liar_path), liar_path, "compressed bytes can hold");

  // A dictionary pointing into the middle of the data is not trusted.
  std::vector<uint8_t> dict = serialized_file({plane_shape(), double_shape()}, true);
  dict[dict.size() - 12] ^= 0x01;  // low byte of the second offset
  const std::string dict_path = write("dict.serialized", dict);
  EXPECT_LOAD_ERROR(load_serialized(dict_path, 1), dict_path, "dictionary");
}

// ---------------------------------------------------------------------------------------------
// Real meshes

TEST(MeshThirdParty, LoadsEveryMeshOfTheCompatibilityScenes) {
  const fs::path root = fs::path(SPECTRA_SHARED_DIR) / "thirdparty-scenes";
  if (test::shared_data_missing(root)) GTEST_SKIP() << "no " << root << " (the project's ../shared)";
  size_t files = 0, triangles = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string path = entry.path().string();
    const std::string ext = entry.path().extension().string();
    SCOPED_TRACE(path);
    if (ext == ".obj") {
      const TriangleMesh m = load_obj(path);
      expect_valid(m, path);
      triangles += m.triangle_count();
    } else if (ext == ".ply") {
      const TriangleMesh m = load_ply(path);
      expect_valid(m, path);
      triangles += m.triangle_count();
    } else if (ext == ".serialized") {
      // The shape count is the file's last uint32 (little endian).
      std::ifstream in(path, std::ios::binary | std::ios::ate);
      in.seekg(-4, std::ios::end);
      uint8_t c[4] = {};
      in.read(reinterpret_cast<char*>(c), 4);
      const uint32_t count = c[0] | (c[1] << 8) | (c[2] << 16) | (uint32_t(c[3]) << 24);
      ASSERT_GT(count, 0u);
      ASSERT_LT(count, 1000u);
      for (uint32_t i = 0; i < count; ++i) {
        const TriangleMesh m = load_serialized(path, static_cast<int>(i));
        expect_valid(m, path + "@" + std::to_string(i));
        triangles += m.triangle_count();
      }
    } else {
      continue;
    }
    ++files;
  }
  std::printf("[ figures  ] %zu mesh files, %zu triangles in total\n", files, triangles);
  EXPECT_GT(files, 0u);
}

// Counts read off the files themselves (header lines, `f` lines), not from our loaders.
TEST(MeshThirdParty, KnownCounts) {
  const fs::path root = fs::path(SPECTRA_SHARED_DIR) / "thirdparty-scenes";
  if (test::shared_data_missing(root)) GTEST_SKIP() << "no " << root << " (the project's ../shared)";
  // teapot.ply: "element vertex 1177", "element face 2256", every face a triangle.
  const TriangleMesh teapot = load_ply((root / "mi_hello/common/meshes/teapot.ply").string());
  EXPECT_EQ(teapot.positions.size(), 1177u);
  EXPECT_EQ(teapot.triangle_count(), 2256u);
  // cbox_floor.obj: 12 `v` lines but one quad `f 1 2 3 4`: 4 used vertices, 2 triangles.
  const fs::path cbox = root / "mi_cbox_spectral/scenes/cbox/meshes";
  const TriangleMesh floor = load_obj((cbox / "cbox_floor.obj").string());
  EXPECT_EQ(floor.positions.size(), 4u);
  EXPECT_EQ(floor.triangle_count(), 2u);
  expect_vec3(floor.positions[2], {0, 0, 559.2f});
  // cbox_largebox.obj: 12 triangles, 6 normals.
  const TriangleMesh box = load_obj((cbox / "cbox_largebox.obj").string());
  EXPECT_EQ(box.triangle_count(), 12u);
  EXPECT_EQ(box.normals.size(), box.positions.size());
  // Mesh000.obj of the staircase: 3127 `f` lines, all triangles, with uvs and normals.
  const TriangleMesh stairs =
      load_obj((root / "bb_staircase2/staircase2/models/Mesh000.obj").string());
  EXPECT_EQ(stairs.triangle_count(), 3127u);
  EXPECT_FALSE(stairs.uvs.empty());
  EXPECT_FALSE(stairs.normals.empty());
}

}  // namespace
}  // namespace spectra

namespace spectra {
namespace {

// A regular octahedron about the origin: by symmetry every angle-weighted vertex normal points
// along its vertex; on a flat quad every normal is the face normal.
TEST(VertexNormals, OctahedronAndFlatQuad) {
  TriangleMesh octa;
  octa.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  octa.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  compute_vertex_normals(octa);
  ASSERT_EQ(octa.normals.size(), 6u);
  for (size_t v = 0; v < 6; ++v)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(octa.normals[v][c], octa.positions[v][c], 1e-6) << v;

  TriangleMesh quad;
  quad.positions = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  quad.indices = {0, 1, 2, 2, 3, 0, 0, 0, 1};  // the last triangle is degenerate and ignored
  compute_vertex_normals(quad);
  for (const Vec3& n : quad.normals) EXPECT_NEAR(n.z, 1.0f, 1e-6);
}

// An uneven fan: the weights are the corner angles, not the triangle areas. The centre vertex
// of two triangles at right angles (90° and 45° corners) gets normalize(90°·n1 + 45°·n2).
TEST(VertexNormals, WeightsAreCornerAngles) {
  TriangleMesh m;
  // Triangle A in the z = 0 plane with a 90° corner at the origin, triangle B in the x = 0 plane
  // with a 45° corner there.
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 1}};
  m.indices = {0, 1, 2, 0, 4, 3};
  compute_vertex_normals(m);
  const Vec3 n_a(0, 0, 1), n_b = normalize(cross(m.positions[4] - m.positions[0], m.positions[3] - m.positions[0]));
  const Vec3 expected = normalize(n_a * float(M_PI / 2) + n_b * float(M_PI / 4));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(m.normals[0][c], expected[c], 1e-6);
}

}  // namespace
}  // namespace spectra
