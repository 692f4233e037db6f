// `spectra serve`: the gRPC render job service (service/server), with one log line per job event
// on stdout, until SIGINT or SIGTERM. On a signal it stops taking jobs, cancels running points
// within a tile wave, records unfinished jobs as INTERRUPTED (finished results are already on
// disk) and exits 0. A scene being loaded or built (for a point, or to validate a submission)
// cannot be stopped half-way by the core: after kStopGrace the server exits without it.
#include <pthread.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <future>
#include <mutex>
#include <stdexcept>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "server/input_limit_flags.h"
#include "server/job_log_line.h"
#include "server/log_safe.h"
#include "server/release_memory.h"
#include "server/render_server.h"

namespace spectra::cli {

namespace {

// How long a stopping server waits, once every job is recorded, for its runners and calls.
constexpr std::chrono::seconds kStopGrace{1};

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

int serve_command(int argc, char** argv) {
  service::bound_malloc_arenas();  // before any thread starts
  ArgReader args(argc, argv, 2);
  service::ServerOptions options;
  options.jobs.results_dir = "results";
  service::ServiceLimits& limits = options.jobs.limits;
  while (!args.done()) {
    const std::string a = args.next();
    if (a == "--listen") options.listen = args.value_of(a);
    else if (a == "--results") options.jobs.results_dir = args.value_of(a);
    else if (a == "-t" || a == "--threads") options.jobs.threads = int(parse_integer(a, args.value_of(a), 1, 4096));
    else if (a == "--parallel-points") options.jobs.parallel_points = int(parse_integer(a, args.value_of(a), 1, 64));
    else if (a == "--token-file") options.token_file = args.value_of(a);
    else if (a == "--tls-cert") options.tls_cert = args.value_of(a);
    else if (a == "--tls-key") options.tls_key = args.value_of(a);
    else if (a == "--max-resolution") limits.max_resolution = uint32_t(parse_integer(a, args.value_of(a), 1, 16384));
    else if (a == "--max-spp") limits.max_spp = uint32_t(parse_integer(a, args.value_of(a), 1, 1 << 24));
    else if (a == "--max-points") limits.max_points = uint32_t(parse_integer(a, args.value_of(a), 1, 1 << 20));
    else if (a == "--max-request-bytes") limits.max_request_bytes = uint64_t(parse_integer(a, args.value_of(a), 1024, 1LL << 31));
    else if (a == "--max-queued-jobs") limits.max_queued_jobs = uint32_t(parse_integer(a, args.value_of(a), 1, 1 << 16));
    else if (a == "--max-upload-files") limits.max_upload_files = uint32_t(parse_integer(a, args.value_of(a), 1, 1 << 24));
    else if (a == "--max-sweep-film-bytes")
      limits.max_sweep_film_bytes = uint64_t(parse_integer(a, args.value_of(a), 1 << 20, 1LL << 50));
    else if (a == "--max-parse-seconds") limits.max_parse_seconds = parse_number(a, args.value_of(a), 0, 86400);
    else if (const service::InputLimitFlag* f = service::find_input_limit_flag(a))
      f->set(limits.input, parse_integer(a, args.value_of(a), f->min, f->max));
    else throw UsageError("unknown option '" + a + "'");
  }
  std::mutex log_mutex;
  options.jobs.log = [&log_mutex](const spectra::v1::JobEvent& e, const std::string& label) {
    const std::string line = utc_now() + " " + service::job_log_line(e, label);
    std::lock_guard<std::mutex> lock(log_mutex);
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };

  // Under a file size limit (ulimit -f) a write past it raises SIGXFSZ, which ends the process:
  // ignored, the write fails with EFBIG and only the job that made it fails (service_fault_test).
  signal(SIGXFSZ, SIG_IGN);

  // Signals go to the sigwait below: blocked here, before any thread starts, so every gRPC and
  // TBB thread inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  std::unique_ptr<service::RenderServer> server;
  try {
    server = std::make_unique<service::RenderServer>(options);
    server->start();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "spectra serve: %s\n", service::log_safe(e.what()).c_str());
    return 2;
  }
  const auto jobs = server->jobs().list();
  std::printf("%s spectra serve: listening on %s (port %d), results in %s, %zu jobs on record\n", utc_now().c_str(),
              service::log_safe(server->address()).c_str(), server->port(),
              service::log_safe(server->jobs().store().root()).c_str(), jobs.size());
  std::fflush(stdout);

  int sig = 0;
  sigwait(&signals, &sig);
  std::printf("%s spectra serve: %s, shutting down\n", utc_now().c_str(), sig == SIGINT ? "SIGINT" : "SIGTERM");
  std::fflush(stdout);
  server->jobs().stop();  // every job is on disk from here on
  auto stopped = std::async(std::launch::async, [&server] {
    server->shutdown();
    server.reset();
  });
  if (stopped.wait_for(kStopGrace) == std::future_status::timeout) {
    // A runner or a submission is inside a scene load or build. Nothing of it is recorded, so
    // nothing is lost by not waiting; the next start finds every job as it was left.
    std::printf("%s spectra serve: stopped (a scene build in progress was abandoned)\n", utc_now().c_str());
    std::fflush(stdout);
    std::_Exit(0);
  }
  stopped.get();
  std::printf("%s spectra serve: stopped\n", utc_now().c_str());
  return 0;
}

}  // namespace spectra::cli
