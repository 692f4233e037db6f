// One-pass sweeps through the service: a job whose points differ only in material or light
// values is rendered in one pass (a SweepMode event says so before its points start, every
// point then finishes, and the job's manifest records one_pass); any other sweep says why it
// runs point by point; films over --max-sweep-film-bytes fail the job before rendering.
#include <set>

#include "service_fixture.h"

namespace spectra::service::test {
namespace {

v1::SubmitSweepRequest bubble_request(const std::string& parameter, const std::vector<std::string>& values) {
  v1::SubmitSweepRequest r;
  r.set_scene_xml(read_text(std::string(SPECTRA_SCENES_DIR) + "/soap_bubble.xml"));
  r.set_scene_name("soap_bubble.xml");
  r.mutable_settings()->set_spp(1);
  v1::SweepAxis* axis = r.mutable_sweep()->add_axes();
  axis->set_parameter(parameter);
  for (const std::string& v : values) axis->mutable_list()->add_values(v);
  return r;
}

const v1::SweepMode* sweep_mode(const std::vector<v1::JobEvent>& events, size_t* at = nullptr) {
  for (size_t i = 0; i < events.size(); ++i)
    if (events[i].has_sweep_mode()) {
      if (at) *at = i;
      return &events[i].sweep_mode();
    }
  return nullptr;
}

TEST(ServiceOnePass, AMaterialSweepRendersInOnePassAndRecordsIt) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  v1::SubmitSweepRequest r = temperature_request({"3000", "5000", "7000"});
  const std::string job = submit_ok(*stub, r);
  const std::vector<v1::JobEvent> events = watch_all(*stub, job);
  EXPECT_EQ(final_state(events).state(), v1::SUCCEEDED);
  size_t mode_at = 0;
  const v1::SweepMode* mode = sweep_mode(events, &mode_at);
  ASSERT_NE(mode, nullptr);
  EXPECT_TRUE(mode->one_pass()) << mode->reason();
  std::set<uint32_t> finished;
  for (size_t i = 0; i < events.size(); ++i) {
    if (events[i].has_point_started()) EXPECT_GT(i, mode_at) << "a point started before the sweep's mode was sent";
    if (events[i].has_point_finished()) finished.insert(events[i].point_finished().point());
  }
  EXPECT_EQ(finished, (std::set<uint32_t>{0, 1, 2}));
  auto ctx = context_with_deadline();
  v1::ListJobsResponse list;
  ASSERT_TRUE(stub->ListJobs(ctx.get(), {}, &list).ok());
  ASSERT_EQ(list.jobs_size(), 1);
  EXPECT_TRUE(list.jobs(0).has_one_pass() && list.jobs(0).one_pass());
  for (uint32_t p = 0; p < 3; ++p) EXPECT_TRUE(fetch(*stub, job, p).status.ok()) << p;
  const std::string manifest = read_text(dir.path + "/" + job + "/manifest.json");
  EXPECT_NE(manifest.find("\"one_pass\": true"), std::string::npos) << manifest;
}

TEST(ServiceOnePass, AGeometrySweepRunsPointByPointAndSaysWhy) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  const std::string job = submit_ok(*stub, bubble_request("resolution_x", {"16", "24"}));
  const std::vector<v1::JobEvent> events = watch_all(*stub, job);
  EXPECT_EQ(final_state(events).state(), v1::SUCCEEDED);
  const v1::SweepMode* mode = sweep_mode(events);
  ASSERT_NE(mode, nullptr);
  EXPECT_FALSE(mode->one_pass());
  EXPECT_NE(mode->reason().find("changes more than BSDF and emitter values"), std::string::npos) << mode->reason();
  EXPECT_EQ(final_state(events).points_finished(), 2u);
}

TEST(ServiceOnePass, FilmsOverTheLimitFailTheJobBeforeRendering) {
  TempDir dir;
  ServerOptions options;
  options.jobs.limits.max_sweep_film_bytes = 1 << 20;  // the bubble's 320x240 films take 3.4 MB each
  TestServer server(dir.path, options);
  auto stub = server.client();
  const std::string job = submit_ok(*stub, bubble_request("thickness", {"100", "200", "300"}));
  const std::vector<v1::JobEvent> events = watch_all(*stub, job);
  EXPECT_EQ(final_state(events).state(), v1::FAILED);
  bool named = false;
  for (const v1::JobEvent& e : events) {
    EXPECT_FALSE(e.has_point_finished());
    EXPECT_FALSE(e.has_tiles()) << "rendering started";
    named |= e.has_failed() && e.failed().reason().find("--max-sweep-film-bytes") != std::string::npos;
  }
  EXPECT_TRUE(named);
}

}  // namespace
}  // namespace spectra::service::test
