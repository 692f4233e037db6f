// Tests for the result download of `spectra submit` (service/cli/result_fetch.h) against a fake
// RenderService on a loopback port whose GetResult misbehaves on purpose: a stream that breaks
// mid-file must resume at the received offset and reassemble the exact bytes; corrupted or
// misplaced chunks and final errors must be reported, never written as a good file. The expected
// hash is OpenSSL's one-shot EVP_Digest of the original bytes.
#include "result_fetch.h"

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <mutex>
#include <random>
#include <vector>

#include "client_sha256.h"

namespace spectra::cli {
namespace {

namespace v1 = spectra::v1;

enum class Mode { Breaks, EndsEarly, Corrupts, Gap, NotFound, AlwaysUnavailable };

class FakeService final : public v1::RenderService::Service {
 public:
  FakeService(std::string file, Mode mode) : file_(std::move(file)), sha_(test::client_sha256(file_)), mode_(mode) {}

  grpc::Status GetResult(grpc::ServerContext*, const v1::GetResultRequest* req,
                         grpc::ServerWriter<v1::ResultChunk>* writer) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      offsets_.push_back(req->offset());
    }
    if (mode_ == Mode::NotFound) return {grpc::StatusCode::NOT_FOUND, "no such job"};
    if (mode_ == Mode::AlwaysUnavailable) return {grpc::StatusCode::UNAVAILABLE, "going away"};
    constexpr size_t kChunk = 64 << 10;
    int sent = 0;
    for (size_t at = size_t(req->offset()); at < file_.size(); at += kChunk) {
      v1::ResultChunk c;
      c.set_offset(at);
      c.set_total_size(file_.size());
      c.set_sha256(sha_);
      std::string data = file_.substr(at, kChunk);
      if (mode_ == Mode::Corrupts && sent == 1) data[7] ^= 0x20;
      if (mode_ == Mode::Gap && sent == 1) c.set_offset(at + 1);
      c.set_data(data);
      writer->Write(c);
      ++sent;
      // The first call breaks after two chunks; EndsEarly ends every call after one chunk.
      if (mode_ == Mode::Breaks && req->offset() == 0 && sent == 2)
        return {grpc::StatusCode::UNAVAILABLE, "connection reset"};
      if (mode_ == Mode::EndsEarly && sent == 1) return grpc::Status::OK;
    }
    return grpc::Status::OK;
  }

  std::vector<uint64_t> offsets() {
    std::lock_guard<std::mutex> lock(mutex_);
    return offsets_;
  }
  const std::string& sha() const { return sha_; }

 private:
  std::string file_, sha_;
  Mode mode_;
  std::mutex mutex_;
  std::vector<uint64_t> offsets_;
};

std::string random_bytes(size_t n) {
  std::mt19937 rng(1234);
  std::string s(n, '\0');
  for (char& c : s) c = char(rng() & 0xff);
  return s;
}

struct Harness {
  explicit Harness(Mode mode, size_t size = 300000) : file(random_bytes(size)), service(file, mode) {
    grpc::ServerBuilder b;
    int port = 0;
    b.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
    b.RegisterService(&service);
    server = b.BuildAndStart();
    stub = v1::RenderService::NewStub(
        grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()));
    expected.set_kind(v1::RGB_EXR);
    expected.set_name("point_0000.exr");
    expected.set_size(file.size());
    expected.set_sha256(service.sha());
  }
  ~Harness() { server->Shutdown(); }

  uint64_t fetch(std::string* out) {
    FetchOptions options;
    options.retry_delay_ms = 1;
    return fetch_result(*stub, [] {
      auto ctx = std::make_unique<grpc::ClientContext>();
      ctx->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
      return ctx;
    }, "job-1", 0, expected, [out](const std::string& b) { *out += b; }, options);
  }

  std::string file;
  FakeService service;
  std::unique_ptr<grpc::Server> server;
  std::unique_ptr<v1::RenderService::Stub> stub;
  v1::ResultFile expected;
};

TEST(ResultFetch, BrokenStreamResumesAtTheReceivedOffset) {
  Harness h(Mode::Breaks);
  std::string got;
  EXPECT_EQ(h.fetch(&got), h.file.size());
  EXPECT_EQ(got, h.file);
  EXPECT_EQ(h.service.offsets(), (std::vector<uint64_t>{0, 2 * 65536}));
}

TEST(ResultFetch, StreamsThatEndEarlyAreResumedUntilComplete) {
  Harness h(Mode::EndsEarly);
  std::string got;
  h.fetch(&got);
  EXPECT_EQ(got, h.file);
  // 300000 bytes in 64 KiB chunks: 5 calls, one chunk each.
  EXPECT_EQ(h.service.offsets(), (std::vector<uint64_t>{0, 65536, 131072, 196608, 262144}));
}

TEST(ResultFetch, EmptyFileArrivesWithItsHash) {
  Harness h(Mode::Breaks, 0);
  std::string got;
  EXPECT_EQ(h.fetch(&got), 0u);
  EXPECT_EQ(got, "");
}

TEST(ResultFetch, CorruptedBytesFailTheHash) {
  Harness h(Mode::Corrupts);
  std::string got;
  try {
    h.fetch(&got);
    FAIL() << "corrupted file accepted";
  } catch (const ResultIntegrityError& e) {
    EXPECT_NE(std::string(e.what()).find("sha256"), std::string::npos) << e.what();
  }
}

TEST(ResultFetch, ChunkAtTheWrongOffsetIsRejected) {
  Harness h(Mode::Gap);
  std::string got;
  try {
    h.fetch(&got);
    FAIL() << "gap accepted";
  } catch (const ResultIntegrityError& e) {
    EXPECT_NE(std::string(e.what()).find("offset 65537"), std::string::npos) << e.what();
  }
  EXPECT_EQ(got.size(), 65536u);  // nothing after the bad chunk reached the sink
}

TEST(ResultFetch, AnnouncedSizeMustMatchTheEvent) {
  Harness h(Mode::Breaks);
  h.expected.set_size(h.file.size() + 1);
  std::string got;
  EXPECT_THROW(h.fetch(&got), ResultIntegrityError);
}

TEST(ResultFetch, FinalErrorsAreNotRetried) {
  Harness h(Mode::NotFound);
  std::string got;
  try {
    h.fetch(&got);
    FAIL() << "no error";
  } catch (const ResultRpcError& e) {
    EXPECT_EQ(e.status.error_code(), grpc::StatusCode::NOT_FOUND);
    EXPECT_NE(std::string(e.what()).find("no such job"), std::string::npos) << e.what();
  }
  EXPECT_EQ(h.service.offsets().size(), 1u);
}

TEST(ResultFetch, UnavailableGivesUpAfterTheRetries) {
  Harness h(Mode::AlwaysUnavailable);
  std::string got;
  try {
    h.fetch(&got);
    FAIL() << "no error";
  } catch (const ResultRpcError& e) {
    EXPECT_EQ(e.status.error_code(), grpc::StatusCode::UNAVAILABLE);
  }
  EXPECT_EQ(h.service.offsets().size(), 1u + size_t(FetchOptions{}.max_retries));
}

}  // namespace
}  // namespace spectra::cli
