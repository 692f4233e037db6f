#pragma once
// An in-process render server on a loopback port picked by the system, with its results in a
// fresh temporary folder, and a client stub; plus helpers that watch a job to its end and fetch
// a result in chunks. Shared by the tests/service suites.
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "client_sha256.h"
#include "server/render_server.h"
#include "spectra/v1/render.grpc.pb.h"

namespace spectra::service::test {

namespace v1 = spectra::v1;

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string data_path(const std::string& name) { return std::string(SPECTRA_TEST_DATA_DIR) + "/service/" + name; }

// A unique empty folder under the system temp folder, removed by the destructor.
struct TempDir {
  std::string path;
  TempDir() {
    std::random_device rd;
    path = (std::filesystem::temp_directory_path() / ("spectra_service_test_" + std::to_string(rd()) + std::to_string(rd())))
               .string();
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

using spectra::test::client_sha256;

class TestServer {
 public:
  explicit TestServer(const std::string& results_dir, ServerOptions options = {}) {
    options.listen = "127.0.0.1:0";
    options.jobs.results_dir = results_dir;
    if (options.jobs.threads == 0) options.jobs.threads = 2;
    server_ = std::make_unique<RenderServer>(options);
    server_->start();
    address_ = "127.0.0.1:" + std::to_string(server_->port());
  }
  ~TestServer() { server_->shutdown(); }

  std::unique_ptr<v1::RenderService::Stub> client() const {
    return v1::RenderService::NewStub(grpc::CreateChannel(address_, grpc::InsecureChannelCredentials()));
  }
  const std::string& address() const { return address_; }
  RenderServer& server() { return *server_; }
  void shutdown() { server_->shutdown(); }

 private:
  std::unique_ptr<RenderServer> server_;
  std::string address_;
};

// The light-temperature sweep scene with its mesh asset.
inline v1::SubmitSweepRequest temperature_request(const std::vector<std::string>& temperatures_K) {
  v1::SubmitSweepRequest r;
  r.set_scene_xml(read_text(data_path("temperature_box.xml")));
  r.set_scene_name("temperature_box.xml");
  v1::Asset* mesh = r.add_assets();
  mesh->set_name("meshes/cube.obj");
  mesh->set_data(read_text(data_path("meshes/cube.obj")));
  if (!temperatures_K.empty()) {
    v1::SweepAxis* axis = r.mutable_sweep()->add_axes();
    axis->set_parameter("temperature");
    for (const std::string& t : temperatures_K) axis->mutable_list()->add_values(t);
  }
  return r;
}

inline std::unique_ptr<grpc::ClientContext> context_with_deadline(double seconds = 60) {
  auto ctx = std::make_unique<grpc::ClientContext>();
  ctx->set_deadline(std::chrono::system_clock::now() +
                    std::chrono::milliseconds(int64_t(seconds * 1000)));
  return ctx;
}

inline std::string submit_ok(v1::RenderService::Stub& stub, const v1::SubmitSweepRequest& r) {
  auto ctx = context_with_deadline();
  v1::SubmitSweepResponse response;
  const grpc::Status s = stub.SubmitSweep(ctx.get(), r, &response);
  EXPECT_TRUE(s.ok()) << s.error_code() << ": " << s.error_message();
  return response.job_id();
}

// Every event of a job until the stream ends.
inline std::vector<v1::JobEvent> watch_all(v1::RenderService::Stub& stub, const std::string& job_id,
                                           grpc::Status* status = nullptr, double deadline_s = 120) {
  auto ctx = context_with_deadline(deadline_s);
  v1::WatchJobRequest request;
  request.set_job_id(job_id);
  auto reader = stub.WatchJob(ctx.get(), request);
  std::vector<v1::JobEvent> events;
  v1::JobEvent e;
  while (reader->Read(&e)) events.push_back(e);
  const grpc::Status s = reader->Finish();
  if (status) *status = s;
  else EXPECT_TRUE(s.ok()) << s.error_message();
  return events;
}

inline v1::Done final_state(const std::vector<v1::JobEvent>& events) {
  return !events.empty() && events.back().has_done() ? events.back().done() : v1::Done{};
}

struct Fetched {
  std::string bytes;
  std::vector<v1::ResultChunk> chunks;  // without their data
  grpc::Status status;
};

inline Fetched fetch(v1::RenderService::Stub& stub, const std::string& job_id, uint32_t point,
                     v1::OutputKind kind = v1::RGB_EXR, uint64_t offset = 0, uint32_t chunk_size = 0) {
  auto ctx = context_with_deadline();
  v1::GetResultRequest request;
  request.set_job_id(job_id);
  request.set_point(point);
  request.set_kind(kind);
  request.set_offset(offset);
  request.set_chunk_size(chunk_size);
  auto reader = stub.GetResult(ctx.get(), request);
  Fetched f;
  v1::ResultChunk chunk;
  while (reader->Read(&chunk)) {
    f.bytes += chunk.data();
    chunk.clear_data();
    f.chunks.push_back(chunk);
  }
  f.status = reader->Finish();
  return f;
}

}  // namespace spectra::service::test
