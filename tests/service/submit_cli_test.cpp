// `spectra submit` against `spectra serve`, both run as the built binary as a user runs them:
// a sweep writes one EXR per point, manifest.json (whose sha256 must match coreutils' sha256sum
// of each file) and the contact sheet; bad input exits 2 with the server's message; an
// unreachable server exits 1.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "contact_sheet.h"
#include "grid_mesh.h"
#include "png_rgb8.h"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code;
  std::string output;  // stdout and stderr
};

CliRun run(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A 24x16 view of a mesh quad (from an included file) under a blackbody sky on $temperature.
const char* kScene = R"(<scene version="3.0.0">
  <default name="temperature" value="4000"/>
  <integrator type="path"><integer name="max_depth" value="3"/></integrator>
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <transform name="to_world"><lookat origin="0, 0, 3" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="4"/></sampler>
    <film type="hdrfilm"><integer name="width" value="24"/><integer name="height" value="16"/></film>
  </sensor>
  <include filename="parts/quad.xml"/>
  <emitter type="constant">
    <spectrum type="blackbody" name="radiance">
      <float name="temperature" value="$temperature"/>
      <string name="normalize" value="luminance"/>
    </spectrum>
  </emitter>
</scene>
)";
const char* kQuadXml = R"(<scene version="3.0.0">
  <shape type="obj"><string name="filename" value="meshes/quad.obj"/>
    <bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf>
  </shape>
</scene>
)";
const char* kQuadObj = "v -2 -2 -1\nv 2 -2 -1\nv 2 2 -1\nv -2 2 -1\nf 1 2 3\nf 1 3 4\n";

class SubmitCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("spectra_submit_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "results");
    write_file(dir_ / "scene/box.xml", kScene);
    // The same at 256x256: many tiles, so a cancellation lands between two of them quickly.
    std::string big = kScene;
    for (const std::string from : {"value=\"24\"", "value=\"16\""})
      big.replace(big.find(from), from.size(), "value=\"256\"");
    write_file(dir_ / "scene/big.xml", big);
    write_file(dir_ / "scene/parts/quad.xml", kQuadXml);
    write_file(dir_ / "scene/meshes/quad.obj", kQuadObj);
    server_ = start_server("serve.log", {"--max-spp", "64"}, &address_);
    write_file(dir_ / "token", "s3cret\n");
    write_file(dir_ / "wrong_token", "guess\n");
    token_server_ = start_server("serve_token.log", {"--token-file", (dir_ / "token").string()}, &token_address_);
  }
  // Runs `spectra serve` on a free loopback port; its log is in dir_/log. Sets *address once it
  // logs "(port N)", which it does when it is listening.
  static pid_t start_server(const std::string& log_name, const std::vector<std::string>& extra, std::string* address) {
    const std::string log = (dir_ / log_name).string();
    const std::string results = (dir_ / ("results_" + log_name)).string();
    std::vector<std::string> args = {SPECTRA_CLI, "serve", "--listen", "127.0.0.1:0", "--results", results, "-t", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    const pid_t pid = fork();
    if (pid == 0) {
      std::freopen(log.c_str(), "w", stdout);
      std::freopen(log.c_str(), "a", stderr);
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(SPECTRA_CLI, argv.data());
      _exit(127);
    }
    const std::regex port_re("\\(port ([0-9]+)\\)");
    for (int i = 0; i < 300 && address->empty(); ++i) {
      std::smatch m;
      const std::string text = read_file(log);
      if (std::regex_search(text, m, port_re)) *address = "127.0.0.1:" + m[1].str();
      else std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return pid;
  }
  static void TearDownTestSuite() {
    for (pid_t pid : {server_, token_server_})
      if (pid > 0) {
        kill(pid, SIGTERM);
        int status = 0;
        waitpid(pid, &status, 0);
      }
    fs::remove_all(dir_);
  }
  void SetUp() override { ASSERT_FALSE(address_.empty()) << read_file(dir_ / "serve.log"); }

  static CliRun submit(const std::string& args) {
    return run(std::string(SPECTRA_CLI) + " submit --server " + address_ + " " + args);
  }
  static fs::path dir_;
  static pid_t server_, token_server_;
  static std::string address_, token_address_;
};
fs::path SubmitCli::dir_;
pid_t SubmitCli::server_ = -1;
pid_t SubmitCli::token_server_ = -1;
std::string SubmitCli::address_;
std::string SubmitCli::token_address_;

std::string sha256sum(const fs::path& p) {
  const CliRun r = run("sha256sum '" + p.string() + "'");
  return r.output.substr(0, r.output.find(' '));
}

TEST_F(SubmitCli, SweepWritesEveryPointTheManifestAndTheContactSheet) {
  const fs::path out = dir_ / "out_list";
  const CliRun r = submit((dir_ / "scene/box.xml").string() + " --sweep temperature=3000,6000 --spp 4 -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2/2 points written"), std::string::npos) << r.output;
  // The scene's two referenced files went up with it.
  EXPECT_NE(r.output.find("uploaded the scene and 2 files"), std::string::npos) << r.output;

  const nlohmann::json m = nlohmann::json::parse(read_file(out / "manifest.json"));
  EXPECT_EQ(m["spp"], 4);
  EXPECT_EQ(m["contact_sheet"], "contact_sheet.png");
  ASSERT_EQ(m["points"].size(), 2u);
  const char* expected_names[] = {"temperature=3000.exr", "temperature=6000.exr"};
  const char* expected_values[] = {"3000", "6000"};
  std::set<std::string> hashes;
  for (int i = 0; i < 2; ++i) {
    const auto& p = m["points"][size_t(i)];
    EXPECT_EQ(p["file"], expected_names[i]);
    EXPECT_EQ(p["parameters"]["temperature"], expected_values[i]);
    const fs::path file = out / p["file"].get<std::string>();
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_EQ(p["size"].get<uint64_t>(), fs::file_size(file));
    EXPECT_EQ(p["sha256"].get<std::string>(), sha256sum(file)) << file;
    EXPECT_GT(p["seconds"].get<double>(), 0);
    // OpenEXR's magic number 20000630, little endian.
    EXPECT_EQ(read_file(file).substr(0, 4), std::string("\x76\x2f\x31\x01", 4)) << file;
    hashes.insert(p["sha256"].get<std::string>());
    EXPECT_FALSE(fs::exists(file.string() + ".part"));
  }
  EXPECT_EQ(hashes.size(), 2u) << "two temperatures rendered the same image";
  const spectra::cli::Rgb8Image sheet =
      spectra::cli::decode_png_rgb8(read_file(out / "contact_sheet.png"), "contact sheet");
  const spectra::cli::ContactSheetLayout layout = spectra::cli::contact_sheet_layout(2, 24, 16);
  EXPECT_EQ(sheet.width, layout.width());
  EXPECT_EQ(sheet.height, layout.height());
}

TEST_F(SubmitCli, RangeSweepNamesFilesAfterEachValue) {
  const fs::path out = dir_ / "out_range";
  const CliRun r = submit((dir_ / "scene/box.xml").string() + " --sweep temperature=3000:5000:1000 --spp 1 -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"temperature=3000.exr", "temperature=4000.exr", "temperature=5000.exr"})
    EXPECT_TRUE(fs::exists(out / f)) << f << "\n" << r.output;
}

// The client finds the files of each point under the value the server substitutes: a range's
// 0.1*3 is "0.3" on both sides, so the mesh named after it goes up with the scene.
TEST_F(SubmitCli, RangeValuesNameTheSameFilesOnTheClientAndTheServer) {
  std::string scene = kScene;
  scene.replace(scene.find("<include filename=\"parts/quad.xml\"/>"), 36,
                "<default name=\"t\" value=\"0\"/>\n  <shape type=\"obj\">"
                "<string name=\"filename\" value=\"meshes/quad_$t.obj\"/></shape>");
  write_file(dir_ / "ranged/scene.xml", scene);
  for (const char* t : {"0", "0.1", "0.2", "0.3"})
    write_file(dir_ / "ranged/meshes" / (std::string("quad_") + t + ".obj"), kQuadObj);
  const fs::path out = dir_ / "out_ranged";
  const CliRun r = submit((dir_ / "ranged/scene.xml").string() + " --sweep t=0:0.3:0.1 --spp 1 -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("uploaded the scene and 4 files"), std::string::npos) << r.output;
  const nlohmann::json m = nlohmann::json::parse(read_file(out / "manifest.json"));
  ASSERT_EQ(m["points"].size(), 4u);
  EXPECT_EQ(m["points"][3]["parameters"]["t"], "0.3");
  EXPECT_TRUE(fs::exists(out / "t=0.3.exr")) << r.output;
}

// A label is client text: a newline in it must not start a line of the server's log that looks
// like one of the server's own.
TEST_F(SubmitCli, ALabelCannotForgeALogLine) {
  const fs::path out = dir_ / "out_label";
  const std::string forged = "job-000000000000 done: SUCCEEDED, 1/1 points";
  const CliRun r = submit((dir_ / "scene/box.xml").string() + " --spp 1 --label 'nice\n" + forged + "\x1b[2K' -o " +
                          out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string log = read_file(dir_ / "serve.log");
  std::istringstream lines(log);
  bool seen = false;
  for (std::string line; std::getline(lines, line);) {
    EXPECT_NE(line.rfind(forged, 0), 0u) << "forged log line:\n" << log;
    EXPECT_EQ(line.find('\x1b'), std::string::npos) << "a terminal escape reached the log";
    if (line.find("[nice\\n" + forged + "\\x1b[2K]") != std::string::npos) seen = true;
  }
  EXPECT_TRUE(seen) << "the label is not in the log, escaped:\n" << log;
}

TEST_F(SubmitCli, BadSceneExitsTwoWithTheServersMessage) {
  write_file(dir_ / "bad/bad.xml", "<scene version=\"3.0.0\">\n\n  <shape type=\"nosuch\"/>\n</scene>\n");
  const CliRun r = submit((dir_ / "bad/bad.xml").string() + " -o " + (dir_ / "out_bad").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.xml:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nosuch"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out_bad/manifest.json"));
}

TEST_F(SubmitCli, MissingMeshExitsTwoNamingIt) {
  write_file(dir_ / "nomesh/scene.xml",
             "<scene version=\"3.0.0\">\n  <shape type=\"obj\">\n"
             "    <string name=\"filename\" value=\"meshes/missing.obj\"/>\n  </shape>\n</scene>\n");
  const CliRun r = submit((dir_ / "nomesh/scene.xml").string() + " -o " + (dir_ / "out_nomesh").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("missing.obj"), std::string::npos) << r.output;
}

TEST_F(SubmitCli, RootUploadsASiblingFolderTheScenePathNames) {
  // mitsuba-data's hello.xml layout: scenes/s.xml reads meshes from ../common (<path>).
  std::string scene = kScene;
  scene.replace(scene.find("<include filename=\"parts/quad.xml\"/>"), 36,
                "<path value=\"../common\"/><include filename=\"parts/quad.xml\"/>");
  write_file(dir_ / "rooted/scenes/s.xml", scene);
  write_file(dir_ / "rooted/common/parts/quad.xml", kQuadXml);
  write_file(dir_ / "rooted/common/meshes/quad.obj", kQuadObj);
  const std::string s = (dir_ / "rooted/scenes/s.xml").string();
  const CliRun outside = submit(s + " --spp 1 -o " + (dir_ / "out_rooted_no").string());
  EXPECT_EQ(outside.exit_code, 2) << outside.output;
  EXPECT_NE(outside.output.find("--root"), std::string::npos) << outside.output;
  const CliRun r = submit(s + " --root " + (dir_ / "rooted").string() + " --spp 1 -o " + (dir_ / "out_rooted").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out_rooted/manifest.json")) << r.output;
}

TEST_F(SubmitCli, UnknownSweepParameterExitsTwoNamingIt) {
  const CliRun r = submit((dir_ / "scene/box.xml").string() + " --sweep thicknes=500 -o " + (dir_ / "out_unknown").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown parameter 'thicknes'"), std::string::npos) << r.output;
}

TEST_F(SubmitCli, OverAServerLimitExitsTwoNamingTheLimit) {
  const CliRun r = submit((dir_ / "scene/box.xml").string() + " --spp 1000 -o " + (dir_ / "out_limit").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--max-spp"), std::string::npos) << r.output;
}

// Far over the server's size limit gRPC refuses the message before the server sees it; the
// client still names the flag.
TEST_F(SubmitCli, FarOverTheRequestSizeLimitNamesTheFlag) {
  std::string address;
  const pid_t server = start_server("serve_small.log", {"--max-request-bytes", "1024"}, &address);
  ASSERT_FALSE(address.empty()) << read_file(dir_ / "serve_small.log");
  // 66 MiB of comment: over 1 KiB + 64 MiB.
  write_file(dir_ / "huge/box.xml", std::string(kScene) + "<!-- " + std::string(66 << 20, 'x') + " -->\n");
  write_file(dir_ / "huge/parts/quad.xml", kQuadXml);
  write_file(dir_ / "huge/meshes/quad.obj", kQuadObj);
  const CliRun r = run(std::string(SPECTRA_CLI) + " submit --server " + address + " " +
                       (dir_ / "huge/box.xml").string() + " --spp 1 -o " + (dir_ / "out_huge").string());
  kill(server, SIGTERM);
  int status = 0;
  waitpid(server, &status, 0);
  fs::remove_all(dir_ / "huge");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--max-request-bytes"), std::string::npos) << r.output;
}

// SIGTERM while a submission's scene is being built (here during validation, as it would be
// for a point) stops the server promptly: it does not wait for a build the core cannot stop.
TEST_F(SubmitCli, SigtermDuringASceneBuildExitsPromptly) {
  std::string address;
  const std::string results = (dir_ / "results_serve_heavy.log").string();
  const pid_t server = start_server("serve_heavy.log", {}, &address);
  ASSERT_FALSE(address.empty()) << read_file(dir_ / "serve_heavy.log");
  write_file(dir_ / "heavy/heavy.xml", spectra::service::test::kGridSceneXml);
  write_file(dir_ / "heavy/grid.obj", spectra::service::test::grid_obj(600));
  const std::string submit_cmd = std::string(SPECTRA_CLI) + " submit --server " + address + " " +
                                 (dir_ / "heavy/heavy.xml").string() + " -o " + (dir_ / "out_heavy").string();
  std::thread client([&] { run(submit_cmd); });
  // The upload has arrived once the job's folder holds the mesh: validation is building it.
  bool building = false;
  for (int i = 0; i < 600 && !building; ++i) {
    std::error_code ec;
    for (const auto& job : fs::directory_iterator(results, ec))
      if (fs::exists(job.path() / "upload/grid.obj")) building = true;
    if (!building) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the load and build
  const auto t0 = std::chrono::steady_clock::now();
  kill(server, SIGTERM);
  int status = 0;
  waitpid(server, &status, 0);
  const double exit_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  client.join();
  const std::string log = read_file(dir_ / "serve_heavy.log");
  fs::remove_all(dir_ / "heavy");
  ASSERT_TRUE(building) << log;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << log;
  EXPECT_NE(log.find("spectra serve: stopped"), std::string::npos) << log;
  // A 720k-triangle build takes several seconds here; the server waits at most about one.
  EXPECT_LT(exit_s, 2.5) << log;
}

TEST_F(SubmitCli, UsageErrorsExitTwo) {
  EXPECT_EQ(submit((dir_ / "scene/box.xml").string()).exit_code, 2);  // no -o
  const CliRun r = submit((dir_ / "scene/box.xml").string() + " --sweep temperature -o " + (dir_ / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--sweep"), std::string::npos) << r.output;
}

TEST_F(SubmitCli, BearerTokenIsSentAndAMissingOrWrongOneExitsTwo) {
  ASSERT_FALSE(token_address_.empty()) << read_file(dir_ / "serve_token.log");
  const std::string base = std::string(SPECTRA_CLI) + " submit --server " + token_address_ + " " +
                           (dir_ / "scene/box.xml").string() + " --spp 1 -o " + (dir_ / "out_token").string();
  const CliRun none = run(base);
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("authorization"), std::string::npos) << none.output;
  EXPECT_NE(none.output.find("--token-file"), std::string::npos) << none.output;
  const CliRun wrong = run(base + " --token-file " + (dir_ / "wrong_token").string());
  EXPECT_EQ(wrong.exit_code, 2) << wrong.output;
  EXPECT_NE(wrong.output.find("token"), std::string::npos) << wrong.output;
  const CliRun right = run(base + " --token-file " + (dir_ / "token").string());
  EXPECT_EQ(right.exit_code, 0) << right.output;
  EXPECT_TRUE(fs::exists(dir_ / "out_token/point.exr")) << right.output;
}

TEST_F(SubmitCli, ExpiredTimeoutCancelsTheJobAndExitsOne) {
  ASSERT_FALSE(token_address_.empty());
  // 256x256 px at 2000 spp takes minutes: far beyond the 1 s --timeout.
  const CliRun r = run(std::string(SPECTRA_CLI) + " submit --server " + token_address_ + " " +
                       (dir_ / "scene/big.xml").string() + " --spp 2000 --timeout 1 --token-file " +
                       (dir_ / "token").string() + " -o " + (dir_ / "out_timeout").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("not done within --timeout 1 s; cancelled it"), std::string::npos) << r.output;
  const std::regex job_re("job (job-[0-9a-f]+),");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, job_re)) << r.output;
  const std::string job = m[1].str();
  // The server logs the job's end as CANCELLED (within a tile wave).
  bool cancelled = false;
  for (int i = 0; i < 600 && !cancelled; ++i) {
    const std::string log = read_file(dir_ / "serve_token.log");
    cancelled = log.find(job) != std::string::npos &&
                std::regex_search(log, std::regex(job + " .*done: CANCELLED"));
    if (!cancelled) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_TRUE(cancelled) << read_file(dir_ / "serve_token.log");
}

TEST_F(SubmitCli, UnreachableServerExitsOneWithAClearMessage) {
  // Port 1 (tcpmux) has no listener on a build machine; connecting is refused at once.
  const CliRun r = run(std::string(SPECTRA_CLI) + " submit --server 127.0.0.1:1 " + (dir_ / "scene/box.xml").string() +
                    " -o " + (dir_ / "out_unreachable").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot reach the server at 127.0.0.1:1"), std::string::npos) << r.output;
}

}  // namespace
