// Tests for what `spectra submit` uploads with a scene (service/cli/scene_assets.h) and for its
// --sweep syntax (service/cli/submit_sweep.h). Each test writes its own scene folder, so the
// expected lists are the files the test created.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "cli_args.h"
#include "scene_assets.h"
#include "submit_sweep.h"

namespace spectra::cli {
namespace {

namespace fs = std::filesystem;

class SceneFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    base = fs::temp_directory_path() /
           ("spectra_assets_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(base);
    root = base / "scene";
    fs::create_directories(root);
  }
  void TearDown() override { fs::remove_all(base); }
  std::string write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.lexically_normal().string();
  }
  fs::path base, root;
};

const char* kObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST_F(SceneFolder, EveryReferencedFileUnderItsRelativeName) {
  const std::string inc = write(root / "parts/light.xml",
                                "<scene version=\"3.0.0\"><shape type=\"obj\">"
                                "<string name=\"filename\" value=\"meshes/lamp.obj\"/>"
                                "<emitter type=\"area\"><spectrum name=\"radiance\" filename=\"spd/lamp.spd\"/></emitter>"
                                "</shape></scene>\n");
  const std::string lamp = write(root / "meshes/lamp.obj", kObj);
  const std::string spd = write(root / "spd/lamp.spd", "400 1\n700 1\n");
  const std::string a = write(root / "meshes/a.obj", kObj);
  const std::string b = write(root / "meshes/b.obj", kObj);
  write(root / "meshes/unused.obj", kObj);
  const std::string scene = write(root / "scene.xml",
                                  "<scene version=\"3.0.0\">\n"
                                  "  <default name=\"mesh\" value=\"a\"/>\n"
                                  "  <include filename=\"parts/light.xml\"/>\n"
                                  "  <shape type=\"obj\"><string name=\"filename\" value=\"meshes/$mesh.obj\"/></shape>\n"
                                  "</scene>\n");
  // A sweep over the mesh: both a.obj and b.obj go up, unused.obj does not.
  const auto sets = asset_override_sets({parse_sweep_arg("mesh=a,b")}, 64);
  const SceneAssets assets = collect_scene_assets(scene, sets);
  EXPECT_EQ(assets.local_error, "");
  std::vector<std::pair<std::string, std::string>> got;
  for (const SceneAsset& f : assets.files) got.emplace_back(f.name, f.path);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"meshes/a.obj", a}, {"meshes/b.obj", b}, {"meshes/lamp.obj", lamp},
      {"parts/light.xml", inc}, {"spd/lamp.spd", spd}};
  EXPECT_EQ(got, expected);
}

TEST_F(SceneFolder, FileOutsideTheSceneFolderIsAnError) {
  write(base / "common/tri.obj", kObj);
  const std::string scene = write(root / "scene.xml",
                                  "<scene version=\"3.0.0\"><path value=\"../common\"/>"
                                  "<shape type=\"obj\"><string name=\"filename\" value=\"tri.obj\"/></shape></scene>\n");
  try {
    collect_scene_assets(scene, {{}});
    FAIL() << "no error";
  } catch (const AssetError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the scene folder"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tri.obj"), std::string::npos) << e.what();
  }
}

TEST_F(SceneFolder, UnderARootFilesAreNamedRelativeToIt) {
  // mitsuba-data's hello.xml layout: the scene's <path> names a sibling folder of its own.
  const std::string tri = write(base / "common/tri.obj", kObj);
  const std::string scene = write(root / "scene.xml",
                                  "<scene version=\"3.0.0\"><path value=\"../common\"/>"
                                  "<shape type=\"obj\"><string name=\"filename\" value=\"tri.obj\"/></shape></scene>\n");
  const SceneAssets assets = collect_scene_assets(scene, {{}}, base.string());
  EXPECT_EQ(assets.local_error, "");
  ASSERT_EQ(assets.files.size(), 1u);
  EXPECT_EQ(assets.files[0].name, "common/tri.obj");
  EXPECT_EQ(assets.files[0].path, tri);
  // The scene goes up beside them, so that its <path> finds the same folder on the server.
  EXPECT_EQ(upload_name(scene, base.string()), "scene/scene.xml");
  EXPECT_EQ(upload_name(scene, ""), "scene.xml");
  EXPECT_THROW(upload_name(scene, (base / "common").string()), AssetError);
}

TEST_F(SceneFolder, SceneThatDoesNotLoadLocallyIsReportedNotThrown) {
  const std::string scene = write(root / "scene.xml",
                                  "<scene version=\"3.0.0\">\n  <shape type=\"obj\">\n"
                                  "    <string name=\"filename\" value=\"missing.obj\"/></shape></scene>\n");
  SceneAssets assets;
  ASSERT_NO_THROW(assets = collect_scene_assets(scene, {{}}));
  EXPECT_TRUE(assets.files.empty());
  EXPECT_NE(assets.local_error.find("missing.obj"), std::string::npos) << assets.local_error;
  EXPECT_NE(assets.local_error.find("scene.xml:3"), std::string::npos) << assets.local_error;
}

TEST_F(SceneFolder, UnknownSweepParameterStillFindsTheFilesOfTheDefaults) {
  const std::string mesh = write(root / "m.obj", kObj);
  const std::string scene = write(root / "scene.xml",
                                  "<scene version=\"3.0.0\"><shape type=\"obj\">"
                                  "<string name=\"filename\" value=\"m.obj\"/></shape></scene>\n");
  const SceneAssets assets = collect_scene_assets(scene, asset_override_sets({parse_sweep_arg("nosuch=1,2")}, 64));
  ASSERT_EQ(assets.files.size(), 1u);
  EXPECT_EQ(assets.files[0].name, "m.obj");
  EXPECT_EQ(assets.files[0].path, mesh);
  EXPECT_EQ(assets.local_error, "");
}

TEST(SweepArgs, ListsAndRanges) {
  const SweepArg list = parse_sweep_arg("thickness=500,700,1000");
  EXPECT_EQ(list.parameter, "thickness");
  EXPECT_FALSE(list.is_range);
  EXPECT_EQ(list.values, (std::vector<std::string>{"500", "700", "1000"}));
  const SweepArg range = parse_sweep_arg("temperature=2500:7000:1500");
  EXPECT_TRUE(range.is_range);
  EXPECT_EQ(range.start, 2500);
  EXPECT_EQ(range.stop, 7000);
  EXPECT_EQ(range.step, 1500);
  EXPECT_EQ(sweep_values(range, 100), (std::vector<std::string>{"2500", "4000", "5500", "7000"}));
  // 0.1 steps: 0.1*3 is 0.30000000000000004, which the server substitutes as "0.3".
  EXPECT_EQ(sweep_values(parse_sweep_arg("x=0:0.3:0.1"), 100),
            (std::vector<std::string>{"0", "0.1", "0.2", "0.3"}));
  EXPECT_EQ(sweep_values(parse_sweep_arg("x=1:0:-0.5"), 100), (std::vector<std::string>{"1", "0.5", "0"}));
  EXPECT_EQ(sweep_values(parse_sweep_arg("x=5:5:0"), 100), std::vector<std::string>{"5"});
  // Invalid or oversized ranges are left to the server to report.
  EXPECT_TRUE(sweep_values(parse_sweep_arg("x=0:1:0"), 100).empty());
  EXPECT_TRUE(sweep_values(parse_sweep_arg("x=0:1:-1"), 100).empty());
  EXPECT_TRUE(sweep_values(parse_sweep_arg("x=0:1e9:1"), 100).empty());
  EXPECT_EQ(parse_sweep_arg("$x=1").parameter, "x");
}

TEST(SweepArgs, BadSyntaxIsAUsageError) {
  for (const char* bad : {"thickness", "=1,2", "thickness=", "thickness=1,,2", "t=1:2",
                          "t=a:2:1", "t=1:2:nan", "t=1:2:3:4"})
    EXPECT_THROW(parse_sweep_arg(bad), UsageError) << bad;
}

TEST(SweepArgs, OverrideSetsVaryOneAxisAtATime) {
  const auto sets = asset_override_sets({parse_sweep_arg("a=1,2,3"), parse_sweep_arg("b=x,y")}, 64);
  const std::vector<std::map<std::string, std::string>> expected = {
      {{"a", "1"}, {"b", "x"}}, {{"a", "2"}, {"b", "x"}}, {{"a", "3"}, {"b", "x"}},
      {{"a", "1"}, {"b", "y"}}};
  EXPECT_EQ(sets, expected);
  EXPECT_EQ(asset_override_sets({parse_sweep_arg("a=0:1000:1")}, 16).size(), 1u);
}

}  // namespace
}  // namespace spectra::cli
