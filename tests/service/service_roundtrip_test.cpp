// A light-temperature sweep through the service and back: events in order with ETAs, every
// result reassembled from chunks and checked against its size and SHA-256, reads resumed from an
// offset, and the images themselves checked against Planck: a hotter light is bluer.
#include <algorithm>
#include <filesystem>
#include <set>

#include "service_fixture.h"
#include "spectra/render/image.h"

namespace spectra::service::test {
namespace {

TEST(ServiceRoundTrip, TemperatureSweepEventsResultsAndHashes) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  v1::SubmitSweepRequest request = temperature_request({"2500", "4500", "9000"});
  request.mutable_settings()->add_outputs(v1::RGB_EXR);
  request.mutable_settings()->add_outputs(v1::PNG_PREVIEW);
  request.mutable_settings()->set_seed(7);
  request.set_label("roundtrip");
  const std::string id = submit_ok(*stub, request);
  ASSERT_FALSE(id.empty());

  const std::vector<v1::JobEvent> events = watch_all(*stub, id);
  ASSERT_GE(events.size(), 8u);
  EXPECT_TRUE(events.front().has_queued());
  EXPECT_EQ(events.front().queued().points(), 3u);
  EXPECT_EQ(final_state(events).state(), v1::SUCCEEDED);
  EXPECT_EQ(final_state(events).points_finished(), 3u);
  // Sequence numbers increase; points start in order, each before its tiles and its finish.
  std::vector<uint32_t> started, finished;
  for (size_t i = 1; i < events.size(); ++i) EXPECT_GT(events[i].sequence(), events[i - 1].sequence());
  bool saw_tiles = false;
  for (const v1::JobEvent& e : events) {
    EXPECT_EQ(e.job_id(), id);
    if (e.has_point_started()) started.push_back(e.point_started().point());
    if (e.has_tiles()) {
      saw_tiles = true;
      EXPECT_LE(e.tiles().done(), e.tiles().total());
      EXPECT_GT(e.tiles().total(), 0u);
    }
    if (e.has_point_finished()) {
      finished.push_back(e.point_finished().point());
      EXPECT_EQ(e.point_finished().files_size(), 2);
    }
    EXPECT_FALSE(e.has_failed()) << e.failed().reason();
  }
  EXPECT_TRUE(saw_tiles);
  EXPECT_EQ(started, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(finished, (std::vector<uint32_t>{0, 1, 2}));
  // After a point has finished the job has a rate, so the ETA is known; at the end it is zero.
  for (const v1::JobEvent& e : events)
    if (e.has_point_finished()) EXPECT_GE(e.eta_seconds(), 0);
  EXPECT_EQ(events.back().eta_seconds(), 0);
  // Points after the first change only the emitter: geometry and BVH are reused.
  for (const v1::JobEvent& e : events)
    if (e.has_point_finished()) EXPECT_EQ(e.point_finished().reused_geometry(), e.point_finished().point() > 0);

  double blue_over_red_before = 0;
  for (const v1::JobEvent& e : events) {
    if (!e.has_point_finished()) continue;
    const uint32_t point = e.point_finished().point();
    for (const v1::ResultFile& file : e.point_finished().files()) {
      // Small chunks, so that the file arrives in many pieces.
      const Fetched f = fetch(*stub, id, point, file.kind(), 0, 1000);
      ASSERT_TRUE(f.status.ok()) << f.status.error_message();
      EXPECT_EQ(f.bytes.size(), file.size());
      EXPECT_EQ(client_sha256(f.bytes), file.sha256());
      EXPECT_GT(f.chunks.size(), 1u);
      uint64_t expected_offset = 0;
      for (const v1::ResultChunk& c : f.chunks) {
        EXPECT_EQ(c.offset(), expected_offset);
        EXPECT_EQ(c.total_size(), file.size());
        EXPECT_EQ(c.sha256(), file.sha256());
        expected_offset = c.offset() + std::min<uint64_t>(1000, file.size() - c.offset());
      }
      // Resume from the middle: the tail matches the whole file's tail.
      const uint64_t half = file.size() / 2;
      const Fetched tail = fetch(*stub, id, point, file.kind(), half);
      ASSERT_TRUE(tail.status.ok());
      EXPECT_EQ(tail.bytes, f.bytes.substr(half));
      ASSERT_FALSE(tail.chunks.empty());
      EXPECT_EQ(tail.chunks.front().offset(), half);
      // The bytes are the file on disk.
      EXPECT_EQ(f.bytes, read_text(dir.path + "/" + id + "/" + file.name()));
    }
    // Planck: at constant luminance, the blue/red ratio of the light grows with temperature.
    const RgbImage img = read_exr(dir.path + "/" + id + "/" + e.point_finished().files(0).name());
    double r = 0, b = 0;
    for (int i = 0; i < img.width * img.height; ++i) r += img.pixels[3 * i], b += img.pixels[3 * i + 2];
    ASSERT_GT(r, 0);
    EXPECT_GT(b / r, blue_over_red_before) << "point " << point;
    blue_over_red_before = b / r;
    EXPECT_EQ(img.width, 24);
    EXPECT_EQ(img.height, 16);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path + "/" + id + "/manifest.json.tmp"));

  // ListJobs reports the job with its files.
  auto ctx = context_with_deadline();
  v1::ListJobsResponse list;
  ASSERT_TRUE(stub->ListJobs(ctx.get(), v1::ListJobsRequest{}, &list).ok());
  ASSERT_EQ(list.jobs_size(), 1);
  EXPECT_EQ(list.jobs(0).job_id(), id);
  EXPECT_EQ(list.jobs(0).label(), "roundtrip");
  EXPECT_EQ(list.jobs(0).state(), v1::SUCCEEDED);
  EXPECT_EQ(list.jobs(0).points_size(), 3);

  // Past the end and unknown points are refused with their own codes.
  EXPECT_EQ(fetch(*stub, id, 0, v1::RGB_EXR, 1ull << 40).status.error_code(), grpc::StatusCode::OUT_OF_RANGE);
  EXPECT_EQ(fetch(*stub, id, 9).status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(fetch(*stub, id, 0, v1::SPECTRAL_EXR).status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(fetch(*stub, "job-nonexistent", 0).status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(fetch(*stub, "../etc", 0).status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
}

TEST(ServiceRoundTrip, LargeSpectralResultComesInChunksOfAtMostOneMebibyte) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  v1::SubmitSweepRequest request = temperature_request({});
  request.mutable_settings()->set_spp(1);
  request.mutable_settings()->mutable_resolution()->set_width(256);
  request.mutable_settings()->mutable_resolution()->set_height(192);
  request.mutable_settings()->add_outputs(v1::SPECTRAL_EXR);
  request.mutable_settings()->set_spectral_bins(300);  // 256*192*300 floats, compressed to a few MiB
  const std::string id = submit_ok(*stub, request);
  const auto events = watch_all(*stub, id);
  ASSERT_EQ(final_state(events).state(), v1::SUCCEEDED);
  v1::ResultFile file;
  for (const auto& e : events)
    if (e.has_point_finished()) file = e.point_finished().files(0);
  ASSERT_GT(file.size(), 2u << 20);
  const Fetched f = fetch(*stub, id, 0, v1::SPECTRAL_EXR, 0, 64u << 20);  // asks for more than allowed
  ASSERT_TRUE(f.status.ok()) << f.status.error_message();
  EXPECT_EQ(client_sha256(f.bytes), file.sha256());
  EXPECT_GE(f.chunks.size(), 3u);
  for (size_t i = 0; i + 1 < f.chunks.size(); ++i) EXPECT_EQ(f.chunks[i + 1].offset() - f.chunks[i].offset(), 1u << 20);
  const ExrChannels channels = read_exr_channels(dir.path + "/" + id + "/" + file.name());
  EXPECT_EQ(channels.width, 256);
  EXPECT_EQ(channels.height, 192);
}

TEST(ServiceRoundTrip, RangeGridAndZipExpandToTheRightPoints) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  v1::SubmitSweepRequest request = temperature_request({});
  v1::SweepAxis* t = request.mutable_sweep()->add_axes();
  t->set_parameter("temperature");
  t->mutable_range()->set_start(3000);
  t->mutable_range()->set_stop(5000);
  t->mutable_range()->set_step(1000);
  v1::SweepAxis* r = request.mutable_sweep()->add_axes();
  r->set_parameter("radius");
  r->mutable_list()->add_values("0.3");
  r->mutable_list()->add_values("0.6");
  auto ctx = context_with_deadline();
  v1::SubmitSweepResponse response;
  ASSERT_TRUE(stub->SubmitSweep(ctx.get(), request, &response).ok());
  EXPECT_EQ(response.points(), 6u);  // grid: 3 temperatures x 2 radii
  const auto events = watch_all(*stub, response.job_id());
  std::vector<std::string> seen;
  for (const auto& e : events)
    if (e.has_point_finished()) {
      const auto& p = e.point_finished().parameters();
      seen.push_back(p.at("temperature") + "/" + p.at("radius"));
      // The radius changes geometry: a point reuses only when its radius equals the previous one.
    }
  EXPECT_EQ(seen, (std::vector<std::string>{"3000/0.3", "3000/0.6", "4000/0.3", "4000/0.6", "5000/0.3", "5000/0.6"}));
  for (const auto& e : events)
    if (e.has_point_finished()) EXPECT_FALSE(e.point_finished().reused_geometry());

  request.mutable_sweep()->set_combine(v1::ZIP);
  request.mutable_sweep()->mutable_axes(1)->mutable_list()->add_values("0.4");
  auto ctx2 = context_with_deadline();
  ASSERT_TRUE(stub->SubmitSweep(ctx2.get(), request, &response).ok());
  EXPECT_EQ(response.points(), 3u);  // zip: i-th of each
  seen.clear();
  for (const auto& e : watch_all(*stub, response.job_id()))
    if (e.has_point_finished())
      seen.push_back(e.point_finished().parameters().at("temperature") + "/" + e.point_finished().parameters().at("radius"));
  EXPECT_EQ(seen, (std::vector<std::string>{"3000/0.3", "4000/0.6", "5000/0.4"}));
}

}  // namespace
}  // namespace spectra::service::test
