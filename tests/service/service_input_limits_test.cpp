// The `spectra serve` budgets of one request's scene (input_limit_flags.h, ServiceLimits): the
// expanded XML, includes, file, mesh and image sizes, the job's memory from declared sizes, and
// the time validation takes. Each refusal is RESOURCE_EXHAUSTED naming its flag, and comes
// before the memory is taken.
#include "hostile_requests.h"
#include "service_fixture.h"

namespace spectra::service::test {
namespace {

struct Refusal {
  grpc::StatusCode code = grpc::StatusCode::OK;
  std::string message;
};

Refusal submit(const TestServer& server, const v1::SubmitSweepRequest& r) {
  auto ctx = context_with_deadline();
  v1::SubmitSweepResponse response;
  const grpc::Status s = server.client()->SubmitSweep(ctx.get(), r, &response);
  return {s.error_code(), s.error_message()};
}

#define EXPECT_REFUSED(refusal, status_code, ...)                                                  \
  do {                                                                                             \
    const Refusal r_ = (refusal);                                                                  \
    EXPECT_EQ(r_.code, grpc::StatusCode::status_code) << r_.message;                               \
    for (const char* part : {__VA_ARGS__})                                                         \
      EXPECT_NE(r_.message.find(part), std::string::npos) << "'" << part << "' not in: " << r_.message; \
  } while (0)

ServerOptions with_input(const std::function<void(ServiceLimits&)>& set) {
  ServerOptions o;
  set(o.jobs.limits);
  return o;
}

// A binary PLY of `vertex_count` vertices at the origin and one triangle: 12 bytes a vertex.
std::string zero_ply(uint32_t vertex_count) {
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertex_count) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
                    "property list uchar int vertex_indices\nend_header\n";
  ply += std::string(size_t(vertex_count) * 12, '\0');
  ply += std::string("\x03\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00", 13);
  return ply;
}

TEST(ServiceInputLimits, TheFindingsInputsAreRefusedNamingTheirFlag) {
  TempDir dir;
  // The default limits, with a job memory budget below the bomb's 192 MiB.
  TestServer server(dir.path, with_input([](ServiceLimits& l) { l.input.max_scene_bytes = 64 << 20; }));
  for (const HostileRequest& h : hostile_requests()) {
    SCOPED_TRACE(h.finding);
    const auto start = std::chrono::steady_clock::now();
    const Refusal r = submit(server, h.request);
    EXPECT_EQ(r.code, h.expected) << r.message;
    EXPECT_NE(r.message.find(h.names), std::string::npos) << r.message;
    // Refused from what the input declares: none of them costs seconds any more.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  }
}

TEST(ServiceInputLimits, EachInputLimitIsAFlag) {
  TempDir dir;
  TestServer server(dir.path, with_input([](ServiceLimits& l) {
    l.input.max_included_files = 13;
    l.input.max_xml_bytes = 64 << 10;
    l.input.max_file_bytes = 100 << 10;
    l.input.max_mesh_bytes = 1 << 20;
    l.input.max_image_texels = 1 << 20;
    l.input.max_ply_elements = 16;
  }));
  // 2 + 4 + 8 = 14 expansions.
  EXPECT_REFUSED(submit(server, include_diamond_request(3)), RESOURCE_EXHAUSTED, "--max-included-files = 13");
  EXPECT_REFUSED(submit(server, many_substitutions_request(4000)), RESOURCE_EXHAUSTED, "--max-xml-bytes = 65536");
  v1::SubmitSweepRequest big_file = ply_header_request(2);
  big_file.mutable_assets(0)->set_data(zero_ply(10000));  // 120 KB
  EXPECT_REFUSED(submit(server, big_file), RESOURCE_EXHAUSTED, "h.ply", "--max-file-bytes = 102400");
  big_file.mutable_assets(0)->set_data(ply_header_request(17).assets(0).data());
  EXPECT_REFUSED(submit(server, big_file), RESOURCE_EXHAUSTED, "--max-ply-elements = 16");
  EXPECT_REFUSED(submit(server, zlib_bomb_request(50000)), RESOURCE_EXHAUSTED, "bomb.serialized",
                 "--max-mesh-bytes = 1048576");
  EXPECT_REFUSED(submit(server, huge_png_request(1025)), RESOURCE_EXHAUSTED, "huge.png",
                 "--max-image-texels = 1048576");
  // Within the limits, the same kinds of file load.
  big_file.mutable_assets(0)->set_data(zero_ply(100));
  EXPECT_EQ(submit(server, big_file).code, grpc::StatusCode::OK) << submit(server, big_file).message;
}

TEST(ServiceInputLimits, TheJobMemoryBudgetSumsMeshesImagesAndFilm) {
  TempDir dir;
  TestServer server(dir.path, with_input([](ServiceLimits& l) { l.input.max_scene_bytes = 2 << 20; }));
  // Two meshes of 1.2 MB each: each within --max-mesh-bytes, together over the 2 MiB budget.
  v1::SubmitSweepRequest two;
  two.set_scene_name("scene.xml");
  two.set_scene_xml(hostile_scene("<shape type=\"ply\"><string name=\"filename\" value=\"a.ply\"/></shape>\n"
                                  "<shape type=\"ply\"><string name=\"filename\" value=\"b.ply\"/></shape>"));
  add_asset(two, "a.ply", zero_ply(100000));
  add_asset(two, "b.ply", zero_ply(100000));
  EXPECT_REFUSED(submit(server, two), RESOURCE_EXHAUSTED, "scene.xml:", "--max-job-memory-bytes = 2097152");
  two.mutable_assets(1)->set_data(zero_ply(10));
  EXPECT_EQ(submit(server, two).code, grpc::StatusCode::OK);

  // A film of 256² pixels takes 256² · 44 bytes = 2.9 MB.
  v1::SubmitSweepRequest film = temperature_request({"3000"});
  film.mutable_settings()->mutable_resolution()->set_width(256);
  film.mutable_settings()->mutable_resolution()->set_height(256);
  EXPECT_REFUSED(submit(server, film), RESOURCE_EXHAUSTED, "film's pixel buffers", "--max-job-memory-bytes");

  // An image within --max-image-texels but not within the budget, refused from its header.
  EXPECT_REFUSED(submit(server, huge_png_request(512)), RESOURCE_EXHAUSTED, "huge.png", "512 × 512",
                 "--max-job-memory-bytes");
}

TEST(ServiceInputLimits, ValidationTimeIsBounded) {
  TempDir dir;
  TestServer server(dir.path, with_input([](ServiceLimits& l) { l.max_parse_seconds = 1e-9; }));
  EXPECT_REFUSED(submit(server, temperature_request({"3000", "4000"})), RESOURCE_EXHAUSTED, "--max-parse-seconds");
  TempDir dir2;
  TestServer relaxed(dir2.path);
  EXPECT_EQ(submit(relaxed, temperature_request({"3000", "4000"})).code, grpc::StatusCode::OK);
}

}  // namespace
}  // namespace spectra::service::test
