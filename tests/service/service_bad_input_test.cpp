// Every kind of bad input the service refuses: the status code, and a message that names the
// problem (file:line of the scene as the client named it, the parameter, the limit's flag).
#include "service_fixture.h"
#include "spectra/render/scene_builder.h"

namespace spectra::service::test {
namespace {

struct Refusal {
  grpc::StatusCode code = grpc::StatusCode::OK;
  std::string message;
};

class ServiceBadInput : public ::testing::Test {
 protected:
  static ServerOptions small_limits() {
    ServerOptions o;
    o.jobs.limits.max_resolution = 100;
    o.jobs.limits.max_spp = 256;
    o.jobs.limits.max_points = 10;
    o.jobs.limits.max_request_bytes = 256 << 10;
    o.jobs.limits.max_queued_jobs = 2;
    return o;
  }
  ServiceBadInput() : server_(dir_.path, small_limits()), stub_(server_.client()) {}

  Refusal submit(const v1::SubmitSweepRequest& r) {
    auto ctx = context_with_deadline();
    v1::SubmitSweepResponse response;
    const grpc::Status s = stub_->SubmitSweep(ctx.get(), r, &response);
    return {s.error_code(), s.error_message()};
  }
  static v1::SubmitSweepRequest inline_scene(const std::string& xml) {
    v1::SubmitSweepRequest r;
    r.set_scene_xml(xml);
    r.set_scene_name("bad.xml");
    return r;
  }
  static std::string scene_with(const std::string& body) {
    return "<scene version=\"3.0.0\">\n<sensor type=\"perspective\"><film type=\"hdrfilm\">"
           "<integer name=\"width\" value=\"16\"/><integer name=\"height\" value=\"16\"/></film></sensor>\n" +
           body + "\n</scene>\n";
  }

  TempDir dir_;
  TestServer server_;
  std::unique_ptr<v1::RenderService::Stub> stub_;
};

#define EXPECT_REFUSED(refusal, status_code, ...)                                           \
  do {                                                                                      \
    const Refusal r_ = (refusal);                                                           \
    EXPECT_EQ(r_.code, grpc::StatusCode::status_code) << r_.message;                        \
    for (const char* part : {__VA_ARGS__})                                                  \
      EXPECT_NE(r_.message.find(part), std::string::npos) << "'" << part << "' not in: " << r_.message; \
    EXPECT_EQ(r_.message.find("/upload/"), std::string::npos) << "server path leaked: " << r_.message; \
  } while (0)

TEST_F(ServiceBadInput, MalformedXmlNamesFileAndLine) {
  EXPECT_REFUSED(submit(inline_scene("<scene version=\"3.0.0\">\n<shape type=\"sphere\">\n</scene>\n")),
                 INVALID_ARGUMENT, "bad.xml:");
  EXPECT_REFUSED(submit(inline_scene("")), INVALID_ARGUMENT, "scene_xml");
}

TEST_F(ServiceBadInput, UnknownPluginNamesItsTypeAndLine) {
  EXPECT_REFUSED(submit(inline_scene(scene_with("<shape type=\"sphere\"><bsdf type=\"velvetine\"/></shape>"))),
                 INVALID_ARGUMENT, "bad.xml:3", "velvetine");
}

TEST_F(ServiceBadInput, MissingAssetNamesTheFile) {
  v1::SubmitSweepRequest r = temperature_request({"3000"});
  r.clear_assets();
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "temperature_box.xml:", "meshes/cube.obj");
  // A scene that reaches out of its upload folder is refused the same way.
  EXPECT_REFUSED(submit(inline_scene(scene_with("<shape type=\"obj\"><string name=\"filename\" value=\"../../manifest.json\"/></shape>"))),
                 INVALID_ARGUMENT, "bad.xml:3", "filename");
}

TEST_F(ServiceBadInput, UnknownSweepParameterIsNamed) {
  v1::SubmitSweepRequest r = temperature_request({});
  v1::SweepAxis* axis = r.mutable_sweep()->add_axes();
  axis->set_parameter("temprature");
  axis->mutable_list()->add_values("3000");
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "temprature");
}

TEST_F(ServiceBadInput, AbsoluteOrClimbingAssetPaths) {
  v1::SubmitSweepRequest r = temperature_request({"3000"});
  r.mutable_assets(0)->set_name("/etc/cube.obj");
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "/etc/cube.obj", "absolute");
  r.mutable_assets(0)->set_name("meshes/../../cube.obj");
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "meshes/../../cube.obj", "..");
  r.mutable_assets(0)->set_name("meshes/cube.obj");
  r.set_scene_name("../scene.xml");
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "scene_name", "..");
}

TEST_F(ServiceBadInput, EmptySweeps) {
  v1::SubmitSweepRequest r = temperature_request({});
  v1::SweepAxis* axis = r.mutable_sweep()->add_axes();
  axis->set_parameter("temperature");
  axis->mutable_list();  // a list without values
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "temperature", "empty sweep");
  axis->mutable_range()->set_start(3000);
  axis->mutable_range()->set_stop(2000);
  axis->mutable_range()->set_step(100);  // leads away from stop
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "temperature", "empty sweep");
  axis->mutable_range()->set_step(0);
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "temperature", "empty sweep");
  axis->clear_values();
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "temperature", "empty sweep");
}

TEST_F(ServiceBadInput, NotANumber) {
  EXPECT_REFUSED(submit(temperature_request({"3000", "nan"})), INVALID_ARGUMENT, "temperature", "nan", "finite");
  v1::SubmitSweepRequest r = temperature_request({});
  v1::SweepAxis* axis = r.mutable_sweep()->add_axes();
  axis->set_parameter("temperature");
  axis->mutable_range()->set_start(std::nan(""));
  axis->mutable_range()->set_stop(4000);
  axis->mutable_range()->set_step(100);
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "temperature", "finite");
  // A value that is no number at all reaches the scene, which names the parameter and line.
  EXPECT_REFUSED(submit(temperature_request({"hot"})), INVALID_ARGUMENT, "temperature_box.xml:", "temperature");
}

TEST_F(ServiceBadInput, NegativeTemperatureNamesTheParameterAndLine) {
  // Point 1 of 2 is bad: the whole sweep is checked before anything is queued.
  EXPECT_REFUSED(submit(temperature_request({"3000", "-200"})), INVALID_ARGUMENT, "temperature_box.xml:",
                 "temperature", "sweep point 1");
  auto ctx = context_with_deadline();
  v1::ListJobsResponse list;
  ASSERT_TRUE(stub_->ListJobs(ctx.get(), {}, &list).ok());
  EXPECT_EQ(list.jobs_size(), 0);
}

TEST_F(ServiceBadInput, NegativeThicknessNamesTheParameterAndLine) {
  if (supported_plugins("bsdf").find("thinfilm") == std::string::npos)
    GTEST_SKIP() << "no thinfilm bsdf in this build (supported: " << supported_plugins("bsdf") << ")";
  const std::string xml = scene_with(
      "<default name=\"thickness\" value=\"300\"/>\n"
      "<shape type=\"sphere\"><bsdf type=\"thinfilm\"><boolean name=\"thin_walled\" value=\"true\"/>"
      "<float name=\"thickness\" value=\"$thickness\"/></bsdf></shape>");
  v1::SubmitSweepRequest r = inline_scene(xml);
  v1::SweepAxis* axis = r.mutable_sweep()->add_axes();
  axis->set_parameter("thickness");
  axis->mutable_list()->add_values("300");  // the scene is otherwise right: this one is taken
  auto ctx = context_with_deadline();
  v1::SubmitSweepResponse response;
  const grpc::Status ok = stub_->SubmitSweep(ctx.get(), r, &response);
  ASSERT_TRUE(ok.ok()) << ok.error_message();
  axis->mutable_list()->set_values(0, "-50");
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "bad.xml:", "thickness");
}

TEST_F(ServiceBadInput, LimitsAreResourceExhaustedNamingTheFlag) {
  v1::SubmitSweepRequest r = temperature_request({"3000"});
  r.mutable_settings()->mutable_resolution()->set_width(101);
  r.mutable_settings()->mutable_resolution()->set_height(10);
  EXPECT_REFUSED(submit(r), RESOURCE_EXHAUSTED, "--max-resolution", "101");
  r.mutable_settings()->mutable_resolution()->set_width(0);
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "resolution");
  r.mutable_settings()->clear_resolution();
  r.mutable_settings()->set_spp(257);
  EXPECT_REFUSED(submit(r), RESOURCE_EXHAUSTED, "--max-spp", "257");
  r.mutable_settings()->set_spp(0);
  // The scene's own sample count counts when the request does not set one.
  v1::SubmitSweepRequest scene_spp = temperature_request({"3000"});
  v1::SweepAxis* spp_axis = scene_spp.mutable_sweep()->add_axes();
  spp_axis->set_parameter("spp");
  spp_axis->mutable_list()->add_values("1000");
  EXPECT_REFUSED(submit(scene_spp), RESOURCE_EXHAUSTED, "--max-spp", "1000");

  // An integrator that sets its own work: sppm's explicit iterations count against --max-spp
  // (and its photons per iteration, in photon paths per pixel), whatever spp says.
  const auto sppm_scene = [&](const std::string& params) {
    return inline_scene(scene_with(R"(<integrator type="sppm">)" + params + R"(</integrator>
        <emitter type="point"><point name="position" value="0, 1, 0"/></emitter>)"));
  };
  EXPECT_REFUSED(submit(sppm_scene(R"(<integer name="iterations" value="1000"/>)")), RESOURCE_EXHAUSTED, "--max-spp",
                 "1000");
  EXPECT_REFUSED(submit(sppm_scene(R"(<integer name="iterations" value="2"/>
        <integer name="photons_per_iteration" value="100000000"/>)")),
                 RESOURCE_EXHAUSTED, "--max-spp", "sppm");

  std::vector<std::string> eleven;
  for (int i = 0; i < 11; ++i) eleven.push_back(std::to_string(3000 + 100 * i));
  EXPECT_REFUSED(submit(temperature_request(eleven)), RESOURCE_EXHAUSTED, "--max-points");
  v1::SubmitSweepRequest huge = temperature_request({});
  v1::SweepAxis* axis = huge.mutable_sweep()->add_axes();
  axis->set_parameter("temperature");
  axis->mutable_range()->set_start(1000);
  axis->mutable_range()->set_stop(1e12);
  axis->mutable_range()->set_step(1);
  EXPECT_REFUSED(submit(huge), RESOURCE_EXHAUSTED, "--max-points");
  // A 4x4 grid is 16 points.
  v1::SubmitSweepRequest grid = temperature_request({"3000", "3500", "4000", "4500"});
  v1::SweepAxis* radius = grid.mutable_sweep()->add_axes();
  radius->set_parameter("radius");
  for (const char* v : {"0.2", "0.3", "0.4", "0.5"}) radius->mutable_list()->add_values(v);
  EXPECT_REFUSED(submit(grid), RESOURCE_EXHAUSTED, "--max-points", "grid");

  v1::SubmitSweepRequest big = temperature_request({"3000"});
  v1::Asset* padding = big.add_assets();
  padding->set_name("textures/padding.bin");
  padding->set_data(std::string(300 << 10, 'x'));
  EXPECT_REFUSED(submit(big), RESOURCE_EXHAUSTED, "--max-request-bytes");
}

TEST_F(ServiceBadInput, FilmOverTheResolutionLimit) {
  // No override: the scene's own 16x16 film is within the limit, 200x16 is not.
  std::string xml = scene_with("<shape type=\"sphere\"/>");
  xml.replace(xml.find("value=\"16\""), 10, "value=\"200\"");
  EXPECT_REFUSED(submit(inline_scene(xml)), RESOURCE_EXHAUSTED, "--max-resolution", "200");
}

TEST_F(ServiceBadInput, QueueLimit) {
  // Two slow jobs fill the queue (limit 2); the third is refused, naming the limit.
  v1::SubmitSweepRequest slow = temperature_request({"3000", "3100", "3200", "3300", "3400", "3500", "3600", "3700"});
  // Small tiles of work (16x16 pixels at 64 spp), so that cancelling is quick even on a busy machine.
  slow.mutable_settings()->set_spp(64);
  slow.mutable_settings()->mutable_resolution()->set_width(100);
  slow.mutable_settings()->mutable_resolution()->set_height(100);
  const std::string a = submit_ok(*stub_, slow), b = submit_ok(*stub_, slow);
  EXPECT_REFUSED(submit(temperature_request({"3000"})), RESOURCE_EXHAUSTED, "--max-queued-jobs", "2");
  for (const std::string& id : {a, b}) {
    auto ctx = context_with_deadline();
    v1::CancelJobRequest c;
    c.set_job_id(id);
    v1::CancelJobResponse response;
    EXPECT_TRUE(stub_->CancelJob(ctx.get(), c, &response).ok());
    EXPECT_EQ(final_state(watch_all(*stub_, id)).state(), v1::CANCELLED);
  }
  // With the queue drained, a job goes through again.
  const std::string c = submit_ok(*stub_, temperature_request({"3000"}));
  EXPECT_EQ(final_state(watch_all(*stub_, c)).state(), v1::SUCCEEDED);
}

TEST_F(ServiceBadInput, MessagesNameNoServerFolder) {
  v1::SubmitSweepRequest r = temperature_request({"3000"});
  r.clear_assets();
  const Refusal refusal = submit(r);
  EXPECT_EQ(refusal.code, grpc::StatusCode::INVALID_ARGUMENT) << refusal.message;
  EXPECT_EQ(refusal.message.find(dir_.path), std::string::npos) << "server path leaked: " << refusal.message;
  EXPECT_NE(refusal.message.find("meshes/cube.obj"), std::string::npos) << refusal.message;
}

TEST_F(ServiceBadInput, OverlongPathComponentIsInvalidArgument) {
  v1::SubmitSweepRequest r = temperature_request({"3000"});
  r.add_assets()->set_name("meshes/" + std::string(300, 'a') + ".obj");
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "asset", "255");
}

TEST_F(ServiceBadInput, UnknownCombineIsRefused) {
  v1::SubmitSweepRequest r = temperature_request({"3000"});
  r.mutable_sweep()->set_combine(v1::Combine(7));
  EXPECT_REFUSED(submit(r), INVALID_ARGUMENT, "sweep.combine", "7");
}

// A huge id is refused as bad input, and not echoed: echoed, it overflowed the status metadata.
TEST_F(ServiceBadInput, OverlongJobIdIsRefusedWithoutEcho) {
  const std::string id(10000, 'a');
  grpc::Status status;
  watch_all(*stub_, id, &status);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message().substr(0, 200);
  EXPECT_LT(status.error_message().size(), 200u);
  EXPECT_NE(status.error_message().find("job_id"), std::string::npos) << status.error_message().substr(0, 200);
  const Fetched f = fetch(*stub_, id, 0);
  EXPECT_EQ(f.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_LT(f.status.error_message().size(), 200u);
}

TEST_F(ServiceBadInput, UnknownResultKindIsNamed) {
  const Fetched f = fetch(*stub_, "job-000000000000", 0, v1::OutputKind(99));
  EXPECT_EQ(f.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << f.status.error_message();
  EXPECT_NE(f.status.error_message().find("kind"), std::string::npos) << f.status.error_message();
  EXPECT_NE(f.status.error_message().find("99"), std::string::npos) << f.status.error_message();
}

TEST_F(ServiceBadInput, UnknownJobs) {
  auto ctx = context_with_deadline();
  v1::CancelJobRequest c;
  c.set_job_id("job-000000000000");
  v1::CancelJobResponse response;
  EXPECT_EQ(stub_->CancelJob(ctx.get(), c, &response).error_code(), grpc::StatusCode::NOT_FOUND);
  grpc::Status status;
  watch_all(*stub_, "job-000000000000", &status);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
  watch_all(*stub_, "../../etc", &status);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

}  // namespace
}  // namespace spectra::service::test
