#include "result_fetch.h"

#include <chrono>
#include <cstdio>
#include <thread>

#include "server/sha256.h"

namespace spectra::cli {

namespace v1 = spectra::v1;

uint64_t fetch_result(v1::RenderService::StubInterface& stub,
                      const std::function<std::unique_ptr<grpc::ClientContext>()>& context,
                      const std::string& job_id, uint32_t point, const v1::ResultFile& expected,
                      const std::function<void(const std::string&)>& sink,
                      const FetchOptions& options) {
  const std::string what = "GetResult of " + expected.name();
  service::Sha256 sha;
  uint64_t received = 0;
  int retries = 0;
  while (true) {
    auto ctx = context();
    v1::GetResultRequest req;
    req.set_job_id(job_id);
    req.set_point(point);
    req.set_kind(expected.kind());
    req.set_offset(received);
    req.set_chunk_size(options.chunk_size);
    auto reader = stub.GetResult(ctx.get(), req);
    v1::ResultChunk chunk;
    while (reader->Read(&chunk)) {
      if (options.interrupted && *options.interrupted) {
        ctx->TryCancel();
        reader->Finish();
        throw ResultRpcError(grpc::Status(grpc::StatusCode::CANCELLED, "interrupted"),
                             "interrupted while fetching " + expected.name());
      }
      if (chunk.offset() != received)
        throw ResultIntegrityError(what + ": a chunk at offset " + std::to_string(chunk.offset()) +
                                   ", expected " + std::to_string(received));
      if (chunk.total_size() != expected.size() || chunk.sha256() != expected.sha256())
        throw ResultIntegrityError(what + ": the chunks announce size " +
                                   std::to_string(chunk.total_size()) + " and sha256 " +
                                   chunk.sha256() + ", the job's event " +
                                   std::to_string(expected.size()) + " and " + expected.sha256());
      received += chunk.data().size();
      if (received > expected.size())
        throw ResultIntegrityError(what + ": more bytes than the announced " +
                                   std::to_string(expected.size()));
      sha.update(chunk.data());
      sink(chunk.data());
      if (!chunk.data().empty()) retries = 0;  // progress: the next break gets fresh retries
    }
    const grpc::Status s = reader->Finish();
    if (s.ok() && received == expected.size()) break;
    // A stream that ended early or broke in transit resumes from `received`; anything else
    // (NOT_FOUND, a bad token, a deadline) is final.
    if ((s.ok() || s.error_code() == grpc::StatusCode::UNAVAILABLE) && retries < options.max_retries) {
      std::this_thread::sleep_for(std::chrono::milliseconds(options.retry_delay_ms << retries));
      ++retries;
      continue;
    }
    if (s.ok())
      throw ResultIntegrityError(what + ": the stream ended at " + std::to_string(received) + " of " +
                                 std::to_string(expected.size()) + " bytes");
    throw ResultRpcError(s, what + " failed: " + s.error_message());
  }
  const std::string got = sha.hex();
  if (got != expected.sha256())
    throw ResultIntegrityError(what + ": sha256 " + got + " differs from the server's " + expected.sha256());
  return received;
}

}  // namespace spectra::cli
