// Restarts: a server stopped (or killed) mid-job comes back with its finished results listed
// and fetchable, byte for byte, and the unfinished job reported as INTERRUPTED.
#include <google/protobuf/util/json_util.h>

#include <filesystem>

#include "service_fixture.h"

namespace spectra::service::test {
namespace {

struct Before {
  std::string done_id, interrupted_id;
  std::map<std::string, std::string> sha256_by_file;  // "<job>/<file>" -> sha256
  uint32_t interrupted_points_finished = 0;
};

// Runs one job to the end and stops the server while a second one is half done.
Before run_and_stop(const std::string& results) {
  Before b;
  TestServer server(results);
  auto stub = server.client();
  b.done_id = submit_ok(*stub, temperature_request({"3000", "6000"}));
  for (const auto& e : watch_all(*stub, b.done_id))
    if (e.has_point_finished())
      for (const auto& f : e.point_finished().files()) b.sha256_by_file[b.done_id + "/" + f.name()] = f.sha256();

  v1::SubmitSweepRequest slow = temperature_request({"3000", "3500", "4000", "4500", "5000", "5500"});
  slow.mutable_settings()->set_spp(64);
  slow.mutable_settings()->set_point_by_point(true);  // finished points before the stop
  slow.mutable_settings()->mutable_resolution()->set_width(64);
  slow.mutable_settings()->mutable_resolution()->set_height(64);
  b.interrupted_id = submit_ok(*stub, slow);
  grpc::ClientContext ctx;
  v1::WatchJobRequest w;
  w.set_job_id(b.interrupted_id);
  auto reader = stub->WatchJob(&ctx, w);
  v1::JobEvent e;
  while (reader->Read(&e)) {
    if (e.has_point_finished()) {
      for (const auto& f : e.point_finished().files())
        b.sha256_by_file[b.interrupted_id + "/" + f.name()] = f.sha256();
      break;
    }
  }
  server.shutdown();  // as on SIGTERM
  // The watcher is told, and its stream ends.
  v1::Done done;
  while (reader->Read(&e))
    if (e.has_done()) done = e.done();
  reader->Finish();
  EXPECT_EQ(done.state(), v1::INTERRUPTED);
  b.interrupted_points_finished = done.points_finished();
  EXPECT_GE(b.interrupted_points_finished, 1u);
  EXPECT_LT(b.interrupted_points_finished, 6u);
  return b;
}

void check_after_restart(const std::string& results, const Before& b) {
  TestServer server(results);
  auto stub = server.client();
  auto ctx = context_with_deadline();
  v1::ListJobsResponse list;
  ASSERT_TRUE(stub->ListJobs(ctx.get(), {}, &list).ok());
  ASSERT_EQ(list.jobs_size(), 2);
  std::map<std::string, v1::JobInfo> jobs;
  for (const auto& j : list.jobs()) jobs[j.job_id()] = j;
  EXPECT_EQ(jobs[b.done_id].state(), v1::SUCCEEDED);
  EXPECT_EQ(jobs[b.done_id].points_finished(), 2u);
  EXPECT_EQ(jobs[b.interrupted_id].state(), v1::INTERRUPTED);
  EXPECT_GE(jobs[b.interrupted_id].points_finished(), b.interrupted_points_finished);
  EXPECT_EQ(jobs[b.interrupted_id].points_total(), 6u);
  // Every file finished before the stop comes back with the same bytes.
  for (const auto& [key, sha] : b.sha256_by_file) {
    const std::string job = key.substr(0, key.find('/'));
    const std::string name = key.substr(key.find('/') + 1);
    const uint32_t point = uint32_t(std::stoul(name.substr(6, 4)));  // point_NNNN.exr
    const Fetched f = fetch(*stub, job, point);
    ASSERT_TRUE(f.status.ok()) << key << ": " << f.status.error_message();
    EXPECT_EQ(client_sha256(f.bytes), sha) << key;
  }
  // Watching an interrupted job replays its finished points and ends with INTERRUPTED.
  const auto events = watch_all(*stub, b.interrupted_id);
  EXPECT_EQ(final_state(events).state(), v1::INTERRUPTED);
  int finished = 0;
  for (const auto& e : events) finished += e.has_point_finished();
  EXPECT_EQ(uint32_t(finished), jobs[b.interrupted_id].points_finished());
  // The server takes new work as before.
  const std::string id = submit_ok(*stub, temperature_request({"4000"}));
  EXPECT_EQ(final_state(watch_all(*stub, id)).state(), v1::SUCCEEDED);
}

TEST(ServiceRestart, FinishedResultsSurviveAndTheUnfinishedJobIsInterrupted) {
  TempDir dir;
  const Before b = run_and_stop(dir.path);
  check_after_restart(dir.path, b);
}

TEST(ServiceRestart, AfterACrashTheRunningJobIsReportedInterrupted) {
  TempDir dir;
  const Before b = run_and_stop(dir.path);
  // What a crash leaves: the manifest still says RUNNING, and a half-written result lies around.
  const std::string manifest = dir.path + "/" + b.interrupted_id + "/manifest.json";
  std::string text = read_text(manifest);
  const size_t at = text.find("\"INTERRUPTED\"");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, 13, "\"RUNNING\"");
  std::ofstream(manifest, std::ios::binary) << text;
  std::ofstream(dir.path + "/" + b.interrupted_id + "/.partial-point_0005.exr", std::ios::binary) << "half";
  check_after_restart(dir.path, b);
  EXPECT_NE(read_text(manifest).find("\"INTERRUPTED\""), std::string::npos);
}

TEST(ServiceRestart, AnUnreadableManifestDoesNotStopTheServer) {
  TempDir dir;
  std::filesystem::create_directories(dir.path + "/job-broken");
  std::ofstream(dir.path + "/job-broken/manifest.json") << "{ not json";
  TestServer server(dir.path);
  auto stub = server.client();
  auto ctx = context_with_deadline();
  v1::ListJobsResponse list;
  ASSERT_TRUE(stub->ListJobs(ctx.get(), {}, &list).ok());
  EXPECT_EQ(list.jobs_size(), 0);
}

// A manifest edited to name a file outside its job's folder must not make the server serve it.
TEST(ServiceRestart, AManifestCannotPointOutsideItsJob) {
  TempDir dir;
  std::string id;
  {
    TestServer server(dir.path);
    auto stub = server.client();
    id = submit_ok(*stub, temperature_request({"3000"}));
    ASSERT_EQ(final_state(watch_all(*stub, id)).state(), v1::SUCCEEDED);
  }
  const std::string secret = "not for clients\n";
  std::ofstream(dir.path + "/secret.txt", std::ios::binary) << secret;
  const std::string manifest = dir.path + "/" + id + "/manifest.json";
  v1::JobInfo info;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(read_text(manifest), &info).ok());
  ASSERT_EQ(info.points_size(), 1);
  v1::ResultFile& file = *info.mutable_points(0)->mutable_files(0);
  file.set_name("../secret.txt");
  file.set_size(secret.size());
  std::string json;
  ASSERT_TRUE(google::protobuf::util::MessageToJsonString(info, &json).ok());
  std::ofstream(manifest, std::ios::binary | std::ios::trunc) << json;

  TestServer server(dir.path);
  auto stub = server.client();
  const Fetched f = fetch(*stub, id, 0);
  EXPECT_FALSE(f.status.ok());
  EXPECT_EQ(f.bytes.find("not for clients"), std::string::npos) << "served a file outside the job's folder";
}

// A manifest that cannot be written (here its temporary file's name is taken by a folder, as a
// full disk or a file size limit would refuse it) fails the point and the job, visibly: the job
// is never SUCCEEDED, and what is served agrees with what a restart finds on disk.
TEST(ServiceRestart, AManifestThatCannotBeWrittenFailsTheJob) {
  TempDir dir;
  std::string id;
  {
    TestServer server(dir.path);
    auto stub = server.client();
    v1::SubmitSweepRequest r = temperature_request({"3000", "4000"});
    r.mutable_settings()->set_spp(32);
    r.mutable_settings()->mutable_resolution()->set_width(96);
    r.mutable_settings()->mutable_resolution()->set_height(96);
    id = submit_ok(*stub, r);
    auto ctx = context_with_deadline();
    v1::WatchJobRequest w;
    w.set_job_id(id);
    auto reader = stub->WatchJob(ctx.get(), w);
    v1::JobEvent e;
    std::vector<v1::JobEvent> events;
    while (reader->Read(&e)) {
      events.push_back(e);
      // The RUNNING manifest is written before point 0 starts; the next write is point 0's.
      if (e.has_point_started() && e.point_started().point() == 0)
        std::filesystem::create_directory(dir.path + "/" + id + "/manifest.json.tmp");
    }
    ASSERT_TRUE(reader->Finish().ok());
    ASSERT_TRUE(events.back().has_done());
    EXPECT_EQ(events.back().done().state(), v1::FAILED);
    EXPECT_EQ(events.back().done().points_finished(), 0u);
    bool named = false;
    for (const v1::JobEvent& ev : events) {
      EXPECT_FALSE(ev.has_point_finished()) << "a point that is not in the manifest was reported finished";
      if (ev.has_failed() && ev.failed().reason().find("manifest") != std::string::npos) named = true;
      if (ev.has_failed()) EXPECT_EQ(ev.failed().reason().find(dir.path), std::string::npos) << ev.failed().reason();
    }
    EXPECT_TRUE(named) << "no failure names the manifest";
    EXPECT_EQ(fetch(*stub, id, 0).status.error_code(), grpc::StatusCode::NOT_FOUND);
  }
  TestServer server(dir.path);
  auto stub = server.client();
  auto ctx = context_with_deadline();
  v1::ListJobsResponse list;
  ASSERT_TRUE(stub->ListJobs(ctx.get(), {}, &list).ok());
  ASSERT_EQ(list.jobs_size(), 1);
  EXPECT_NE(list.jobs(0).state(), v1::SUCCEEDED);
}

}  // namespace
}  // namespace spectra::service::test
