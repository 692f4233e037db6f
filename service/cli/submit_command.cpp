// `spectra submit --server HOST:PORT SCENE.xml [--sweep ...]... [--spp N] -o DIR`: the client of
// the render job service (proto/spectra/v1/render.proto).
//
//  1. Uploads the scene text and every file it references (scene_assets.h) with the sweep.
//  2. Follows the job's WatchJob stream with a progress bar; a broken stream is reopened (the
//     server replays every event, and those already seen are skipped by sequence number).
//  3. Fetches each finished point's EXR and PNG preview with GetResult in chunks, resuming from
//     the bytes already received when a stream breaks, and checks size and SHA-256 against the
//     PointFinished event before a file takes its final name (result_fetch.h).
//  4. Writes DIR/<parameters>.exr per point (manifest.h names them), DIR/manifest.json and
//     DIR/contact_sheet.png (contact_sheet.h).
//
// Exit codes: 0 when every point was written; 2 for bad input, ours (usage, a scene file outside
// its folder) or the server's (INVALID_ARGUMENT, RESOURCE_EXHAUSTED, UNAUTHENTICATED: the
// server's message is printed); 1 when the server cannot be reached, the job fails or is
// cancelled, or a result does not arrive intact. A SIGINT or SIGTERM cancels the job (CancelJob)
// and exits 1.
#include <grpcpp/grpcpp.h>
#include <signal.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "cli_args.h"
#include "commands.h"
#include "contact_sheet.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "manifest.h"
#include "progress_bar.h"
#include "result_fetch.h"
#include "scene_assets.h"
#include "spectra/v1/render.grpc.pb.h"
#include "server/text_file.h"
#include "submit_sweep.h"
#include "sweep_request.h"
#include "sweep_summary.h"

namespace spectra::cli {

namespace {

namespace fs = std::filesystem;
namespace v1 = spectra::v1;
using Clock = std::chrono::system_clock;

constexpr int kMaxRetries = 5;           // per stream, for transient UNAVAILABLE breaks
constexpr size_t kAssetSweepSets = 64;   // parameter sets tried when collecting assets
constexpr double kConnectSeconds = 5;    // to reach the server and hear it is serving

struct Options : SweepRequest {
  std::string server, out_dir, token_file, tls_ca, label;
  double timeout_s = 0;  // 0: none
};

// Exit code 2 with the message (the server's, or ours).
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Exit code 1 with the message.
struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::atomic<bool> g_interrupted{false};
void on_signal(int) { g_interrupted = true; }

Options parse_options(int argc, char** argv) {
  ArgReader args(argc, argv, 2);
  Options o;
  while (!args.done()) {
    const std::string a = args.next();
    if (read_sweep_request_arg(a, args, o)) continue;
    if (a == "--server") o.server = args.value_of(a);
    else if (a == "--timeout") o.timeout_s = parse_number(a, args.value_of(a), 0.001, 1e7);
    else if (a == "--token-file") o.token_file = args.value_of(a);
    else if (a == "--tls-ca") o.tls_ca = args.value_of(a);
    else if (a == "--label") o.label = args.value_of(a);
    else if (a == "-o" || a == "--output") o.out_dir = args.value_of(a);
    else throw UsageError("unknown option '" + a + "'");
  }
  if (o.server.empty()) throw UsageError("no server given (--server HOST:PORT)");
  check_sweep_request(o);
  if (o.out_dir.empty()) throw UsageError("no output folder given (-o DIR)");
  return o;
}

v1::SubmitSweepRequest build_request(const Options& o) {
  v1::SubmitSweepRequest r;
  r.set_scene_xml(service::read_whole_file(o.scene, "scene file"));
  r.set_label(o.label.empty() ? fs::path(o.scene).filename().string() : o.label);
  SceneAssets assets;
  try {
    // Under --root the scene goes up at its path below the root, beside the files it reads.
    r.set_scene_name(upload_name(o.scene, o.root));
    assets = collect_scene_assets(o.scene, asset_override_sets(o.sweep, kAssetSweepSets), o.root);
  } catch (const AssetError& e) {
    throw BadInput(e.what());
  }
  // A scene that does not load here still goes up: the server's INVALID_ARGUMENT names the
  // problem (and is the authority on what it accepts).
  for (const SceneAsset& f : assets.files) {
    v1::Asset* a = r.add_assets();
    a->set_name(f.name);
    a->set_data(service::read_whole_file(f.path, "scene asset"));
  }
  *r.mutable_sweep() = sweep_message(o.sweep, o.zip);
  *r.mutable_settings() = render_settings(o);
  return r;
}

// What a failed call means for the user: bad input (exit 2) or not (exit 1).
[[noreturn]] void throw_status(const grpc::Status& s, const std::string& call, const Options& o) {
  std::string msg = s.error_message();
  // gRPC's own refusal of a message far over the server's size limit, before the server's
  // check could name the limit.
  if (s.error_code() == grpc::StatusCode::RESOURCE_EXHAUSTED && msg.rfind("Received message larger than max", 0) == 0)
    msg = "the scene and its assets are larger than the server accepts (its --max-request-bytes): " + msg;
  switch (s.error_code()) {
    case grpc::StatusCode::INVALID_ARGUMENT:
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
    case grpc::StatusCode::FAILED_PRECONDITION:
      throw BadInput("the server refused the job: " + msg);
    case grpc::StatusCode::UNAUTHENTICATED:
    case grpc::StatusCode::PERMISSION_DENIED:
      throw BadInput("the server refused the credentials: " + msg +
                     (o.token_file.empty() ? " (give --token-file)" : ""));
    case grpc::StatusCode::UNAVAILABLE:
      throw Failure("cannot reach the server at " + o.server + " (" + msg +
                    "); is `spectra serve` running there?");
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      throw Failure(call + ": deadline exceeded" + (o.timeout_s > 0 ? " (--timeout)" : ""));
    default:
      throw Failure(call + " failed: " + msg + " (gRPC code " + std::to_string(int(s.error_code())) + ")");
  }
}

class Client {
 public:
  explicit Client(const Options& o) : o_(o) {
    std::shared_ptr<grpc::ChannelCredentials> creds = grpc::InsecureChannelCredentials();
    if (!o.tls_ca.empty()) {
      grpc::SslCredentialsOptions ssl;
      ssl.pem_root_certs = service::read_whole_file(o.tls_ca, "TLS CA certificate");
      creds = grpc::SslCredentials(ssl);
    }
    if (!o.token_file.empty()) {
      token_ = service::trim_space(service::read_whole_file(o.token_file, "token file"));
      if (token_.empty()) throw BadInput("the token file '" + o.token_file + "' is empty");
    }
    grpc::ChannelArguments args;
    args.SetMaxReceiveMessageSize(4 << 20);  // chunks are at most 1 MiB
    args.SetMaxSendMessageSize(-1);          // the server enforces its own request limit
    channel_ = grpc::CreateCustomChannel(o.server, creds, args);
    stub_ = v1::RenderService::NewStub(channel_);
    start_ = Clock::now();
  }

  // Waits for a connection, then asks the standard health service (grpc.health.v1.Health/Check
  // for the whole server) whether it is SERVING.
  void connect() {
    const auto deadline = Clock::now() + std::chrono::milliseconds(int(kConnectSeconds * 1000));
    if (!channel_->WaitForConnected(deadline))
      throw Failure("cannot reach the server at " + o_.server + " within " +
                    std::to_string(int(kConnectSeconds)) + " s; is `spectra serve` running there?");
    const auto health = grpc::health::v1::Health::NewStub(channel_);
    auto ctx = context(kConnectSeconds);
    grpc::health::v1::HealthCheckRequest request;  // service "": the whole server
    grpc::health::v1::HealthCheckResponse response;
    const grpc::Status s = health->Check(ctx.get(), request, &response);
    if (!s.ok()) {
      // A server that checks bearer tokens in an interceptor can only cancel a health call
      // without one; SubmitSweep then names the problem (UNAUTHENTICATED, exit 2).
      if (s.error_code() == grpc::StatusCode::CANCELLED) return;
      throw_status(s, "health check", o_);
    }
    if (response.status() != grpc::health::v1::HealthCheckResponse::SERVING)
      throw Failure("the server at " + o_.server + " is not serving (health check: " +
                    grpc::health::v1::HealthCheckResponse::ServingStatus_Name(response.status()) + ")");
  }

  // A context with the token and the remaining --timeout (or `default_s` when there is none, or
  // always with `ignore_timeout`, for the CancelJob that follows an expired --timeout).
  std::unique_ptr<grpc::ClientContext> context(double default_s, bool ignore_timeout = false) {
    auto ctx = std::make_unique<grpc::ClientContext>();
    if (!token_.empty()) ctx->AddMetadata("authorization", "Bearer " + token_);
    auto deadline = Clock::now() + std::chrono::milliseconds(int64_t(default_s * 1000));
    if (o_.timeout_s > 0 && !ignore_timeout)
      deadline = start_ + std::chrono::milliseconds(int64_t(o_.timeout_s * 1000));
    ctx->set_deadline(deadline);
    return ctx;
  }

  v1::RenderService::Stub& stub() { return *stub_; }
  const Options& options() const { return o_; }
  bool has_timeout() const { return o_.timeout_s > 0; }

 private:
  const Options& o_;
  std::string token_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::RenderService::Stub> stub_;
  Clock::time_point start_;
};

struct PointResult {
  v1::PointFinished finished;
  bool have = false;
};

struct JobOutcome {
  v1::JobState state = v1::JOB_STATE_UNSPECIFIED;
  std::optional<v1::SweepMode> mode;  // how the server runs the sweep, once it has said
  std::map<uint32_t, PointResult> points;
  std::vector<std::string> failures;
};

void cancel_job(Client& c, const std::string& job_id) {
  auto ctx = c.context(10, true);
  v1::CancelJobRequest req;
  req.set_job_id(job_id);
  v1::CancelJobResponse resp;
  c.stub().CancelJob(ctx.get(), req, &resp);
}

JobOutcome watch(Client& c, const std::string& job_id, uint32_t points) {
  JobOutcome out;
  ProgressBar bar("job " + job_id);
  std::map<uint32_t, double> fraction;  // per running point
  int64_t last_sequence = -1;
  int retries = 0;
  constexpr int kScale = 1000;
  while (true) {
    auto ctx = c.context(c.has_timeout() ? 0 : 7 * 24 * 3600.0);
    v1::WatchJobRequest req;
    req.set_job_id(job_id);
    auto reader = c.stub().WatchJob(ctx.get(), req);
    // The signal handler only sets a flag; a watcher thread turns it into a cancellation.
    std::atomic<bool> stream_done{false};
    std::thread interrupt_watch([&] {
      while (!stream_done) {
        if (g_interrupted) {
          cancel_job(c, job_id);
          ctx->TryCancel();
          return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    });
    v1::JobEvent e;
    bool done = false;
    while (reader->Read(&e)) {
      if (int64_t(e.sequence()) <= last_sequence) continue;
      last_sequence = int64_t(e.sequence());
      retries = 0;
      if (e.has_tiles() && e.tiles().total() > 0) {
        const double f = double(e.tiles().done()) / e.tiles().total();
        // In one pass every point advances with the pass's tiles.
        if (out.mode && out.mode->one_pass()) {
          for (uint32_t p = 0; p < points; ++p)
            if (!out.points.count(p)) fraction[p] = f;
        } else {
          fraction[e.tiles().point()] = f;
        }
      } else if (e.has_sweep_mode()) {
        out.mode = e.sweep_mode();
        if (!isatty(STDERR_FILENO))
          std::fprintf(stderr, "spectra submit: %s: %s\n", out.mode->one_pass() ? "one pass" : "point by point",
                       out.mode->reason().c_str());
      } else if (e.has_point_finished()) {
        PointResult& p = out.points[e.point_finished().point()];
        p.finished = e.point_finished();
        p.have = true;
        if (!isatty(STDERR_FILENO))  // a log instead of the bar
          std::fprintf(stderr, "spectra submit: point %u/%u finished in %.2f s\n",
                       e.point_finished().point() + 1, points, e.point_finished().seconds());
        fraction.erase(e.point_finished().point());
      } else if (e.has_failed()) {
        out.failures.push_back((e.failed().point() < 0 ? std::string("job")
                                                        : "point " + std::to_string(e.failed().point())) +
                               ": " + e.failed().reason());
        if (e.failed().point() >= 0) fraction.erase(uint32_t(e.failed().point()));
      } else if (e.has_done()) {
        out.state = e.done().state();
        done = true;
      }
      double progress = double(out.points.size());
      for (const auto& kv : fraction) progress += kv.second;
      bar.update(int(progress * kScale), int(std::max<uint32_t>(points, 1) * kScale));
    }
    const grpc::Status s = reader->Finish();
    stream_done = true;
    interrupt_watch.join();
    if (g_interrupted) {
      bar.finish();
      throw Failure("interrupted: job " + job_id + " cancelled");
    }
    if (done) break;
    if (s.error_code() == grpc::StatusCode::UNAVAILABLE && retries < kMaxRetries) {
      ++retries;
      std::this_thread::sleep_for(std::chrono::milliseconds(200 << retries));
      continue;
    }
    bar.finish();
    if (s.ok()) throw Failure("the server ended the progress stream of job " + job_id + " before it was done");
    if (s.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED && c.has_timeout()) {
      // The job would go on rendering for nobody.
      cancel_job(c, job_id);
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%g", c.options().timeout_s);
      throw Failure("job " + job_id + " not done within --timeout " + seconds + " s; cancelled it");
    }
    throw_status(s, "WatchJob", c.options());
  }
  bar.finish();
  return out;
}

// One result file, with the client's credentials and deadline; errors mapped to exit codes.
void fetch(Client& c, const std::string& job_id, uint32_t point, const v1::ResultFile& expected,
           const std::function<void(const std::string&)>& sink) {
  FetchOptions options;
  options.max_retries = kMaxRetries;
  options.interrupted = &g_interrupted;
  try {
    fetch_result(c.stub(), [&c] { return c.context(600); }, job_id, point, expected, sink, options);
  } catch (const ResultIntegrityError& e) {
    throw Failure(e.what());
  } catch (const ResultRpcError& e) {
    if (g_interrupted) throw Failure(e.what());
    throw_status(e.status, "GetResult of " + expected.name(), c.options());
  }
}

const v1::ResultFile* file_of(const v1::PointFinished& p, v1::OutputKind kind) {
  for (const v1::ResultFile& f : p.files())
    if (f.kind() == kind) return &f;
  return nullptr;
}

// The point's parameters in sweep-axis order (PointFinished carries an unordered map).
ParameterList ordered_parameters(const v1::PointFinished& p, const Options& o) {
  ParameterList out;
  for (const SweepArg& s : o.sweep) {
    const auto it = p.parameters().find(s.parameter);
    if (it != p.parameters().end()) out.emplace_back(s.parameter, it->second);
  }
  std::map<std::string, std::string> rest;
  for (const auto& kv : p.parameters()) {
    bool swept = false;
    for (const SweepArg& s : o.sweep) swept = swept || s.parameter == kv.first;
    if (!swept) rest.insert({kv.first, kv.second});
  }
  for (const auto& kv : rest) out.emplace_back(kv.first, kv.second);
  return out;
}

int run(const Options& o) {
  v1::SubmitSweepRequest request = build_request(o);
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (!fs::is_directory(o.out_dir)) throw BadInput("cannot create the output folder '" + o.out_dir + "'");

  Client client(o);
  client.connect();
  v1::SubmitSweepResponse submitted;
  {
    auto ctx = client.context(300);
    const grpc::Status s = client.stub().SubmitSweep(ctx.get(), request, &submitted);
    if (!s.ok()) throw_status(s, "SubmitSweep", o);
  }
  const std::string job_id = submitted.job_id();
  std::fprintf(stderr, "spectra submit: job %s, %u points; uploaded the scene and %d files it references\n",
               job_id.c_str(), submitted.points(), request.assets_size());
  request.Clear();

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  const JobOutcome outcome = watch(client, job_id, submitted.points());

  // Fetch and write every finished point, in point order.
  std::vector<const v1::PointFinished*> finished;
  std::vector<ParameterList> params;
  for (const auto& kv : outcome.points)
    if (kv.second.have) {
      finished.push_back(&kv.second.finished);
      params.push_back(ordered_parameters(kv.second.finished, o));
    }
  const std::vector<std::string> names = point_file_names(params, ".exr");
  Manifest manifest;
  manifest.scene = o.scene;
  manifest.server = o.server;
  manifest.job_id = job_id;
  manifest.spp = o.spp;
  manifest.seed = o.seed;
  manifest.combine = o.zip ? "zip" : "grid";
  if (outcome.mode) {
    manifest.one_pass = outcome.mode->one_pass();
    manifest.one_pass_reason = outcome.mode->reason();
  }
  std::vector<ContactTile> tiles;
  for (size_t i = 0; i < finished.size(); ++i) {
    const v1::PointFinished& p = *finished[i];
    const v1::ResultFile* exr = file_of(p, v1::RGB_EXR);
    if (!exr) throw Failure("point " + std::to_string(p.point()) + " finished without an EXR");
    const fs::path final_path = fs::path(o.out_dir) / names[i];
    const fs::path part = final_path.string() + ".part";
    {
      std::ofstream out(part, std::ios::binary | std::ios::trunc);
      if (!out) throw Failure("cannot write '" + part.string() + "'");
      fetch(client, job_id, p.point(), *exr, [&](const std::string& b) { out.write(b.data(), std::streamsize(b.size())); });
      out.close();
      if (!out) throw Failure("cannot write '" + part.string() + "'");
    }
    fs::rename(part, final_path);
    manifest.points.push_back({p.point(), params[i], names[i], exr->size(), exr->sha256(), p.seconds(),
                               p.reused_geometry()});
    if (const v1::ResultFile* png = file_of(p, v1::PNG_PREVIEW)) {
      std::string bytes;
      fetch(client, job_id, p.point(), *png, [&](const std::string& b) { bytes += b; });
      try {
        tiles.push_back({point_label(params[i]), decode_png_rgb8(bytes, png->name())});
      } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "spectra submit: warning: preview of point %u: %s\n", p.point(), e.what());
      }
    }
  }
  write_sweep_summary(o.out_dir, manifest, tiles, "spectra submit");

  double seconds = 0;
  for (const ManifestPoint& p : manifest.points) seconds += p.seconds;
  for (const std::string& f : outcome.failures) std::fprintf(stderr, "spectra submit: %s\n", f.c_str());
  std::printf("job %s: %s, %zu/%u points written (%.2f s of rendering) -> %s (manifest.json%s)\n",
              job_id.c_str(), v1::JobState_Name(outcome.state).c_str(), manifest.points.size(),
              submitted.points(), seconds, o.out_dir.c_str(),
              manifest.contact_sheet.empty() ? "" : ", contact_sheet.png");
  if (outcome.state != v1::SUCCEEDED) {
    std::fprintf(stderr, "spectra submit: job %s ended %s\n", job_id.c_str(),
                 v1::JobState_Name(outcome.state).c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int submit_command(int argc, char** argv) {
  const Options o = parse_options(argc, argv);
  try {
    return run(o);
  } catch (const BadInput& e) {
    std::fprintf(stderr, "spectra submit: %s\n", e.what());
    return 2;
  } catch (const Failure& e) {
    std::fprintf(stderr, "spectra submit: %s\n", e.what());
    return 1;
  } catch (const service::FileReadError& e) {
    std::fprintf(stderr, "spectra submit: %s\n", e.what());
    return 2;
  } catch (const fs::filesystem_error& e) {
    std::fprintf(stderr, "spectra submit: %s\n", e.what());
    return 1;
  }
}

}  // namespace spectra::cli
