// The render service with the `sppm` integrator, whose whole image is one call (it makes its
// iterations itself): a job's time budget and CancelJob stop it inside its passes, well before
// the point's work is done, and a short job succeeds with an image.
#include <string>

#include "service_fixture.h"

namespace spectra::service::test {
namespace {

// A camera inside an emitting diffuse sphere, rendered by sppm: `iterations` of `photons` on
// 32 × 32 pixels (4 camera tiles and photons / 1024 photon blocks an iteration).
v1::SubmitSweepRequest sppm_request(int iterations, int photons) {
  v1::SubmitSweepRequest r;
  r.set_scene_name("sppm_enclosure.xml");
  r.set_scene_xml(R"(<scene version="3.0.0">
  <integrator type="sppm"><integer name="photons_per_iteration" value=")" + std::to_string(photons) + R"("/>
    <integer name="iterations" value=")" + std::to_string(iterations) + R"("/></integrator>
  <sensor type="perspective"><float name="fov" value="60"/>
    <transform name="to_world"><lookat origin="0, 0, 0" target="0, 0, 1" up="0, 1, 0"/></transform>
    <film type="hdrfilm"><integer name="width" value="32"/><integer name="height" value="32"/></film></sensor>
  <shape type="sphere"><boolean name="flip_normals" value="true"/>
    <bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf>
    <emitter type="area"><spectrum name="radiance" value="1"/></emitter></shape></scene>)");
  return r;
}

// The largest (done, total) of the point's progress events.
std::pair<uint32_t, uint32_t> progress_reached(const std::vector<v1::JobEvent>& events) {
  uint32_t done = 0, total = 0;
  for (const v1::JobEvent& e : events)
    if (e.has_tiles()) done = std::max(done, e.tiles().done()), total = e.tiles().total();
  return {done, total};
}

// Work far above the default --max-spp (3 iterations of 48,829 photon paths per pixel are
// 146,490 samples per pixel of work), allowed here so that only the time budget or CancelJob
// stops it.
ServerOptions generous_limits() {
  ServerOptions o;
  o.jobs.limits.max_spp = 1u << 24;
  return o;
}

TEST(ServiceSppm, TheTimeBudgetStopsARenderInsideItsPasses) {
  TempDir dir;
  TestServer server(dir.path, generous_limits());
  auto stub = server.client();
  // Each iteration is 50 million photons (48,829 blocks), minutes on two cores: a render that
  // looked at its cancellation only between iterations would finish the first, a third of the
  // progress.
  v1::SubmitSweepRequest r = sppm_request(3, 50000000);
  r.mutable_settings()->set_time_budget_seconds(0.3);
  const auto events = watch_all(*stub, submit_ok(*stub, r));
  EXPECT_EQ(final_state(events).state(), v1::FAILED);
  bool named = false;
  for (const auto& e : events)
    if (e.has_failed() && e.failed().point() == -1) named = e.failed().reason().find("time budget") != std::string::npos;
  EXPECT_TRUE(named);
  const auto [done, total] = progress_reached(events);
  EXPECT_EQ(total, 3u * (4 + 48829));
  EXPECT_LT(done, total / 20) << "the render went on after its budget";
}

TEST(ServiceSppm, CancelJobStopsARenderInsideItsPasses) {
  TempDir dir;
  TestServer server(dir.path, generous_limits());
  auto stub = server.client();
  const std::string id = submit_ok(*stub, sppm_request(3, 50000000));  // as above
  auto ctx = context_with_deadline();
  v1::WatchJobRequest w;
  w.set_job_id(id);
  auto reader = stub->WatchJob(ctx.get(), w);
  v1::JobEvent e;
  uint32_t total = 0;
  while (reader->Read(&e))
    if (e.has_tiles() && e.tiles().done() >= 3) {
      total = e.tiles().total();
      break;
    }
  ASSERT_EQ(total, 3u * (4 + 48829));
  auto cancel_ctx = context_with_deadline();
  v1::CancelJobRequest c;
  c.set_job_id(id);
  v1::CancelJobResponse response;
  ASSERT_TRUE(stub->CancelJob(cancel_ctx.get(), c, &response).ok());
  // The rest of the stream: the progress stops within a few blocks of photons, and the job ends cancelled.
  std::vector<v1::JobEvent> rest;
  while (reader->Read(&e)) rest.push_back(e);
  EXPECT_TRUE(reader->Finish().ok());
  ASSERT_FALSE(rest.empty());
  EXPECT_EQ(rest.back().done().state(), v1::CANCELLED);
  const auto [done, ignored] = progress_reached(rest);
  EXPECT_LT(done, total / 20) << "the render went on after its cancellation";
}

TEST(ServiceSppm, AShortRenderSucceedsWithAnImage) {
  TempDir dir;
  TestServer server(dir.path);
  auto stub = server.client();
  const std::string id = submit_ok(*stub, sppm_request(2, 100000));
  const auto events = watch_all(*stub, id);
  ASSERT_EQ(final_state(events).state(), v1::SUCCEEDED);
  const Fetched exr = fetch(*stub, id, 0);
  ASSERT_TRUE(exr.status.ok()) << exr.status.error_message();
  EXPECT_GT(exr.bytes.size(), 32u * 32 * 12);
}

}  // namespace
}  // namespace spectra::service::test
