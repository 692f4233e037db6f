// Job control: cancellation mid-point (within one tile wave, and harmless when repeated),
// clients that go away mid-stream, concurrent jobs from several clients sharing the pool point
// for point, the time budget, and client deadlines.
#include <atomic>
#include <filesystem>
#include <thread>

#include "grid_mesh.h"
#include "service_fixture.h"

namespace spectra::service::test {
namespace {

// Points that take a while: 128x128 pixels (64 tiles) at 64 spp. Small tiles of work, so that a
// cancelled tile wave ends quickly even on a busy machine.
v1::SubmitSweepRequest slow_request(int points) {
  std::vector<std::string> temperatures;
  for (int i = 0; i < points; ++i) temperatures.push_back(std::to_string(3000 + 250 * i));
  v1::SubmitSweepRequest r = temperature_request(temperatures);
  r.mutable_settings()->set_spp(64);
  r.mutable_settings()->mutable_resolution()->set_width(128);
  r.mutable_settings()->mutable_resolution()->set_height(128);
  return r;
}

v1::JobState cancel(v1::RenderService::Stub& stub, const std::string& id) {
  auto ctx = context_with_deadline();
  v1::CancelJobRequest c;
  c.set_job_id(id);
  v1::CancelJobResponse response;
  const grpc::Status s = stub.CancelJob(ctx.get(), c, &response);
  EXPECT_TRUE(s.ok()) << s.error_message();
  return response.state();
}

TEST(ServiceJobs, CancelMidPointStopsWithinATileWave) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  const std::string id = submit_ok(*stub, slow_request(3));
  // Follow the job until the first point has finished some tiles, then cancel it.
  auto ctx = context_with_deadline();
  v1::WatchJobRequest w;
  w.set_job_id(id);
  auto reader = stub->WatchJob(ctx.get(), w);
  v1::JobEvent e;
  uint32_t tiles_total = 0, tiles_at_cancel = 0;
  while (reader->Read(&e)) {
    if (e.has_tiles() && e.tiles().point() == 0 && e.tiles().done() >= 2) {
      tiles_total = e.tiles().total();
      tiles_at_cancel = e.tiles().done();
      break;
    }
  }
  ASSERT_GT(tiles_total, 0u);
  EXPECT_EQ(cancel(*stub, id), v1::CANCELLED);
  EXPECT_EQ(cancel(*stub, id), v1::CANCELLED);  // again: a no-op
  uint32_t tiles_last = tiles_at_cancel;
  std::vector<v1::JobEvent> rest;
  while (reader->Read(&e)) {
    rest.push_back(e);
    if (e.has_tiles()) tiles_last = e.tiles().done();
  }
  EXPECT_TRUE(reader->Finish().ok());
  ASSERT_FALSE(rest.empty());
  EXPECT_EQ(rest.back().done().state(), v1::CANCELLED);
  EXPECT_EQ(rest.back().done().points_finished(), 0u);
  // The two workers finish the tiles they hold (one wave), and start no others after that.
  EXPECT_LT(tiles_last, tiles_total);
  for (const auto& ev : rest) EXPECT_FALSE(ev.has_point_finished());
  for (const auto& ev : rest) EXPECT_FALSE(ev.has_point_started());
}

TEST(ServiceJobs, CancelledAndDisconnectingClientsDoNotHurtOtherJobs) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  const std::string good = submit_ok(*stub, temperature_request({"3000", "5000", "7000"}));
  // A noisy neighbour: submits slow jobs, watches them, hangs up mid-stream, cancels them many
  // times over, and reads half a result before it goes away.
  for (int round = 0; round < 3; ++round) {
    const std::string id = submit_ok(*stub, slow_request(2));
    {
      grpc::ClientContext ctx;
      v1::WatchJobRequest w;
      w.set_job_id(id);
      auto stream = stub->WatchJob(&ctx, w);
      v1::JobEvent e;
      stream->Read(&e);
      ctx.TryCancel();  // hang up mid-stream
      while (stream->Read(&e)) {
      }
      EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::CANCELLED);
    }
    for (int i = 0; i < 5; ++i) cancel(*stub, id);
  }
  const auto events = watch_all(*stub, good);
  EXPECT_EQ(final_state(events).state(), v1::SUCCEEDED);
  EXPECT_EQ(final_state(events).points_finished(), 3u);
  {
    // A reader that stops after one chunk.
    grpc::ClientContext ctx;
    v1::GetResultRequest g;
    g.set_job_id(good);
    g.set_chunk_size(256);
    auto stream = stub->GetResult(&ctx, g);
    v1::ResultChunk c;
    EXPECT_TRUE(stream->Read(&c));
    ctx.TryCancel();
  }
  const Fetched f = fetch(*stub, good, 0);
  ASSERT_TRUE(f.status.ok());
  EXPECT_EQ(client_sha256(f.bytes), f.chunks.front().sha256());
}

TEST(ServiceJobs, ConcurrentClientsShareThePool) {
  TempDir dir;
  TestServer server(dir.path);
  constexpr int kClients = 4;
  std::vector<std::vector<v1::JobEvent>> events(kClients);
  std::vector<std::thread> clients;
  std::atomic<int> ready{0};
  for (int c = 0; c < kClients; ++c)
    clients.emplace_back([&, c] {
      auto stub = server.client();  // each client on its own channel
      v1::SubmitSweepRequest r = temperature_request({"3000", "4000", "5000", "6000"});
      r.mutable_settings()->set_spp(16);
      r.mutable_settings()->set_seed(uint64_t(c));
      r.mutable_settings()->set_point_by_point(true);  // the round robin is point by point
      r.set_label("client " + std::to_string(c));
      ++ready;
      while (ready < kClients) std::this_thread::yield();
      const std::string id = submit_ok(*stub, r);
      events[size_t(c)] = watch_all(*stub, id);
    });
  for (auto& t : clients) t.join();
  int64_t first_done_ms = INT64_MAX, last_first_start_ms = 0;
  for (const auto& ev : events) {
    ASSERT_FALSE(ev.empty());
    EXPECT_EQ(final_state(ev).state(), v1::SUCCEEDED);
    EXPECT_EQ(final_state(ev).points_finished(), 4u);
    for (const auto& e : ev)
      if (e.has_point_started() && e.point_started().point() == 0)
        last_first_start_ms = std::max(last_first_start_ms, e.time_unix_ms());
    first_done_ms = std::min(first_done_ms, ev.back().time_unix_ms());
  }
  // Round robin: every job has started before any job has finished all its points.
  EXPECT_LE(last_first_start_ms, first_done_ms);
  // Each job reused its geometry after its first point.
  for (const auto& ev : events)
    for (const auto& e : ev)
      if (e.has_point_finished()) EXPECT_EQ(e.point_finished().reused_geometry(), e.point_finished().point() > 0);
}

// As many concurrent submissions as the queue holds are all accepted: a job being queued must not
// count both as a submission under validation and as a queued job. Three rounds, each drained.
TEST(ServiceJobs, QueueLimitCountsEachJobOnce) {
  TempDir dir;
  ServerOptions o;
  o.jobs.limits.max_queued_jobs = 16;
  TestServer server(dir.path, o);
  for (int round = 0; round < 3; ++round) {
    std::atomic<int> ready{0};
    std::vector<std::string> ids(o.jobs.limits.max_queued_jobs);
    std::vector<std::string> refusals(ids.size());
    std::vector<std::thread> clients;
    for (size_t i = 0; i < ids.size(); ++i)
      clients.emplace_back([&, i] {
        auto stub = server.client();
        const v1::SubmitSweepRequest r = slow_request(1);
        ++ready;
        while (ready < int(ids.size())) std::this_thread::yield();  // all at once
        auto ctx = context_with_deadline();
        v1::SubmitSweepResponse response;
        const grpc::Status s = stub->SubmitSweep(ctx.get(), r, &response);
        if (s.ok()) ids[i] = response.job_id();
        else refusals[i] = s.error_message();
      });
    for (std::thread& t : clients) t.join();
    auto stub = server.client();
    for (size_t i = 0; i < ids.size(); ++i) {
      EXPECT_TRUE(refusals[i].empty()) << "round " << round << ": " << refusals[i];
      if (ids[i].empty()) continue;
      cancel(*stub, ids[i]);
      watch_all(*stub, ids[i]);
    }
  }
}

// Cancelling while a point's scene is loading and building (which the core cannot interrupt)
// ends the job at once: its `done` does not wait for the build. Submission validates both
// points, which measures what one build costs on this machine.
TEST(ServiceJobs, CancelWhileTheSceneBuildsEndsTheJobAtOnce) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  const auto t0 = std::chrono::steady_clock::now();
  const std::string id = submit_ok(*stub, heavy_request(350, {"1", "0.9"}));
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 2;
  auto ctx = context_with_deadline();
  v1::WatchJobRequest w;
  w.set_job_id(id);
  auto reader = stub->WatchJob(ctx.get(), w);
  v1::JobEvent e;
  while (reader->Read(&e) && !(e.has_point_started() && e.point_started().point() == 1)) {
  }
  ASSERT_TRUE(e.has_point_started()) << "the job ended before its last point started";
  const auto cancelled_at = std::chrono::steady_clock::now();
  EXPECT_EQ(cancel(*stub, id), v1::CANCELLED);
  v1::JobEvent last;
  while (reader->Read(&e)) last = e;
  const double latency_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - cancelled_at).count();
  EXPECT_TRUE(reader->Finish().ok());
  ASSERT_TRUE(last.has_done());
  EXPECT_EQ(last.done().state(), v1::CANCELLED);
  EXPECT_EQ(last.done().points_finished(), 1u);
  EXPECT_LT(latency_s, build_s / 3) << "done came " << latency_s << " s after the cancel; a build takes " << build_s
                                    << " s";
  // The runner that was building is free again afterwards: a small job runs.
  const std::string next = submit_ok(*stub, temperature_request({"3000"}));
  EXPECT_EQ(final_state(watch_all(*stub, next)).state(), v1::SUCCEEDED);
}

// Submission builds every point to validate it; a single point is not built a second time when
// it runs (it once was, doubling every one-point job's build time). Its
// render is a 16x16 image at 1 spp, so its time is the build's if there is one.
TEST(ServiceJobs, AValidatedPointIsNotBuiltAgain) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  const auto t0 = std::chrono::steady_clock::now();
  const std::string id = submit_ok(*stub, heavy_request(350, {"1"}));
  const double submit_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto events = watch_all(*stub, id);
  ASSERT_EQ(final_state(events).state(), v1::SUCCEEDED);
  for (const v1::JobEvent& e : events)
    if (e.has_point_finished()) {
      EXPECT_LT(e.point_finished().seconds(), submit_s / 3)
          << "the point took " << e.point_finished().seconds() << " s; validating it took " << submit_s << " s";
      EXPECT_FALSE(e.point_finished().reused_geometry());  // no earlier point
    }
}

TEST(ServiceJobs, TimeBudgetFailsTheJobNamingTheBudget) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  v1::SubmitSweepRequest r = slow_request(20);
  r.mutable_settings()->set_time_budget_seconds(0.3);
  const auto events = watch_all(*stub, submit_ok(*stub, r));
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(final_state(events).state(), v1::FAILED);
  EXPECT_LT(final_state(events).points_finished(), 20u);
  bool named = false;
  for (const auto& e : events)
    if (e.has_failed() && e.failed().point() == -1) named = e.failed().reason().find("time budget") != std::string::npos;
  EXPECT_TRUE(named);
}

// A client that gave up while its submission was being validated must not have its job queued
// afterwards: here the deadline passes while the single point's mesh is being loaded and built.
TEST(ServiceJobs, ASubmissionWhoseClientGaveUpIsNotQueued) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  auto ctx = context_with_deadline(0.5);
  v1::SubmitSweepResponse response;
  const grpc::Status s = stub->SubmitSweep(ctx.get(), heavy_request(400, {"1"}), &response);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << s.error_message();
  // The server goes on until its next check; then the job is either queued or gone.
  int listed = 0;
  bool folder_gone = false;
  for (int i = 0; i < 1200 && listed == 0 && !folder_gone; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    auto list_ctx = context_with_deadline();
    v1::ListJobsResponse list;
    ASSERT_TRUE(stub->ListJobs(list_ctx.get(), {}, &list).ok());
    listed = list.jobs_size();
    folder_gone = std::filesystem::is_empty(dir.path);
  }
  EXPECT_EQ(listed, 0) << "the job of a client that had given up was queued";
  EXPECT_TRUE(folder_gone) << "its upload is still on disk";
}

TEST(ServiceJobs, ClientDeadlineEndsTheWatchNotTheJob) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  const std::string id = submit_ok(*stub, slow_request(2));
  grpc::Status status;
  watch_all(*stub, id, &status, 0.3);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  // The job is still there and still running (or queued).
  auto ctx = context_with_deadline();
  v1::ListJobsResponse list;
  ASSERT_TRUE(stub->ListJobs(ctx.get(), {}, &list).ok());
  ASSERT_EQ(list.jobs_size(), 1);
  EXPECT_TRUE(list.jobs(0).state() == v1::RUNNING || list.jobs(0).state() == v1::QUEUED);
  EXPECT_EQ(cancel(*stub, id), v1::CANCELLED);
}

}  // namespace
}  // namespace spectra::service::test
