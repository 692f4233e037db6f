// Tests for referenced_files() (spectra/scene/scene_files.h): the files a scene reads, listed without
// building it. Each test writes its own small scene folder, so the expected lists are the files
// the test itself created.
#include "spectra/scene/scene_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <unistd.h>

namespace spectra {
namespace {

namespace fs = std::filesystem;

class SceneFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() /
           ("spectra_scene_files_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root);
    fs::create_directories(root);
  }
  void TearDown() override { fs::remove_all(root); }
  std::string write(const std::string& rel, const std::string& text) {
    const fs::path p = root / rel;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.lexically_normal().string();
  }
  fs::path root;
};

const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST_F(SceneFolder, ListsIncludesSpectraAndMeshesOnceEach) {
  const std::string mesh = write("meshes/tri.obj", kTriangleObj);
  const std::string other = write("res/other.obj", kTriangleObj);
  const std::string spd = write("spectra/lamp.spd", "400 1\n700 2\n");
  const std::string inc = write("parts/light.xml",
                                "<scene version=\"3.0.0\">\n"
                                "  <shape type=\"obj\"><string name=\"filename\" value=\"meshes/tri.obj\"/>\n"
                                "    <emitter type=\"area\"><spectrum name=\"radiance\" filename=\"spectra/lamp.spd\"/></emitter>\n"
                                "  </shape>\n"
                                "</scene>\n");
  const std::string scene = write("scene.xml",
                                  "<scene version=\"3.0.0\">\n"
                                  "  <path value=\"res\"/>\n"
                                  "  <default name=\"mesh\" value=\"tri\"/>\n"
                                  "  <include filename=\"parts/light.xml\"/>\n"
                                  "  <bsdf type=\"diffuse\" id=\"white\"/>\n"
                                  "  <shape type=\"obj\" id=\"a\"><string name=\"filename\" value=\"meshes/$mesh.obj\"/><ref id=\"white\"/></shape>\n"
                                  "  <shape type=\"obj\" id=\"b\"><string name=\"filename\" value=\"other.obj\"/><ref id=\"white\"/></shape>\n"
                                  "</scene>\n");
  const SceneDescription desc = load_scene_description(scene);
  const std::vector<std::string> files = referenced_files(desc);
  // Loader-read files first (include, then the spectrum file inside it), then meshes in document
  // order; tri.obj is named twice (include and $mesh) and listed once; other.obj resolves in the
  // <path> folder.
  const std::vector<std::string> expected = {inc, spd, mesh, other};
  EXPECT_EQ(files, expected);
  // Listing marks nothing used: the shapes' filename parameters are still unread.
  EXPECT_THROW(desc.root->check_all_used(), SceneError);
}

TEST_F(SceneFolder, OverridesChooseTheFile) {
  const std::string a = write("a.obj", kTriangleObj);
  const std::string b = write("b.obj", kTriangleObj);
  const std::string scene = write("scene.xml",
                                  "<scene version=\"3.0.0\">\n"
                                  "  <default name=\"which\" value=\"a\"/>\n"
                                  "  <shape type=\"obj\"><string name=\"filename\" value=\"$which.obj\"/></shape>\n"
                                  "</scene>\n");
  EXPECT_EQ(referenced_files(load_scene_description(scene)), std::vector<std::string>{a});
  EXPECT_EQ(referenced_files(load_scene_description(scene, {{"which", "b"}})),
            std::vector<std::string>{b});
}

TEST_F(SceneFolder, SceneWithoutFilesListsNothing) {
  const std::string scene = write("scene.xml",
                                  "<scene version=\"3.0.0\">\n"
                                  "  <shape type=\"sphere\"><string name=\"label\" value=\"filename\"/></shape>\n"
                                  "</scene>\n");
  EXPECT_TRUE(referenced_files(load_scene_description(scene)).empty());
}

TEST_F(SceneFolder, MissingMeshIsASceneErrorWithFileAndLine) {
  const std::string scene = write("scene.xml",
                                  "<scene version=\"3.0.0\">\n"
                                  "  <shape type=\"obj\">\n"
                                  "    <string name=\"filename\" value=\"missing.obj\"/>\n"
                                  "  </shape>\n"
                                  "</scene>\n");
  const SceneDescription desc = load_scene_description(scene);
  try {
    referenced_files(desc);
    FAIL() << "no error for a missing mesh";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("scene.xml:3"), std::string::npos) << m;
    EXPECT_NE(m.find("missing.obj"), std::string::npos) << m;
    EXPECT_NE(m.find("filename"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace spectra
