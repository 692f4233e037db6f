#include "server/job_manager.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "server/point_render.h"
#include "server/release_memory.h"
#include "spectra/render/one_pass_sweep.h"
#include "server/render_record.h"
#include "server/scene_request.h"
#include "server/service_error.h"
#include "server/sweep.h"
#include "server/sweep_validation.h"
#include "spectra/render/render_scene.h"
#include "spectra/scene/scene_description.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace spectra::service {

struct JobManager::Pool {
  explicit Pool(int threads) : arena(threads > 0 ? threads : tbb::task_arena::automatic) {}
  tbb::task_arena arena;
};

// Where a job is in its life, changed only under the manager's mutex. A job ends once, when its
// final JobEvent (done) is recorded; a job cancelled or stopped while a runner renders one of
// its points ends at once, and the runner lets go of the point later.
enum class JobPhase {
  Queued,             // accepted; no point has started
  BetweenPoints,      // started; a runner may take its next point
  RenderingPoint,     // a runner holds one of its points
  EndedWhileRunning,  // ended, and a runner still holds a point: it discards what it makes
  Ended,              // ended; nothing of it runs, its scene and uploads are gone
};

struct JobManager::Job {
  std::string id;
  v1::SubmitSweepRequest request;  // scene text, sweep and settings; assets are dropped after upload
  std::vector<SweepPoint> points;
  std::string scene_path, sandbox_dir;
  v1::JobInfo info;  // state, counts and finished points, as in the manifest

  std::vector<v1::JobEvent> history;  // every event except tile progress
  v1::JobEvent live_tiles;            // the latest tile progress (sequence 0: none)
  uint64_t next_sequence = 1;
  int last_logged_quarter = -1;

  JobPhase phase = JobPhase::Queued;
  bool ended() const { return phase == JobPhase::EndedWhileRunning || phase == JobPhase::Ended; }
  bool holds_point() const { return phase == JobPhase::RenderingPoint || phase == JobPhase::EndedWhileRunning; }
  bool restored = false;  // loaded from the ResultStore after a restart: its events are not logged

  uint32_t next_point = 0;
  uint32_t points_failed = 0;
  std::string first_failure;
  CancelToken cancel;
  std::atomic<bool> budget_exceeded{false};
  SceneReuse scenes;  // the previous point's scene

  Clock::time_point started;
  double point_seconds_sum = 0;
  int points_timed = 0;
  Clock::time_point point_started;
  double point_fraction = 0;  // tiles done / total of the current point
};

namespace {

int64_t unix_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string new_job_id() {
  static std::mutex m;
  static std::mt19937_64 rng{std::random_device{}()};
  std::lock_guard<std::mutex> lock(m);
  char buf[32];
  std::snprintf(buf, sizeof buf, "job-%012llx", (unsigned long long)(rng() & 0xffffffffffffull));
  return buf;
}

std::string point_name(uint32_t index, const char* ext) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "point_%04u%s", index, ext);
  return buf;
}

}  // namespace

JobManager::JobManager(JobManagerOptions options)
    : options_(std::move(options)),
      store_(options_.results_dir),
      pool_(std::make_unique<Pool>(options_.threads)) {
  // Jobs from before a restart: finished ones as they were, unfinished ones as INTERRUPTED.
  for (v1::JobInfo& info : store_.load()) {
    auto job = std::make_unique<Job>();
    job->id = info.job_id();
    job->info = std::move(info);
    job->phase = JobPhase::Ended;
    job->restored = true;
    store_.remove_leftovers(job->id);  // of a server that stopped before the job ended
    for (const v1::PointFinished& p : job->info.points()) {
      v1::JobEvent e;
      *e.mutable_point_finished() = p;
      emit_locked(*job, std::move(e));
    }
    v1::JobEvent done;
    done.mutable_done()->set_state(job->info.state());
    done.mutable_done()->set_points_finished(job->info.points_finished());
    done.mutable_done()->set_points_total(job->info.points_total());
    emit_locked(*job, std::move(done));
    jobs_[job->id] = std::move(job);
  }
  const int runners = std::max(1, options_.parallel_points);
  for (int i = 0; i < runners; ++i) runners_.emplace_back([this] { runner_loop(); });
}

JobManager::~JobManager() { shutdown(); }

// ------------------------------------------------------------------------------- submission

v1::SubmitSweepResponse JobManager::submit(const v1::SubmitSweepRequest& request,
                                           const std::function<bool()>& client_gone) {
  const ServiceLimits& limits = options_.limits;
  check_request_limits(request, limits);
  std::vector<SweepPoint> points = expand_sweep(request.sweep(), limits.max_points);
  const std::string scene_name = checked_scene_name(request);
  check_asset_names(request, scene_name, limits);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) throw ServiceError(grpc::StatusCode::UNAVAILABLE, "the server is shutting down");
    if (active_.size() + size_t(reserved_) >= limits.max_queued_jobs)
      throw resource_exhausted("the queue is full: " + std::to_string(active_.size() + size_t(reserved_)) +
                               " jobs queued or running, the limit (--max-queued-jobs) is " +
                               std::to_string(limits.max_queued_jobs));
    ++reserved_;
  }
  // A refused submission gives its place back here; an accepted one trades it for its place in
  // active_ under the same lock, so that it is never counted twice.
  struct Unreserve {
    JobManager* m;
    bool queued = false;
    ~Unreserve() {
      if (queued) return;
      std::lock_guard<std::mutex> lock(m->mutex_);
      --m->reserved_;
    }
  } unreserve{this};

  auto job = std::make_unique<Job>();
  job->id = new_job_id();
  SceneReuse validated_scene;
  store_.create_job(job->id);
  try {
    for (const v1::Asset& a : request.assets()) store_.write_upload(job->id, a.name(), a.data());
    store_.write_upload(job->id, scene_name, request.scene_xml());
    job->sandbox_dir = store_.upload_dir(job->id);
    job->scene_path = job->sandbox_dir + "/" + scene_name;
    // Every point is loaded and built now, so that bad input is refused here and not found
    // half-way through a sweep. Points that share geometry rebuild only their materials.
    // Loading and building are the core's and cannot stop half-way; between them, a client
    // that gave up or a server that is stopping ends the validation.
    const auto validation_started = Clock::now();
    size_t points_validated = 0;  // points loaded and built
    const auto stop_if_unwanted = [&] {
      if (stop_requested_) throw ServiceError(grpc::StatusCode::UNAVAILABLE, "the server is shutting down");
      const double seconds = std::chrono::duration<double>(Clock::now() - validation_started).count();
      if (seconds > limits.max_parse_seconds)
        throw resource_exhausted("validating the scene took more than the server limit of " +
                                 format_sweep_value(limits.max_parse_seconds) +
                                 " s (--max-parse-seconds), after " + std::to_string(points_validated) + " of " +
                                 std::to_string(points.size()) + " sweep points");
      if (client_gone && client_gone())
        throw ServiceError(grpc::StatusCode::DEADLINE_EXCEEDED, "the client went away during validation");
    };
    pool_->arena.execute([&] {
      validate_sweep_points(validated_scene, job->scene_path, job->sandbox_dir, points, request.settings(), limits,
                            [&](size_t done) { points_validated = done, stop_if_unwanted(); },
                            [&](const std::string& m) { return relative_message(*job, m); });
    });
    // The last build may have outlived the client's deadline: a client that gave up gets no job.
    stop_if_unwanted();
  } catch (...) {
    store_.remove_job(job->id);
    validated_scene.release();
    release_freed_memory();  // what validating a refused request took, from every thread's arena
    throw;
  }

  job->request = request;
  job->request.clear_assets();
  job->points = std::move(points);
  job->info.set_job_id(job->id);
  job->info.set_label(request.label());
  job->info.set_state(v1::QUEUED);
  job->info.set_points_total(uint32_t(job->points.size()));
  job->info.set_created_unix_ms(unix_ms());

  v1::SubmitSweepResponse response;
  response.set_job_id(job->id);
  response.set_points(uint32_t(job->points.size()));
  // A job that is not on disk would vanish at the next restart: refuse it rather than accept it.
  if (const std::string problem = manifest_problem(*job); !problem.empty()) {
    store_.remove_job(job->id);
    throw ServiceError(grpc::StatusCode::INTERNAL, "cannot record the job on the server: " + problem);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopping_) {
    store_.remove_job(job->id);
    throw ServiceError(grpc::StatusCode::UNAVAILABLE, "the server is shutting down");
  }
  Job& j = *job;
  // The scene validation built (the last point's) serves the first point when their geometry
  // agrees (always for a single point, and for sweeps of materials and emitters), so it is not
  // built twice. Kept only when a runner will take the job at once: a queue of built scenes
  // would hold their memory while they wait.
  if (active_.size() < runners_.size()) j.scenes.adopt_validated(std::move(validated_scene));
  // else it is freed on return, after the lock
  v1::JobEvent queued;
  queued.mutable_queued()->set_points(j.info.points_total());
  queued.mutable_queued()->set_position(uint32_t(active_.size()));
  jobs_[j.id] = std::move(job);
  active_.push_back(&j);
  --reserved_;
  unreserve.queued = true;
  emit_locked(j, std::move(queued));
  work_cv_.notify_all();
  return response;
}

std::string JobManager::relative_message(const Job& job, const std::string& message) const {
  // Scene errors name files by their path in the upload folder; the client knows them by the
  // relative names it sent, and the server's own folders are none of its business.
  std::string out = message;
  const auto replace_all = [&out](const std::string& from, const std::string& to) {
    if (from.empty()) return;
    for (size_t at = 0; (at = out.find(from, at)) != std::string::npos; at += to.size()) out.replace(at, from.size(), to);
  };
  replace_all(job.sandbox_dir + "/", "");
  replace_all(job.sandbox_dir, "the upload folder");
  replace_all(store_.root() + "/", "");
  replace_all(store_.root(), "the results folder");
  return out;
}

// ---------------------------------------------------------------------------------- running

JobManager::Job* JobManager::pick_job_locked() {
  const size_t n = active_.size();
  for (size_t k = 0; k < n; ++k) {
    Job* job = active_[(round_robin_ + k) % n];
    const bool can_start = job->phase == JobPhase::Queued || job->phase == JobPhase::BetweenPoints;
    if (!can_start || job->next_point >= job->points.size()) continue;
    round_robin_ = (round_robin_ + k + 1) % n;
    return job;
  }
  return nullptr;
}

void JobManager::runner_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    Job* job = nullptr;
    work_cv_.wait(lock, [&] { return stopping_ || (job = pick_job_locked()) != nullptr; });
    if (stopping_) return;
    if (job->phase == JobPhase::Queued) {
      job->phase = JobPhase::BetweenPoints;
      job->started = Clock::now();
      job->info.set_state(v1::RUNNING);
      if (const std::string problem = manifest_problem(*job); !problem.empty()) {
        finish_job_locked(*job, v1::FAILED, "cannot record the job on the server: " + problem);
        continue;
      }
    }
    const double budget = job->request.settings().time_budget_seconds();
    if (budget > 0 && std::chrono::duration<double>(Clock::now() - job->started).count() > budget) {
      finish_job_locked(*job, v1::FAILED, "time budget of " + format_sweep_value(budget) + " s exceeded");
      continue;
    }
    if (job->next_point == 0 && job->points.size() > 1 && !job->info.has_one_pass() && run_one_pass(lock, *job)) {
      work_cv_.notify_all();
      continue;
    }
    const uint32_t index = job->next_point++;
    job->phase = JobPhase::RenderingPoint;
    job->point_started = Clock::now();
    job->point_fraction = 0;
    job->last_logged_quarter = -1;
    v1::JobEvent started;
    started.mutable_point_started()->set_point(index);
    auto& parameters = *started.mutable_point_started()->mutable_parameters();
    for (const auto& [name, value] : job->points[index]) parameters[name] = value;
    emit_locked(*job, std::move(started));

    lock.unlock();
    v1::PointFinished finished;
    std::string reason;
    const Outcome outcome = run_point(*job, index, finished, reason);
    lock.lock();

    settle_point_locked(*job, index, outcome, finished, reason);
    work_cv_.notify_all();
  }
}

bool JobManager::run_one_pass(std::unique_lock<std::mutex>& lock, Job& job) {
  const v1::RenderSettings& s = job.request.settings();
  if (s.point_by_point()) {
    const std::string why = "the job asks for its points one by one (point_by_point)";
    job.info.set_one_pass(false);
    job.info.set_one_pass_reason(why);
    v1::JobEvent e;
    e.mutable_sweep_mode()->set_one_pass(false);
    e.mutable_sweep_mode()->set_reason(why);
    emit_locked(job, std::move(e));
    return false;
  }
  // The runner holds every point while it decides: no other runner takes one.
  job.phase = JobPhase::RenderingPoint;
  job.next_point = uint32_t(job.points.size());
  job.point_started = Clock::now();
  job.point_fraction = 0;
  std::unique_ptr<OnePassSweep> sweep;
  std::string reason;
  Outcome outcome = Outcome::Finished;
  const auto failed = [&](std::string why) { outcome = Outcome::Failed, reason = std::move(why); };
  lock.unlock();
  try {
    pool_->arena.execute([&] {
      sweep = prepare_one_pass(job.scene_path, job.sandbox_dir, job.points, s, options_.limits.input, &job.cancel);
      if (sweep->decision().one_pass) check_scene_limits(sweep->scene(), s, options_.limits);
    });
    if (sweep->decision().one_pass) {
      const uint64_t bytes = one_pass_film_bytes(sweep->scene().film) * job.points.size();
      if (bytes > options_.limits.max_sweep_film_bytes)
        failed("the one-pass sweep's " + std::to_string(job.points.size()) + " films need " +
               std::to_string(bytes >> 20) + " MiB, over --max-sweep-film-bytes (" +
               std::to_string(options_.limits.max_sweep_film_bytes >> 20) + " MiB)");
    }
  } catch (const Cancelled&) {
    outcome = Outcome::Cancelled;
  } catch (const SceneError& e) {
    failed(scene_refusal(relative_message(job, e.what())).what());
  } catch (const std::exception& e) {
    failed(std::string("internal error: ") + relative_message(job, e.what()));
  }
  lock.lock();
  if (job.phase == JobPhase::EndedWhileRunning) {  // cancelled or stopped meanwhile; nothing made
    release_job_locked(job);
    return true;
  }
  const bool one_pass = outcome != Outcome::Finished || sweep->decision().one_pass;
  if (!one_pass) {
    // Point by point, from the first: the runner's loop goes on with it.
    job.info.set_one_pass(false);
    job.info.set_one_pass_reason(sweep->decision().reason);
    v1::JobEvent e;
    e.mutable_sweep_mode()->set_one_pass(false);
    e.mutable_sweep_mode()->set_reason(sweep->decision().reason);
    emit_locked(job, std::move(e));
    job.phase = JobPhase::BetweenPoints;
    job.next_point = 0;
    return false;
  }
  std::vector<v1::PointFinished> finished(job.points.size());
  if (outcome == Outcome::Finished) {
    job.info.set_one_pass(true);
    job.info.set_one_pass_reason(sweep->decision().reason);
    v1::JobEvent mode;
    mode.mutable_sweep_mode()->set_one_pass(true);
    mode.mutable_sweep_mode()->set_reason(sweep->decision().reason);
    emit_locked(job, std::move(mode));
    for (uint32_t i = 0; i < job.points.size(); ++i) {
      v1::JobEvent started;
      started.mutable_point_started()->set_point(i);
      for (const auto& [name, value] : job.points[i]) (*started.mutable_point_started()->mutable_parameters())[name] = value;
      emit_locked(job, std::move(started));
    }
    lock.unlock();
    try {
      std::optional<std::vector<RenderedPoint>> points;
      pool_->arena.execute([&] {
        const double budget = s.time_budget_seconds();
        const auto budget_end = job.started + std::chrono::duration_cast<Clock::duration>(
                                                  std::chrono::duration<double>(budget > 0 ? budget : 0));
        points = render_one_pass(*sweep, s, &job.cancel, [&](int done, int total) {
          if (budget > 0 && Clock::now() > budget_end && !job.budget_exceeded.exchange(true)) job.cancel.cancel();
          std::lock_guard<std::mutex> guard(mutex_);
          if (job.ended()) return;
          job.point_fraction = total > 0 ? double(done) / total : 0;
          v1::JobEvent e;
          e.mutable_tiles()->set_point(0);
          e.mutable_tiles()->set_done(uint32_t(done));
          e.mutable_tiles()->set_total(uint32_t(total));
          emit_locked(job, std::move(e));
        });
      });
      sweep.reset();  // the films and the scene, before the files are written
      if (!points || job.cancel.cancelled()) {
        outcome = Outcome::Cancelled;
      } else {
        const double share = std::chrono::duration<double>(Clock::now() - job.point_started).count() / points->size();
        for (uint32_t i = 0; i < points->size(); ++i) {
          finished[i].set_point(i);
          for (const auto& [name, value] : job.points[i]) (*finished[i].mutable_parameters())[name] = value;
          write_job_point(job, i, (*points)[i], finished[i]);
          finished[i].set_seconds(share);
        }
      }
    } catch (const std::exception& e) {
      failed(std::string("internal error: ") + relative_message(job, e.what()));
    }
    lock.lock();
  }
  // Settled as if the points had run in turn: the last one ends the job. A job that ends
  // before (cancelled meanwhile, or a result that cannot be recorded) keeps none of the rest.
  uint32_t settled = 0;
  while (settled < job.points.size() && job.phase != JobPhase::Ended) {
    const bool ended_meanwhile = job.phase == JobPhase::EndedWhileRunning;
    if (!ended_meanwhile) job.phase = JobPhase::RenderingPoint;
    job.next_point = settled + 1;
    settle_point_locked(job, settled, outcome, finished[settled], reason);
    ++settled;
    if (ended_meanwhile) break;  // settle kept or removed that point and released the job
  }
  for (uint32_t k = settled; k < job.points.size(); ++k) {
    const bool kept = stopping_ && outcome == Outcome::Finished && record_point_locked(job, finished[k]).empty();
    if (!kept) remove_point_files(job, finished[k]);
  }
  return true;
}

void JobManager::settle_point_locked(Job& job, uint32_t index, Outcome outcome,
                                     const v1::PointFinished& finished, std::string reason) {
  if (job.phase == JobPhase::EndedWhileRunning) {
    // Ended while this point ran, and recorded as such. A point that finished all the same is
    // kept if the server is stopping (its job is INTERRUPTED, and finished results are never
    // lost); after a cancel, what it made is not wanted.
    const bool kept = stopping_ && outcome == Outcome::Finished && record_point_locked(job, finished).empty();
    if (!kept) remove_point_files(job, finished);
    release_job_locked(job);
    return;
  }
  job.phase = JobPhase::BetweenPoints;
  std::string unrecorded;  // why a finished point could not be recorded in the manifest
  if (outcome == Outcome::Finished) unrecorded = record_point_locked(job, finished);
  if (outcome == Outcome::Finished && unrecorded.empty()) {
    job.point_seconds_sum += finished.seconds();
    ++job.points_timed;
    v1::JobEvent e;
    *e.mutable_point_finished() = finished;
    emit_locked(job, std::move(e));
  } else if (!unrecorded.empty() || outcome == Outcome::Failed) {
    // A disk that refuses the manifest (full, or over a file size limit) would refuse the
    // points after this one too: the job fails now, naming the reason.
    if (!unrecorded.empty()) reason = "its result could not be recorded: " + unrecorded;
    ++job.points_failed;
    if (job.first_failure.empty()) job.first_failure = "point " + std::to_string(index) + ": " + reason;
    v1::JobEvent e;
    e.mutable_failed()->set_point(int32_t(index));
    e.mutable_failed()->set_reason(reason);
    emit_locked(job, std::move(e));
  }
  if (stopping_) return;  // stop() has recorded every job
  const double budget = job.request.settings().time_budget_seconds();
  if (!unrecorded.empty()) {
    finish_job_locked(job, v1::FAILED, "point " + std::to_string(index) + ": " + reason);
  } else if (outcome == Outcome::Cancelled) {
    if (job.budget_exceeded)
      finish_job_locked(job, v1::FAILED, "time budget of " + format_sweep_value(budget) + " s exceeded");
    else
      finish_job_locked(job, v1::CANCELLED, "cancelled");
  } else if (job.next_point >= job.points.size()) {
    if (job.points_failed == 0) finish_job_locked(job, v1::SUCCEEDED, "");
    else
      finish_job_locked(job, v1::FAILED, std::to_string(job.points_failed) + " of " +
                                             std::to_string(job.points.size()) +
                                             " points failed; first: " + job.first_failure);
  }
}

void JobManager::remove_point_files(const Job& job, const v1::PointFinished& finished) {
  for (const v1::ResultFile& f : finished.files()) {
    std::error_code ec;
    fs::remove(store_.file_path(job.id, f.name()), ec);
  }
}

void JobManager::release_job_locked(Job& job) {
  job.phase = JobPhase::Ended;
  job.scenes.release();
  store_.remove_upload(job.id);
}

JobManager::Outcome JobManager::run_point(Job& job, uint32_t index, v1::PointFinished& finished,
                                          std::string& reason) {
  const auto t0 = Clock::now();
  finished.set_point(index);
  for (const auto& [name, value] : job.points[index]) (*finished.mutable_parameters())[name] = value;
  try {
    std::optional<RenderedPoint> point;
    pool_->arena.execute([&] { point = render_job_point(job, index); });
    if (!point || job.cancel.cancelled()) return Outcome::Cancelled;
    write_job_point(job, index, *point, finished);
  } catch (const SceneError& e) {
    reason = scene_refusal(relative_message(job, e.what())).what();
    return Outcome::Failed;
  } catch (const ServiceError& e) {
    reason = e.what();
    return Outcome::Failed;
  } catch (const std::exception& e) {
    reason = std::string("internal error: ") + relative_message(job, e.what());
    return Outcome::Failed;
  }
  finished.set_seconds(std::chrono::duration<double>(Clock::now() - t0).count());
  return Outcome::Finished;
}

std::optional<RenderedPoint> JobManager::render_job_point(Job& job, uint32_t index) {
  const v1::RenderSettings& s = job.request.settings();
  const double budget = s.time_budget_seconds();
  const auto budget_end = job.started + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(budget > 0 ? budget : 0));
  PointHooks hooks;
  hooks.check_scene = [&](const RenderScene& scene) { check_scene_limits(scene, s, options_.limits); };
  hooks.progress = [&](int done, int total) {
    if (budget > 0 && Clock::now() > budget_end && !job.budget_exceeded.exchange(true)) job.cancel.cancel();
    std::lock_guard<std::mutex> lock(mutex_);
    if (job.ended()) return;  // cancelled: its last event has gone out
    job.point_fraction = total > 0 ? double(done) / total : 0;
    v1::JobEvent e;
    e.mutable_tiles()->set_point(index);
    e.mutable_tiles()->set_done(uint32_t(done));
    e.mutable_tiles()->set_total(uint32_t(total));
    emit_locked(job, std::move(e));
  };
  return render_point(job.scenes, job.scene_path, job.sandbox_dir, job.points[index], s, options_.limits.input,
                      &job.cancel, hooks);
}

void JobManager::write_job_point(Job& job, uint32_t index, const RenderedPoint& point,
                                 v1::PointFinished& finished) {
  finished.set_reused_geometry(point.reused_geometry);
  nlohmann::ordered_json record;
  record["job"] = job.id;
  record["point"] = index;
  add_render_counts(record, job.points[index], point.spp, point.result.stats);
  record["seconds"] = point.result.stats.seconds;
  record["reused_geometry"] = point.reused_geometry;
  const std::string record_text = render_record_text(record);
  for (v1::OutputKind kind : output_kinds(job.request.settings())) {
    const std::string name = point_name(index, output_extension(kind));
    const std::string temp = store_.file_path(job.id, ".partial-" + name);
    write_point_output(temp, kind, point, job.request.settings(), record_text);
    v1::ResultFile* file = finished.add_files();
    file->set_kind(kind);
    store_.commit_result(job.id, temp, name, *file);
  }
}

void JobManager::finish_job_locked(Job& job, v1::JobState state, const std::string& message) {
  if (job.ended()) return;  // already recorded
  // No point of it runs again; its results are outside the upload folder. A runner that holds
  // a point still uses both, and lets go of them when it returns.
  if (job.holds_point()) job.phase = JobPhase::EndedWhileRunning;
  else release_job_locked(job);
  job.info.set_state(state);
  job.info.set_message(message);
  std::string reason = message;
  if (const std::string problem = manifest_problem(job); !problem.empty()) {
    // Success that is not on disk is not success: after a restart the job would be lost.
    if (message.find(problem) == std::string::npos)
      reason = (message.empty() ? "" : message + "; ") + "cannot record the job on the server: " + problem;
    if (state == v1::SUCCEEDED) state = v1::FAILED;
    job.info.set_state(state);
    job.info.set_message(reason);
    manifest_problem(job);  // one more try, for the final state
  }
  if (!reason.empty() && state == v1::FAILED) {
    v1::JobEvent f;
    f.mutable_failed()->set_point(-1);
    f.mutable_failed()->set_reason(reason);
    emit_locked(job, std::move(f));
  }
  v1::JobEvent done;
  done.mutable_done()->set_state(state);
  done.mutable_done()->set_points_finished(job.info.points_finished());
  done.mutable_done()->set_points_total(job.info.points_total());
  emit_locked(job, std::move(done));
  for (auto it = active_.begin(); it != active_.end(); ++it)
    if (*it == &job) {
      active_.erase(it);
      break;
    }
  if (round_robin_ >= active_.size()) round_robin_ = 0;
}

std::string JobManager::manifest_problem(const Job& job) {
  try {
    store_.write_manifest(job.info);
    return "";
  } catch (const std::exception& e) {
    return "cannot write the manifest: " + relative_message(job, e.what());
  }
}

std::string JobManager::record_point_locked(Job& job, const v1::PointFinished& finished) {
  *job.info.add_points() = finished;
  job.info.set_points_finished(job.info.points_finished() + 1);
  const std::string problem = manifest_problem(job);
  if (problem.empty()) return "";
  // Not in the manifest, so not a result: its files would be unknown after a restart.
  job.info.mutable_points()->RemoveLast();
  job.info.set_points_finished(job.info.points_finished() - 1);
  for (const v1::ResultFile& f : finished.files()) {
    std::error_code ec;
    fs::remove(store_.file_path(job.id, f.name()), ec);
  }
  return problem;
}

// ----------------------------------------------------------------------------------- events

double JobManager::eta_seconds_locked(const Job& job) const {
  if (job.ended()) return 0;
  const size_t total = job.points.size();
  const size_t settled = job.info.points_finished() + job.points_failed;
  double per_point = -1;
  if (job.points_timed > 0) {
    per_point = job.point_seconds_sum / job.points_timed;
  } else if (job.holds_point() && job.point_fraction > 0) {
    per_point = std::chrono::duration<double>(Clock::now() - job.point_started).count() / job.point_fraction;
  }
  if (per_point < 0) return -1;
  double remaining = double(total - std::min(total, settled));
  if (job.holds_point()) remaining -= job.point_fraction;
  // Jobs share the runners point for point.
  const double share = std::max(1.0, double(active_.size()) / std::max(1, options_.parallel_points));
  return std::max(0.0, remaining * per_point * share);
}

void JobManager::emit_locked(Job& job, v1::JobEvent event) {
  event.set_job_id(job.id);
  event.set_sequence(job.next_sequence++);
  event.set_time_unix_ms(unix_ms());
  event.set_eta_seconds(eta_seconds_locked(job));
  bool log = true;
  if (event.has_tiles()) {
    const auto& t = event.tiles();
    const int quarter = t.total() ? int(4 * t.done() / t.total()) : 4;
    log = quarter > job.last_logged_quarter;
    if (log) job.last_logged_quarter = quarter;
  }
  if (log && !job.restored && options_.log) options_.log(event, job.info.label());
  if (event.has_tiles()) job.live_tiles = std::move(event);
  else job.history.push_back(std::move(event));
  events_cv_.notify_all();
}

bool JobManager::next_events(const std::string& job_id, WatchCursor& cursor, std::vector<v1::JobEvent>& out,
                             std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto it = jobs_.find(job_id);
  if (it == jobs_.end()) throw ServiceError(grpc::StatusCode::NOT_FOUND, "no job '" + job_id + "'");
  Job& job = *it->second;
  auto done_sent = [&] {
    return job.ended() && cursor.next >= job.history.size();  // the done event is the last
  };
  if (done_sent()) return false;
  auto has_news = [&] {
    return cursor.next < job.history.size() ||
           (job.live_tiles.sequence() > 0 && job.live_tiles.sequence() >= cursor.last_sequence);
  };
  events_cv_.wait_for(lock, timeout, has_news);
  while (cursor.next < job.history.size()) {
    out.push_back(job.history[cursor.next++]);
    cursor.last_sequence = out.back().sequence() + 1;
  }
  if (job.live_tiles.sequence() >= cursor.last_sequence && job.live_tiles.sequence() > 0) {
    out.push_back(job.live_tiles);
    cursor.last_sequence = job.live_tiles.sequence() + 1;
  }
  return !done_sent();
}

// -------------------------------------------------------------------------------- requests

v1::JobState JobManager::cancel(const std::string& job_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = jobs_.find(job_id);
  if (it == jobs_.end()) throw ServiceError(grpc::StatusCode::NOT_FOUND, "no job '" + job_id + "'");
  Job& job = *it->second;
  if (job.ended()) return job.info.state();
  job.cancel.cancel();
  // Recorded at once, even while a runner holds a point: its scene may still be loading or
  // building, which the core cannot stop half-way. The runner stops at its next check and
  // discards what it made.
  finish_job_locked(job, v1::CANCELLED, "cancelled");
  work_cv_.notify_all();
  return v1::CANCELLED;
}

std::vector<v1::JobInfo> JobManager::list() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<v1::JobInfo> out;
  for (const auto& [id, job] : jobs_) out.push_back(job->info);
  std::sort(out.begin(), out.end(), [](const v1::JobInfo& a, const v1::JobInfo& b) {
    return a.created_unix_ms() != b.created_unix_ms() ? a.created_unix_ms() < b.created_unix_ms()
                                                      : a.job_id() < b.job_id();
  });
  return out;
}

std::string JobManager::result_file(const std::string& job_id, uint32_t point, v1::OutputKind kind,
                                    v1::ResultFile& file) const {
  if (kind == v1::OUTPUT_KIND_UNSPECIFIED) kind = v1::RGB_EXR;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = jobs_.find(job_id);
  if (it == jobs_.end()) throw ServiceError(grpc::StatusCode::NOT_FOUND, "no job '" + job_id + "'");
  const v1::JobInfo& info = it->second->info;
  for (const v1::PointFinished& p : info.points()) {
    if (p.point() != point) continue;
    for (const v1::ResultFile& f : p.files())
      if (f.kind() == kind) {
        // Checked again where it is read: the name came from a file on disk.
        if (!is_result_file_name(f.name()))
          throw ServiceError(grpc::StatusCode::DATA_LOSS, "point " + std::to_string(point) + " of job '" + job_id +
                                                              "': its manifest names no file of the job's folder");
        file = f;
        return store_.file_path(job_id, f.name());
      }
    throw ServiceError(grpc::StatusCode::NOT_FOUND, "point " + std::to_string(point) + " of job '" + job_id +
                                                        "' has no " + v1::OutputKind_Name(kind) + " result");
  }
  if (point >= info.points_total())
    throw ServiceError(grpc::StatusCode::NOT_FOUND, "job '" + job_id + "' has " + std::to_string(info.points_total()) +
                                                        " points, no point " + std::to_string(point));
  throw ServiceError(grpc::StatusCode::NOT_FOUND, "point " + std::to_string(point) + " of job '" + job_id +
                                                      "' has not finished");
}

void JobManager::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (stopping_) return;
  stopping_ = true;
  stop_requested_ = true;
  for (Job* job : active_) job->cancel.cancel();
  // Recorded now, not once the runners return: one may be inside a scene build that the core
  // cannot stop, and a stopping server should not wait for it to know where every job stands.
  while (!active_.empty())
    finish_job_locked(*active_.front(), v1::INTERRUPTED, "the server stopped before the job finished");
  work_cv_.notify_all();
  events_cv_.notify_all();
}

void JobManager::shutdown() {
  stop();
  for (std::thread& t : runners_)
    if (t.joinable()) t.join();
  runners_.clear();
}

}  // namespace spectra::service
