// The `spectra` command line as users meet it: exit code 2 and a message naming the problem
// for bad input, 0 and the promised files for a good render.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "spectra/render/image.h"

namespace {

struct CliRun {
  int exit_code;
  std::string output;  // stdout and stderr
};

// `shell_prefix` goes before the command in the /bin/sh line (limits, traps, exec).
CliRun run(const std::string& args, const std::string& shell_prefix = "") {
  const std::string cmd = shell_prefix + std::string(SPECTRA_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("spectra_cli_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = temp_dir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const std::string kScenes = SPECTRA_SCENES_DIR;

TEST(Cli, RendersCornellBoxWithSummaryAndFiles) {
  const std::string out = temp_dir() + "/cbox.exr";
  const CliRun r = run("render " + kScenes + "/cbox.xml --spp 2 -t 2 -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Msamples/s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 NaN/Inf samples"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(temp_dir() + "/cbox.png"));
  const auto attributes = spectra::read_exr_string_attributes(out);
  ASSERT_TRUE(attributes.count("spectra"));
  EXPECT_NE(attributes.at("spectra").find("\"spp\":2"), std::string::npos) << attributes.at("spectra");
}

TEST(Cli, IntegratorIsChosenWithDefineWhereTheSceneSaysDollarIntegrator) {
  // scenes/glass_sphere_caustic.xml writes <integrator type="$integrator">, default ptracer.
  for (const std::string integrator : {"ptracer", "path"}) {
    const std::string out = temp_dir() + "/caustic_" + integrator + ".exr";
    const CliRun r = run("info " + kScenes + "/glass_sphere_caustic.xml -D integrator=" + integrator);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("integrator: " + integrator + "(max_depth=8"), std::string::npos) << r.output;
    const CliRun render = run("render " + kScenes + "/glass_sphere_caustic.xml -D integrator=" + integrator +
                              " --spp 1 -o " + out);
    ASSERT_EQ(render.exit_code, 0) << render.output;
    EXPECT_NE(render.output.find("0 NaN/Inf samples"), std::string::npos) << render.output;
  }
  const CliRun bad = run("info " + kScenes + "/glass_sphere_caustic.xml -D integrator=bdpt");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("bdpt"), std::string::npos) << bad.output;
}

TEST(Cli, MissingSceneExitsTwoNamingTheFile) {
  const CliRun r = run("render /nonexistent/scene.xml -o /tmp/x.exr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/scene.xml"), std::string::npos) << r.output;
}

TEST(Cli, MalformedXmlExitsTwoWithLine) {
  const std::string scene = write_file("bad.xml", "<scene version=\"3.0.0\">\n<shape type=\"sphere\">\n</scene>\n");
  const CliRun r = run("render " + scene + " -o /tmp/x.exr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad.xml:"), std::string::npos) << r.output;
}

TEST(Cli, UnknownDefineAndBadFlagsExitTwo) {
  EXPECT_EQ(run("render " + kScenes + "/cbox.xml -D nosuch=1 -o /tmp/x.exr").exit_code, 2);
  EXPECT_EQ(run("render " + kScenes + "/cbox.xml --spp -5 -o /tmp/x.exr").exit_code, 2);
  EXPECT_EQ(run("render " + kScenes + "/cbox.xml --spp abc -o /tmp/x.exr").exit_code, 2);
  EXPECT_EQ(run("render " + kScenes + "/cbox.xml").exit_code, 2);  // no -o
  EXPECT_EQ(run("frobnicate").exit_code, 2);
}

TEST(Cli, UnwritableOutputExitsTwo) {
  const CliRun r = run("render " + kScenes + "/cbox.xml --spp 1 -o /nonexistent-dir/x.exr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent-dir/x.exr"), std::string::npos) << r.output;
}

TEST(Cli, NonExrOutputNameExitsTwoAndWritesNothing) {
  const std::string out = temp_dir() + "/named.png";
  const CliRun r = run("render " + kScenes + "/cbox.xml --spp 1 -o " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(".exr"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));  // the preview's name: nothing may overwrite it
}

// A write that fails part-way (here the file size limit, which binds root too) must leave the
// file that was at the output name as it was, and no temporary file behind.
TEST(Cli, FailedWriteKeepsTheExistingOutput) {
  const std::string dir = temp_dir() + "/fsize";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/out.exr") << "precious\n";
  // SIGXFSZ ignored, so the writes fail with EFBIG instead of killing the process.
  const CliRun r = run("render " + kScenes + "/cbox.xml --spp 1 -t 2 -o " + dir + "/out.exr",
                       "trap '' XFSZ; ulimit -f 8; exec ");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  std::ifstream in(dir + "/out.exr");
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "precious") << r.output;
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files += entry.exists();
  EXPECT_EQ(files, 1u) << "a temporary file was left behind";
}

// An output name that is a link to a device is refused before rendering; the device stays.
TEST(Cli, NonRegularOutputExitsTwo) {
  const std::string out = temp_dir() + "/device.exr";
  std::filesystem::remove(out);
  std::filesystem::create_symlink("/dev/null", out);
  const CliRun r = run("render " + kScenes + "/cbox.xml --spp 1 -o " + out);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
  std::filesystem::remove(out);
}

// mitsuba-data's layout: scenes/s.xml adds the sibling folder ../common with <path>, and its
// mesh lies there, outside the scene's own folder.
std::string write_sibling_folder_scene() {
  const std::string root = temp_dir() + "/sibling";
  std::filesystem::create_directories(root + "/scenes");
  std::filesystem::create_directories(root + "/common/meshes");
  std::ofstream(root + "/common/meshes/tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(root + "/scenes/s.xml")
      << "<scene version=\"3.0.0\">\n<path value=\"../common\"/>\n"
         "<sensor type=\"perspective\"><film type=\"hdrfilm\"><integer name=\"width\" value=\"8\"/>"
         "<integer name=\"height\" value=\"8\"/></film></sensor>\n"
         "<shape type=\"obj\"><string name=\"filename\" value=\"meshes/tri.obj\"/></shape>\n</scene>\n";
  return root;
}

TEST(Cli, RootAllowsFilesOutsideTheSceneFolder) {
  const std::string root = write_sibling_folder_scene(), scene = root + "/scenes/s.xml";
  const std::string out = temp_dir() + "/sibling.exr";
  // By default only the scene's folder is allowed, and the refusal says how to allow more.
  for (const std::string& command : {"info " + scene, "render " + scene + " --spp 1 -o " + out}) {
    const CliRun r = run(command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("s.xml:4"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--root"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
  const CliRun info = run("info " + scene + " --root " + root);
  EXPECT_EQ(info.exit_code, 0) << info.output;
  const CliRun render = run("render " + scene + " --root " + root + " --spp 1 -o " + out);
  EXPECT_EQ(render.exit_code, 0) << render.output;
  EXPECT_TRUE(std::filesystem::exists(out));
  // A root that does not hold the scene's files is no way around the rule.
  const CliRun narrow = run("info " + scene + " --root " + root + "/scenes");
  EXPECT_EQ(narrow.exit_code, 2) << narrow.output;
  EXPECT_NE(narrow.output.find("../common"), std::string::npos) << narrow.output;
}

TEST(Cli, MitsubaHelloRendersUnderItsRoot) {
  const std::string root = "/work/shared/thirdparty-scenes";
  if (!std::filesystem::exists(root + "/mi_hello/scenes/hello.xml")) GTEST_SKIP() << "no " << root;
  const std::string out = temp_dir() + "/hello.exr";
  const CliRun r = run("render " + root + "/mi_hello/scenes/hello.xml --root " + root + " --spp 1 -o " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("0 NaN/Inf samples"), std::string::npos) << r.output;
}

// render and info take serve's input limit flags: a 16 x 16 texture (256 texels) is refused
// under --max-image-texels 100, naming the limit, and loads without it.
TEST(Cli, InputLimitFlagsBoundALocalScene) {
  std::filesystem::copy_file(kScenes + "/../tests/data/textures/quadrants_16x16.jpg", temp_dir() + "/q.jpg",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string scene = write_file("limits.xml", R"(<scene version="3.0.0"><sensor type="perspective"/>
<shape type="sphere"><bsdf type="diffuse"><texture name="reflectance" type="bitmap">
<string name="filename" value="q.jpg"/></texture></bsdf></shape></scene>)");
  EXPECT_EQ(run("info " + scene).exit_code, 0);
  for (const std::string& output : std::vector<std::string>{"", " -o " + temp_dir() + "/limits.exr"}) {
    const std::string command = output.empty() ? "info " : "render ";
    const CliRun r = run(command + scene + " --max-image-texels 100" + output);
    EXPECT_EQ(r.exit_code, 2) << command << r.output;
    EXPECT_NE(r.output.find("max_image_texels = 100"), std::string::npos) << r.output;
  }
}

TEST(Cli, InfoListsParametersPluginsAndCounts) {
  const CliRun r = run("info " + kScenes + "/cbox.xml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("spp = 16"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rectangle"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("8 shapes"), std::string::npos) << r.output;
}

TEST(Cli, InfoRejectsUnusedParameter) {
  const std::string scene = write_file("typo.xml", R"(<scene version="3.0.0">
<sensor type="perspective"><float name="fovv" value="30"/></sensor>
</scene>)");
  const CliRun r = run("info " + scene);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("fovv"), std::string::npos) << r.output;
}

}  // namespace

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// `render --sweep`: a sweep on this machine, in one pass where the points differ only in
// material values, with what `submit` writes.
TEST(CliRenderSweep, AOnePointSweepIsTheStandaloneRenderBitForBit) {
  const std::string dir = temp_dir() + "/sweep_one";
  const std::string small = " -D spp=4 -D resolution_x=48 -D resolution_y=36 --seed 3";
  const CliRun swept = run("render " + kScenes + "/soap_bubble.xml --sweep thickness=700" + small + " -o " + dir);
  ASSERT_EQ(swept.exit_code, 0) << swept.output;
  const std::string alone_path = temp_dir() + "/alone_700.exr";
  const CliRun alone = run("render " + kScenes + "/soap_bubble.xml -D thickness=700" + small + " -o " + alone_path);
  ASSERT_EQ(alone.exit_code, 0) << alone.output;
  EXPECT_EQ(spectra::read_exr(dir + "/thickness=700.exr").pixels, spectra::read_exr(alone_path).pixels);
}

TEST(CliRenderSweep, AMaterialSweepRunsInOnePassAndWritesWhatSubmitWrites) {
  const std::string dir = temp_dir() + "/sweep_film";
  const CliRun r = run("render " + kScenes + "/soap_bubble.xml --sweep thickness=0:600:300 -D spp=2 "
                       "-D resolution_x=32 -D resolution_y=24 -o " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 points in one pass"), std::string::npos) << r.output;
  for (const char* f : {"thickness=0.exr", "thickness=300.png", "thickness=600.exr", "contact_sheet.png"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  const std::string manifest = read_text(dir + "/manifest.json");
  EXPECT_NE(manifest.find("\"one_pass\": true"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find("\"file\": \"thickness=300.exr\""), std::string::npos) << manifest;
}

TEST(CliRenderSweep, AGeometrySweepFallsBackAndSaysWhy) {
  const std::string dir = temp_dir() + "/sweep_res";
  const CliRun r = run("render " + kScenes + "/soap_bubble.xml --sweep resolution_x=24,32 -D spp=1 -o " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("point by point: point 1 changes more than BSDF and emitter values"), std::string::npos)
      << r.output;
  const std::string manifest = read_text(dir + "/manifest.json");
  EXPECT_NE(manifest.find("\"one_pass\": false"), std::string::npos) << manifest;
}

TEST(CliRenderSweep, FilmsOverTheMemoryLimitAreRefusedBeforeRendering) {
  const std::string dir = temp_dir() + "/sweep_big";
  // 64 points of 2000 x 1500 pixels: about 8 GiB of films, over a 1 GiB limit.
  const CliRun r = run("render " + kScenes + "/soap_bubble.xml --sweep thickness=0:630:10 -D resolution_x=2000 "
                       "-D resolution_y=1500 --max-film-bytes 1073741824 -o " + dir);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--max-film-bytes"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/thickness=0.exr"));
}

TEST(CliRenderSweep, InfoSaysWhichWayASweepRuns) {
  const CliRun film = run("info " + kScenes + "/soap_bubble.xml --sweep thickness=100,200");
  ASSERT_EQ(film.exit_code, 0) << film.output;
  EXPECT_NE(film.output.find("sweep: 2 points, one pass"), std::string::npos) << film.output;
  const CliRun radius = run("info " + kScenes + "/soap_bubble.xml --sweep resolution_y=24,36");
  ASSERT_EQ(radius.exit_code, 0) << radius.output;
  EXPECT_NE(radius.output.find("sweep: 2 points, point by point: point 1 changes"), std::string::npos)
      << radius.output;
}
