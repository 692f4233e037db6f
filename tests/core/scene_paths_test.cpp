// The folder rule of core/src/scene/scene_paths.cpp (require_inside_root): every file a scene
// reads must resolve, symbolic links followed, inside the allowed folder (the sandbox a server
// passes, else the scene folder). Before it, the CLI followed a symbolic link or a `<path
// value="..">` folder out of the scene folder and loaded what it found.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "scene/scene_paths.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"
#include "temp_folder.h"
#include "error_of.h"

namespace spectra {
namespace {

namespace fs = std::filesystem;

using test::error_of;

#define EXPECT_ERROR_HAS(message, needle)                                       \
  do {                                                                          \
    const std::string m_ = (message);                                           \
    EXPECT_NE(m_.find(needle), std::string::npos) << "message: '" << m_ << "'"; \
  } while (0)

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

const std::string kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
const std::string kSensor =
    "<sensor type=\"perspective\"><film type=\"hdrfilm\"><integer name=\"width\" value=\"4\"/>"
    "<integer name=\"height\" value=\"4\"/></film></sensor>";

std::string obj_shape(const std::string& file) {
  return "<shape type=\"obj\"><string name=\"filename\" value=\"" + file + "\"/></shape>";
}

// <base>/outside holds files the scene must not read; <base>/scene is the scene folder, whose
// scene.xml has the camera on line 1 and `body` from line 2.
class SceneFolderRule : public ::testing::Test {
 protected:
  SceneFolderRule() : base_("scene_paths") {
    write(outside() / "secret.obj", kTriangleObj);
    write(outside() / "secret.xml", "<scene version=\"3.0.0\">" + obj_shape("inside.obj") + "</scene>\n");
    write(outside() / "secret.spd", "500 0.5\n600 0.5\n");
    write(scene() / "inside.obj", kTriangleObj);
  }
  fs::path outside() const { return base_.path() / "outside"; }
  fs::path scene() const { return base_.path() / "scene"; }
  std::string scene_file(const std::string& body) const {
    write(scene() / "scene.xml", "<scene version=\"3.0.0\">" + kSensor + "\n" + body + "\n</scene>\n");
    return (scene() / "scene.xml").string();
  }
  // The error of loading and building, or "".
  std::string build_error(const std::string& body, const std::string& sandbox = "") const {
    const std::string file = scene_file(body);
    return error_of([&] { build_scene(load_scene_description(file, {}, sandbox)); });
  }
  test::TempFolder base_;
};

TEST_F(SceneFolderRule, SymbolicLinkToAMeshOutsideIsRefused) {
  fs::create_symlink(outside() / "secret.obj", scene() / "link.obj");
  const std::string m = build_error(obj_shape("link.obj"));
  EXPECT_ERROR_HAS(m, "scene.xml:2: parameter 'filename' of shape 'obj': 'link.obj' resolves to '" +
                          scene::resolved((outside() / "secret.obj").string()) +
                          "' (through a symbolic link), which lies outside the allowed folder '" +
                          scene::resolved(scene().string()) + "'");
  // The same under a server's sandbox (the job's upload folder).
  EXPECT_ERROR_HAS(build_error(obj_shape("link.obj"), scene().string()), "lies outside the allowed folder");
  // A linked folder, too.
  fs::create_directory_symlink(outside(), scene() / "meshes");
  EXPECT_ERROR_HAS(build_error(obj_shape("meshes/secret.obj")), "'meshes/secret.obj' resolves to");
}

TEST_F(SceneFolderRule, ResourcePathOutsideTheSceneFolderIsRefused) {
  // `<path value="../outside">` made the CLI load ../outside/secret.obj with exit 0.
  const std::string m = build_error("<path value=\"../outside\"/>\n" + obj_shape("secret.obj"));
  EXPECT_ERROR_HAS(m, "scene.xml:3: parameter 'filename' of shape 'obj': 'secret.obj' resolves to '" +
                          scene::resolved((outside() / "secret.obj").string()) +
                          "', which lies outside the allowed folder");
  // A sandbox around both folders allows it (mitsuba-data's hello.xml layout).
  EXPECT_EQ(build_error("<path value=\"../outside\"/>\n" + obj_shape("secret.obj"), base_.path().string()), "");
}

TEST_F(SceneFolderRule, LinkedIncludesAndSpectrumFilesAreRefused) {
  fs::create_symlink(outside() / "secret.xml", scene() / "part.xml");
  EXPECT_ERROR_HAS(build_error("<include filename=\"part.xml\"/>"),
                   "scene.xml:2: include 'part.xml': 'part.xml' resolves to");
  fs::create_symlink(outside() / "secret.spd", scene() / "white.spd");
  EXPECT_ERROR_HAS(build_error("<shape type=\"sphere\"><bsdf type=\"diffuse\">"
                               "<spectrum name=\"reflectance\" filename=\"white.spd\"/></bsdf></shape>"),
                   "'white.spd' resolves to");
}

// Mitsuba's own test scenes name meshes by `../../ply/x.ply` from a scene two folders down. The
// allowed folder, not the spelling, decides: `..` is fine while the file stays inside it.
TEST_F(SceneFolderRule, DotDotIsJudgedByWhereTheFileLands) {
  const std::string climb = obj_shape("../outside/secret.obj");
  // The scene folder alone is the allowed folder: refused, naming where the file lies.
  EXPECT_ERROR_HAS(build_error(climb),
                   "scene.xml:2: parameter 'filename' of shape 'obj': '../outside/secret.obj' "
                   "leads to '" + scene::resolved((outside() / "secret.obj").string()) +
                       "', which lies outside the allowed folder '" +
                       scene::resolved(scene().string()) + "'");
  EXPECT_ERROR_HAS(build_error(climb, scene().string()), "lies outside the allowed folder");
  // Refused before the file system is asked: a file that does not exist there gets the same
  // answer, so a scene on a server cannot probe which files exist outside its folder.
  EXPECT_ERROR_HAS(build_error(obj_shape("../outside/no_such.obj"), scene().string()),
                   "'../outside/no_such.obj' leads to '");
  // A sandbox holding both folders (`spectra render --root`) allows it.
  EXPECT_EQ(build_error(climb, base_.path().string()), "");
  // Climbing out and back in is inside.
  EXPECT_EQ(build_error(obj_shape("../scene/inside.obj")), "");
  // `..` cannot step past the sandbox's top either.
  EXPECT_ERROR_HAS(build_error(obj_shape("../../" + base_.path().filename().string() +
                                         "/outside/secret.obj"),
                               scene().string()),
                   "lies outside the allowed folder");
}

// A node that no loader made has no allowed folder to check against later, so `..` is refused
// at once.
TEST(ResolveRelativeFile, WithoutAnAllowedFolderDotDotIsRefused) {
  test::TempFolder base("resolve_relative");
  write(base.path() / "a.obj", kTriangleObj);
  const std::string dir = (base.path() / "sub").string();
  fs::create_directories(dir);
  const SourceLocation loc{"x.xml", 3};
  EXPECT_ERROR_HAS(error_of([&] { scene::resolve_relative_file("../a.obj", {dir}, loc, "p", ""); }),
                   "x.xml:3: p: '../a.obj' leaves the scene folder");
  EXPECT_EQ(scene::resolve_relative_file("../a.obj", {dir}, loc, "p", base.path().string()),
            (base.path() / "a.obj").lexically_normal().string());
}

TEST_F(SceneFolderRule, LinksThatStayInsideStillLoad) {
  fs::create_symlink(scene() / "inside.obj", scene() / "alias.obj");
  EXPECT_EQ(build_error(obj_shape("alias.obj")), "");
  // The scene folder itself may be reached through a link: the rule compares resolved paths.
  fs::create_directory_symlink(scene(), base_.path() / "scene_link");
  const std::string file = scene_file(obj_shape("alias.obj"));
  const std::string through_link = (base_.path() / "scene_link" / "scene.xml").string();
  EXPECT_EQ(error_of([&] { build_scene(load_scene_description(through_link)); }), "");
  EXPECT_EQ(error_of([&] {
              build_scene(load_scene_description(through_link, {}, (base_.path() / "scene_link").string()));
            }),
            "");
}

}  // namespace
}  // namespace spectra
