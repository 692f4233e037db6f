#pragma once
// JobManager: the render jobs of the service. It validates a submission (scene, assets, sweep,
// limits), keeps unfinished jobs in a bounded queue, and renders their points on one shared TBB
// arena of `threads` workers.
//
// Fairness: `parallel_points` runner threads each take the next point round-robin over the
// unfinished jobs (one point of a job at a time, so a job's points run in order and can reuse its
// scene), and render it in tiles on the shared arena. A small job submitted behind a large one
// waits for at most one point per runner, and two jobs share the pool point for point.
//
// Reuse: a point whose scene differs from the job's previous point only in BSDF or emitter
// parameters keeps the previous point's geometry and BVH (rebuild_materials in scene_builder.h).
// The first point likewise takes over the scene that validation built last, when a runner is
// free to start the job at once (a queue of built scenes would hold their memory).
//
// Cancellation (CancelJob, a time budget, shutdown) sets the job's spectra::CancelToken, which
// render() checks before each tile: it takes effect within one tile wave. Loading a scene and
// building its BVH are the core's and cannot stop half-way, so the runner checks the token
// between them, and CancelJob records the job as CANCELLED at once, even while its point is
// still building; the runner then discards what it made. Events are kept per
// job (tile progress only as the latest one) so watchers, however slow or many, never hold up a
// render: each reads at its own pace from its own gRPC thread.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "server/point_render.h"
#include "server/result_store.h"
#include "server/service_limits.h"
#include "spectra/v1/render.pb.h"

namespace spectra::service {

struct JobManagerOptions {
  std::string results_dir = "results";
  int threads = 0;          // workers of the shared TBB arena; 0: all cores
  int parallel_points = 2;  // points rendered at once (from different jobs)
  ServiceLimits limits;
  // Called once per job event (tile progress at 25% steps), with the job's label; may be empty.
  std::function<void(const v1::JobEvent&, const std::string& label)> log;
};

class JobManager {
 public:
  explicit JobManager(JobManagerOptions options);
  ~JobManager();  // shutdown()
  JobManager(const JobManager&) = delete;
  JobManager& operator=(const JobManager&) = delete;

  // Throws ServiceError (INVALID_ARGUMENT, RESOURCE_EXHAUSTED, ...). `client_gone` is polled
  // during validation so that a cancelled or expired call stops early (DEADLINE_EXCEEDED).
  v1::SubmitSweepResponse submit(const v1::SubmitSweepRequest& request,
                                 const std::function<bool()>& client_gone = {});

  // A watcher's position in a job's event stream.
  struct WatchCursor {
    size_t next = 0;            // index into the job's event history
    uint64_t last_sequence = 0;  // of the last event handed out (+1), for tile progress
  };
  // Waits up to `timeout` for events after `cursor` and appends them to `out`. Returns false
  // once the job has ended and every event has been handed out. NOT_FOUND for an unknown job.
  bool next_events(const std::string& job_id, WatchCursor& cursor, std::vector<v1::JobEvent>& out,
                   std::chrono::milliseconds timeout);

  // The job's state after the call. Idempotent; NOT_FOUND for an unknown job.
  v1::JobState cancel(const std::string& job_id);
  std::vector<v1::JobInfo> list() const;
  // The path and description of one result file; NOT_FOUND when there is none (yet).
  std::string result_file(const std::string& job_id, uint32_t point, v1::OutputKind kind,
                          v1::ResultFile& file) const;

  // Stops taking jobs, cancels running points and records every unfinished job as INTERRUPTED
  // (finished points are already on disk), at once: it does not wait for the runners, which
  // may be inside a scene build. Idempotent.
  void stop();
  // stop(), then waits for the runners (a tile wave, or the scene build they are in).
  void shutdown();

  ResultStore& store() { return store_; }

 private:
  struct Job;
  enum class Outcome { Finished, Failed, Cancelled };

  void runner_loop();
  Job* pick_job_locked();
  // For a job of several points before its first: decides whether they render in one pass
  // (SweepMode), and if so renders and settles them all. Returns false when the job goes on
  // point by point. Unlocks `lock` while it loads, builds and renders.
  bool run_one_pass(std::unique_lock<std::mutex>& lock, Job& job);
  // Renders and writes one point outside the lock: Finished with `finished` filled, Failed with
  // the `reason`, or Cancelled.
  Outcome run_point(Job& job, uint32_t index, v1::PointFinished& finished, std::string& reason);
  std::optional<RenderedPoint> render_job_point(Job& job, uint32_t index);
  void write_job_point(Job& job, uint32_t index, const RenderedPoint& point, v1::PointFinished& finished);
  // Records what run_point returned (manifest, events) and ends the job when it is done.
  void settle_point_locked(Job& job, uint32_t index, Outcome outcome, const v1::PointFinished& finished,
                           std::string reason);
  void remove_point_files(const Job& job, const v1::PointFinished& finished);
  // The job has ended and no runner holds its point: frees its scene and uploads.
  void release_job_locked(Job& job);
  void finish_job_locked(Job& job, v1::JobState state, const std::string& message);
  void emit_locked(Job& job, v1::JobEvent event);
  double eta_seconds_locked(const Job& job) const;
  // Writes the job's manifest; "" on success, else the reason (without server paths).
  std::string manifest_problem(const Job& job);
  // Adds a finished point to the job's manifest; on failure takes it out again and deletes its
  // files, and returns the reason.
  std::string record_point_locked(Job& job, const v1::PointFinished& finished);
  std::string relative_message(const Job& job, const std::string& message) const;

  JobManagerOptions options_;
  ResultStore store_;
  struct Pool;
  std::unique_ptr<Pool> pool_;  // the shared TBB arena

  mutable std::mutex mutex_;
  std::condition_variable work_cv_;    // a job became runnable, or stopping
  std::condition_variable events_cv_;  // an event was emitted
  std::map<std::string, std::unique_ptr<Job>> jobs_;
  std::deque<Job*> active_;  // unfinished jobs in submission order
  size_t round_robin_ = 0;
  int reserved_ = 0;  // submissions being validated, counted against the queue limit
  bool stopping_ = false;
  std::atomic<bool> stop_requested_{false};  // stopping_, for validation outside the lock
  std::vector<std::thread> runners_;
};

}  // namespace spectra::service
