#pragma once
// The limits one request may ask of the server. Each is a `spectra serve` flag (named in
// `flag`), and a request over it is refused with RESOURCE_EXHAUSTED naming that flag.
#include <cstdint>

#include "spectra/scene/input_limits.h"

namespace spectra::service {

struct ServiceLimits {
  uint32_t max_resolution = 4096;            // --max-resolution: pixels per film side
  uint32_t max_spp = 65536;                  // --max-spp: samples per pixel
  uint32_t max_points = 1024;                // --max-points: points per sweep
  uint64_t max_request_bytes = 64ull << 20;  // --max-request-bytes: scene + assets of one request
  uint32_t max_queued_jobs = 16;             // --max-queued-jobs: jobs queued or running at once
  // --max-upload-files: files and folders one request creates in its upload folder. Each takes
  // a block of disk however small, so this and --max-request-bytes bound the upload's disk use.
  uint32_t max_upload_files = 4096;
  // --max-parse-seconds: loading and building every point's scene to validate a submission.
  // Checked between one load or build and the next (the core cannot stop one half-way).
  double max_parse_seconds = 300;
  // --max-sweep-film-bytes: the films of a sweep rendered in one pass, one per point, together
  // (one_pass_film_bytes each). A job over it fails before rendering, naming the flag.
  uint64_t max_sweep_film_bytes = uint64_t(4) << 30;
  // What loading one point's scene may cost (input_limit_flags.h names the flag of each field):
  // the core's defaults, but a job's memory budget (--max-job-memory-bytes) of 2 GiB.
  InputLimits input = [] {
    InputLimits l;
    l.max_scene_bytes = uint64_t(2) << 30;
    return l;
  }();
};

}  // namespace spectra::service
