#pragma once
// Fetching one result file of a render job (spectra.v1 GetResult) the way `spectra submit` does:
// chunk by chunk into a sink, resuming at the bytes already received when the stream breaks
// (google.bytestream-style reads), and checking the size and SHA-256 announced in the job's
// PointFinished event before the caller gives the file its name.
#include <grpcpp/grpcpp.h>

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "spectra/v1/render.grpc.pb.h"

namespace spectra::cli {

// The file did not arrive intact: a gap or overlap in chunk offsets, more bytes than announced,
// a different size or hash in a chunk than in the event, or a final SHA-256 that differs.
struct ResultIntegrityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A call that failed for good (after the retries), with the server's status.
struct ResultRpcError : std::runtime_error {
  ResultRpcError(const grpc::Status& s, const std::string& what)
      : std::runtime_error(what), status(s) {}
  grpc::Status status;
};

struct FetchOptions {
  int max_retries = 5;        // consecutive broken streams (UNAVAILABLE, or an early end)
  int retry_delay_ms = 100;   // doubled after each retry
  uint32_t chunk_size = 0;    // requested; 0: the server's (at most 1 MiB)
  const std::atomic<bool>* interrupted = nullptr;  // checked per chunk; throws when set
};

// Streams file `expected.kind()` of `point` into `sink`, chunk by chunk in order. `context`
// makes the context of each call (credentials, deadline). Returns the bytes received.
uint64_t fetch_result(spectra::v1::RenderService::StubInterface& stub,
                      const std::function<std::unique_ptr<grpc::ClientContext>()>& context,
                      const std::string& job_id, uint32_t point,
                      const spectra::v1::ResultFile& expected,
                      const std::function<void(const std::string&)>& sink,
                      const FetchOptions& options = {});

}  // namespace spectra::cli
