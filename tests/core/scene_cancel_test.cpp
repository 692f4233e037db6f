// Cancelling a scene build (scene_builder.h, RenderScene::commit): a raised CancelToken ends
// build_scene before it reads a shape's file, and stops Embree's BVH build through its progress
// monitor instead of letting it run to the end.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "spectra/render/render_scene.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"
#include "spectra/shapes/shape.h"

namespace spectra {
namespace {

const std::string kVirtual = SPECTRA_TEST_DATA_DIR "/scenes/virtual.xml";

// A scene whose only shape is a mesh file that does not exist: building it fails when the
// file is read.
const char* kMissingMesh = R"(<scene version="3.0.0">
  <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="8"/>
    <integer name="height" value="8"/></film></sensor>
  <shape type="ply"><string name="filename" value="no_such_mesh.ply"/></shape>
</scene>)";

TEST(SceneCancel, ARaisedTokenStopsTheBuildBeforeAShapeIsRead) {
  const SceneDescription desc = parse_scene_description(kMissingMesh, kVirtual);
  EXPECT_THROW(build_scene(desc), SceneError);  // control: the file is read and found missing
  CancelToken cancel;
  cancel.cancel();
  EXPECT_THROW(build_scene(desc, &cancel), Cancelled);
}

// A grid of 2·n² triangles in the plane z = 0.
TriangleMesh grid(int n) {
  TriangleMesh m;
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) m.positions.emplace_back(float(x) / n, float(y) / n, 0.0f);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const uint32_t i = uint32_t(y * (n + 1) + x);
      m.indices.insert(m.indices.end(), {i, i + 1, i + uint32_t(n) + 1, i + 1, i + uint32_t(n) + 2, i + uint32_t(n) + 1});
    }
  return m;
}

double commit_seconds(const CancelToken* cancel, bool& cancelled) {
  RenderScene scene;
  scene.add_shape(make_mesh_shape(grid(700), false, false, "grid"));  // 980,000 triangles
  const auto start = std::chrono::steady_clock::now();
  cancelled = false;
  try {
    scene.commit(cancel);
  } catch (const Cancelled&) {
    cancelled = true;
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(SceneCancel, ARaisedTokenStopsTheBvhBuild) {
  bool cancelled = false;
  // The warm build (the second: threads started, memory mapped) is the yardstick.
  commit_seconds(nullptr, cancelled);
  const double full = commit_seconds(nullptr, cancelled);
  EXPECT_FALSE(cancelled);
  CancelToken cancel;
  cancel.cancel();
  const double stopped = commit_seconds(&cancel, cancelled);
  std::printf("BVH build of 980,000 triangles: %.3f s in full, %.3f s with the token raised\n", full, stopped);
  EXPECT_TRUE(cancelled);
  // Embree stops at its first progress report instead of finishing the build; the same
  // build's full time in this process is the yardstick, not a fixed number of seconds.
  EXPECT_LT(stopped, 0.1 * full);
}

}  // namespace
}  // namespace spectra
