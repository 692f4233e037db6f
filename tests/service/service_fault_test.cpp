// The loopback fault test: the real `spectra serve` on a loopback port, with a
// temporary results folder, under the faults a server meets. A client killed mid-WatchJob, the
// server killed (SIGKILL) mid-point and restarted on the same results, a full disk
// (RLIMIT_FSIZE), and the cheap hostile inputs of hostile_requests.h sent again and again. Nothing
// finished may be lost, no partial file may be listed as done, a job that could not write its
// results never SUCCEEDS, and the server's memory comes back to its baseline.
//
// kHostileRepeats keeps this suite well under a minute. A hundred of each is
// bench/service_fault_repeats.sh, which runs this suite with SPECTRA_FAULT_REPEATS=100.
#include <cstdlib>
#include <map>
#include <set>

#include "hostile_requests.h"
#include "serve_process.h"
#include "service_fixture.h"

namespace spectra::service::test {
namespace {

namespace fs = std::filesystem;

constexpr int kHostileRepeats = 30;

int hostile_repeats() {
  const char* env = std::getenv("SPECTRA_FAULT_REPEATS");
  return env && std::atoi(env) > 0 ? std::atoi(env) : kHostileRepeats;
}

std::unique_ptr<v1::RenderService::Stub> client_of(const ServeProcess& server) {
  return v1::RenderService::NewStub(grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials()));
}

// The Cornell box of scenes/, at `side`² pixels, one point per spp value.
v1::SubmitSweepRequest cbox_request(int side, const std::vector<std::string>& spp) {
  v1::SubmitSweepRequest r;
  r.set_scene_xml(read_text(std::string(SPECTRA_SCENES_DIR) + "/cbox.xml"));
  r.set_scene_name("cbox.xml");
  r.mutable_settings()->mutable_resolution()->set_width(uint32_t(side));
  r.mutable_settings()->mutable_resolution()->set_height(uint32_t(side));
  if (!spp.empty()) {
    v1::SweepAxis* axis = r.mutable_sweep()->add_axes();
    axis->set_parameter("spp");
    for (const std::string& v : spp) axis->mutable_list()->add_values(v);
  }
  return r;
}

grpc::Status submit(v1::RenderService::Stub& stub, const v1::SubmitSweepRequest& r, std::string* job_id = nullptr) {
  auto ctx = context_with_deadline();
  v1::SubmitSweepResponse response;
  const grpc::Status s = stub.SubmitSweep(ctx.get(), r, &response);
  if (job_id) *job_id = response.job_id();
  return s;
}

std::vector<v1::JobInfo> list_jobs(v1::RenderService::Stub& stub) {
  auto ctx = context_with_deadline();
  v1::ListJobsResponse list;
  EXPECT_TRUE(stub.ListJobs(ctx.get(), {}, &list).ok());
  return {list.jobs().begin(), list.jobs().end()};
}

class ServiceFault : public ::testing::Test {
 protected:
  std::string log(const std::string& name) const { return dir_.path + "/" + name + ".log"; }
  std::string results() const { return dir_.path + "/results"; }
  TempDir dir_;
};

TEST_F(ServiceFault, AClientKilledMidWatchLeavesTheServerAndTheJobWell) {
  ServeProcess server(results(), log("serve"));
  ASSERT_FALSE(server.address().empty()) << server.log_text();
  const std::string scene = dir_.path + "/cbox.xml";
  fs::copy_file(std::string(SPECTRA_SCENES_DIR) + "/cbox.xml", scene);
  // `spectra submit` watches the job's stream until it ends; it is killed half-way.
  const std::string command = std::string(SPECTRA_CLI) + " submit --server " + server.address() + " " + scene +
                              " --sweep spp=4,5,6,7 -o " + dir_.path + "/out > " + log("submit") + " 2>&1";
  const pid_t client = fork();
  if (client == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  auto stub = client_of(server);
  std::string job;
  for (int i = 0; i < 400 && job.empty(); ++i) {
    for (const v1::JobInfo& j : list_jobs(*stub))
      if (j.state() == v1::RUNNING) job = j.job_id();
    if (job.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  ASSERT_FALSE(job.empty()) << server.log_text();
  kill(client, SIGKILL);
  int status = 0;
  waitpid(client, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status)) << "the client ended before it was killed: " << read_text(log("submit"));
  // The job is the server's, not the watcher's: it runs to the end, and a new watcher sees it.
  const std::vector<v1::JobEvent> events = watch_all(*stub, job);
  EXPECT_EQ(final_state(events).state(), v1::SUCCEEDED);
  EXPECT_EQ(final_state(events).points_finished(), 4u);
  EXPECT_TRUE(server.alive());
}

TEST_F(ServiceFault, AServerKilledMidPointLosesNothingFinishedAndListsNoPartialFile) {
  std::map<uint32_t, std::string> sha_by_point;  // points reported finished before the kill
  std::string job;
  {
    ServeProcess server(results(), log("serve"));
    ASSERT_FALSE(server.address().empty()) << server.log_text();
    auto stub = client_of(server);
    ASSERT_TRUE(submit(*stub, cbox_request(128, {"8", "9", "10", "11", "12", "13"}), &job).ok());
    grpc::ClientContext ctx;
    v1::WatchJobRequest w;
    w.set_job_id(job);
    auto reader = stub->WatchJob(&ctx, w);
    v1::JobEvent e;
    bool killed = false;
    while (!killed && reader->Read(&e)) {
      if (e.has_point_finished())
        for (const v1::ResultFile& f : e.point_finished().files()) sha_by_point[e.point_finished().point()] = f.sha256();
      // Mid-point: tiles of a point after one that finished.
      if (e.has_tiles() && !sha_by_point.empty() && e.tiles().done() > 0 && e.tiles().done() < e.tiles().total()) {
        server.stop(SIGKILL);
        killed = true;
      }
    }
    ctx.TryCancel();
    ASSERT_TRUE(killed) << "the job ended before the server could be killed mid-point";
    EXPECT_TRUE(WIFSIGNALED(server.wait_status()));
  }
  ASSERT_FALSE(sha_by_point.empty());

  ServeProcess server(results(), log("serve_again"));
  ASSERT_FALSE(server.address().empty()) << server.log_text();
  auto stub = client_of(server);
  const std::vector<v1::JobInfo> jobs = list_jobs(*stub);
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].state(), v1::INTERRUPTED);
  EXPECT_LT(jobs[0].points_finished(), 6u);
  std::set<uint32_t> listed;
  for (const v1::PointFinished& p : jobs[0].points()) {
    listed.insert(p.point());
    for (const v1::ResultFile& f : p.files()) {
      EXPECT_EQ(f.name().find(".partial"), std::string::npos) << f.name();
      // What is listed is whole: the bytes served are the size and hash the listing gives.
      const Fetched got = fetch(*stub, job, p.point(), f.kind());
      ASSERT_TRUE(got.status.ok()) << f.name() << ": " << got.status.error_message();
      EXPECT_EQ(got.bytes.size(), f.size()) << f.name();
      EXPECT_EQ(client_sha256(got.bytes), f.sha256()) << f.name();
      if (sha_by_point.count(p.point())) EXPECT_EQ(f.sha256(), sha_by_point[p.point()]) << f.name();
    }
  }
  for (const auto& [point, sha] : sha_by_point) EXPECT_TRUE(listed.count(point)) << "finished point " << point << " lost";
  // The point that was killed half-way is not served.
  for (uint32_t p = 0; p < 6; ++p)
    if (!listed.count(p)) EXPECT_EQ(fetch(*stub, job, p).status.error_code(), grpc::StatusCode::NOT_FOUND) << p;
  std::string next;
  ASSERT_TRUE(submit(*stub, cbox_request(32, {}), &next).ok());
  EXPECT_EQ(final_state(watch_all(*stub, next)).state(), v1::SUCCEEDED);
}

TEST_F(ServiceFault, AFullDiskFailsTheJobVisiblyAndNeverSucceeds) {
  std::string job;
  {
    // 64 KiB per file: the uploads, the manifest and the log fit, a 256² EXR does not. The
    // server must take EFBIG, not die of SIGXFSZ.
    ServeProcess server(results(), log("serve"), {}, 64 << 10);
    ASSERT_FALSE(server.address().empty()) << server.log_text();
    auto stub = client_of(server);
    const grpc::Status s = submit(*stub, cbox_request(256, {"1"}), &job);
    ASSERT_TRUE(s.ok()) << s.error_message();
    grpc::Status watched;
    const std::vector<v1::JobEvent> events = watch_all(*stub, job, &watched);
    EXPECT_TRUE(watched.ok()) << watched.error_code() << " " << watched.error_message() << "\n" << server.log_text();
    EXPECT_EQ(final_state(events).state(), v1::FAILED);
    bool failure_named = false;
    for (const v1::JobEvent& e : events) {
      EXPECT_FALSE(e.has_point_finished()) << "a point whose file could not be written was reported finished";
      failure_named |= e.has_failed() && !e.failed().reason().empty();
    }
    EXPECT_TRUE(failure_named);
    EXPECT_EQ(fetch(*stub, job, 0).status.error_code(), grpc::StatusCode::NOT_FOUND);
    EXPECT_TRUE(server.alive()) << server.log_text();
  }
  ServeProcess server(results(), log("serve_again"));
  ASSERT_FALSE(server.address().empty()) << server.log_text();
  auto stub = client_of(server);
  const std::vector<v1::JobInfo> jobs = list_jobs(*stub);
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_NE(jobs[0].state(), v1::SUCCEEDED);
  EXPECT_EQ(jobs[0].points_size(), 0);
}

TEST_F(ServiceFault, RepeatedHostileRequestsLeaveTheServersMemoryAtItsBaseline) {
  // The bomb's 192 MiB is within --max-mesh-bytes; the job budget refuses it.
  ServeProcess server(results(), log("serve"), {"--max-job-memory-bytes", std::to_string(64 << 20)});
  ASSERT_FALSE(server.address().empty()) << server.log_text();
  auto stub = client_of(server);
  const std::vector<HostileRequest> hostile = hostile_requests();
  const auto send_all = [&] {
    for (const HostileRequest& h : hostile) {
      const grpc::Status s = submit(*stub, h.request);
      EXPECT_EQ(s.error_code(), h.expected) << h.finding << ": " << s.error_message();
      EXPECT_NE(s.error_message().find(h.names), std::string::npos) << h.finding << ": " << s.error_message();
    }
  };
  // Warm-up: the first of each and one valid job take what a server keeps (TBB's and Embree's
  // threads, gRPC's buffers, the allocator's arenas).
  send_all();
  send_all();
  std::string job;
  ASSERT_TRUE(submit(*stub, cbox_request(64, {}), &job).ok());
  ASSERT_EQ(final_state(watch_all(*stub, job)).state(), v1::SUCCEEDED);
  const auto mib = [&](const char* field) { return double(server.status_bytes(field)) / (1 << 20); };
  const uint64_t baseline = server.status_bytes("VmRSS");
  const double anon_before = mib("RssAnon"), file_before = mib("RssFile");
  ASSERT_GT(baseline, 0u);

  const int repeats = hostile_repeats();
  for (int i = 0; i < repeats; ++i) send_all();
  const uint64_t after = server.status_bytes("VmRSS");
  std::printf("VmRSS after warm-up %.1f MiB (heap %.1f, files %.1f), after %d more of each of the %zu hostile "
              "requests %.1f MiB (heap %.1f, files %.1f)\n",
              double(baseline) / (1 << 20), anon_before, file_before, repeats, hostile.size(),
              double(after) / (1 << 20), mib("RssAnon"), mib("RssFile"));
  EXPECT_LE(after, baseline + baseline / 10);
  // The heap alone, where a retained request shows: a third above its baseline before the server
  // bounded malloc's arenas (server/release_memory.h), while VmRSS rose less than a tenth.
  EXPECT_LE(mib("RssAnon"), anon_before * 1.1);
  // And a valid job after them succeeds.
  ASSERT_TRUE(submit(*stub, cbox_request(64, {}), &job).ok());
  EXPECT_EQ(final_state(watch_all(*stub, job)).state(), v1::SUCCEEDED);
  EXPECT_TRUE(server.alive());
}

}  // namespace
}  // namespace spectra::service::test
