// `spectra sweep run PLAN_DIR [--task I] [-t THREADS]`: renders task I's points of a plan
// (sweep_plan.h). Without --task the index comes from the batch engine: $SLURM_ARRAY_TASK_ID
// (Slurm job arrays), else $JOB_COMPLETION_INDEX (Kubernetes Indexed Jobs).
//
// Each point's files are written under temporary names, flushed and renamed into place, and its
// record (sweep_results.h) is written the same way after them, so a task killed at any moment
// leaves no point that looks done but is not. Points already done and verified are skipped: a
// rerun or a retried task resumes where the last one stopped.
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "server/atomic_file.h"
#include "server/point_render.h"
#include "server/render_record.h"
#include "server/sha256.h"
#include "spectra/scene/scene_error.h"
#include "stale_partials.h"
#include "sweep_command.h"
#include "sweep_plan.h"
#include "sweep_results.h"

namespace spectra::cli {

namespace {

namespace fs = std::filesystem;

struct RunOptions {
  std::string plan_dir;
  long long task = -1;
  int threads = 0;  // 0: all cores
};

long long task_from_environment() {
  for (const char* name : {"SLURM_ARRAY_TASK_ID", "JOB_COMPLETION_INDEX"})
    if (const char* v = std::getenv(name); v && *v) return parse_integer(std::string("$") + name, v, 0, UINT32_MAX);
  throw UsageError("no task given (--task I, $SLURM_ARRAY_TASK_ID or $JOB_COMPLETION_INDEX)");
}

RunOptions parse(int argc, char** argv) {
  ArgReader args(argc, argv, 3);
  RunOptions o;
  while (!args.done()) {
    const std::string a = args.next();
    if (a == "--task") o.task = parse_integer(a, args.value_of(a), 0, UINT32_MAX);
    else if (a == "-t" || a == "--threads") o.threads = int(parse_integer(a, args.value_of(a), 1, 4096));
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option '" + a + "'");
    else if (o.plan_dir.empty()) o.plan_dir = a;
    else throw UsageError("more than one plan folder given ('" + o.plan_dir + "', '" + a + "')");
  }
  if (o.plan_dir.empty()) throw UsageError("no plan folder given");
  if (o.task < 0) o.task = task_from_environment();
  return o;
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// The scene files on shared storage are what the plan checked: a changed one would render
// something else under the plan's name.
void check_scene_files(const Plan& plan, const std::string& plan_dir) {
  for (const PlanFile& f : plan.files) {
    const std::string path = (fs::path(plan_scene_dir(plan_dir)) / f.name).string();
    std::string sha256;
    try {
      sha256 = service::sha256_hex_file(path);
    } catch (const std::exception&) {
      throw SweepInputError("the plan's scene file '" + path + "' is missing");
    }
    if (sha256 != f.sha256) throw SweepInputError("the plan's scene file '" + path + "' changed since it was planned");
  }
}

class TaskRenderer {
 public:
  TaskRenderer(const Plan& plan, const std::string& plan_dir)
      : plan_(plan), dir_(plan_dir), results_(plan_results_dir(plan_dir)), host_(host_name()) {}

  // Renders the task's points that are not done (`todo`, among `all`, the task's points). When
  // the task's points qualify for one pass (spectra/render/one_pass_sweep.h) and the plan does not ask
  // for them one by one, the whole task renders in one pass and the points of `todo` are
  // written: a point's image depends on the points it shared its paths with, so a rerun
  // renders the same group and writes the same bytes an uninterrupted run would have.
  // Otherwise each point renders through render_point(), as the service renders its points.
  void render(const std::vector<const PlanPoint*>& all, const std::vector<const PlanPoint*>& todo) {
    if (todo.empty()) return;
    if (all.size() > 1 && !plan_.settings.point_by_point()) {
      std::vector<service::SweepPoint> parameters;
      for (const PlanPoint* p : all) parameters.push_back(p->parameters);
      const auto t0 = std::chrono::steady_clock::now();
      const std::string scene = (fs::path(plan_scene_dir(dir_)) / plan_.scene).string();
      std::unique_ptr<OnePassSweep> sweep =
          service::prepare_one_pass(scene, plan_scene_dir(dir_), parameters, plan_.settings, InputLimits{}, nullptr);
      if (sweep->decision().one_pass) {
        std::optional<std::vector<service::RenderedPoint>> rendered = service::render_one_pass(*sweep, plan_.settings, nullptr, {});
        if (!rendered) throw std::runtime_error("the one-pass render stopped before its images were complete");
        const double share = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / all.size();
        for (size_t i = 0; i < all.size(); ++i)
          if (std::find(todo.begin(), todo.end(), all[i]) != todo.end()) write_point(*all[i], (*rendered)[i], share);
        return;
      }
    }
    for (const PlanPoint* p : todo) render_one(*p);
  }

 private:
  void render_one(const PlanPoint& p) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::string scene = (fs::path(plan_scene_dir(dir_)) / plan_.scene).string();
    std::optional<service::RenderedPoint> r = service::render_point(
        scenes_, scene, plan_scene_dir(dir_), p.parameters, plan_.settings, InputLimits{}, nullptr);
    if (!r) throw std::runtime_error("point " + std::to_string(p.index) + " stopped before its image was complete");
    write_point(p, *r, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }

  // The point's files, then its record. `seconds`: its load, build and render (its share of a
  // one-pass render); the writing is added.
  void write_point(const PlanPoint& p, const service::RenderedPoint& r, double seconds) {
    const auto t0 = std::chrono::steady_clock::now();
    PointRecord record;
    record.index = p.index;
    record.task = p.task;
    record.parameters = p.parameters;
    record.reused_geometry = r.reused_geometry;
    record.render_seconds = r.result.stats.seconds;
    write_files(p, r, record);
    record.seconds = seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    record.host = host_;
    service::write_file_atomically(record_path(dir_, p), record_json(record), temp_name(p.stem() + ".json"));
    std::printf("point %u (%s): %.3f s\n", p.index, point_label(p.parameters).c_str(), record.seconds);
    std::fflush(stdout);
  }

  // Only the scene, the parameters and the render's counts go into the EXR, no clock or host:
  // a point rendered again is the same file.
  void write_files(const PlanPoint& p, const service::RenderedPoint& r, PointRecord& record) {
    nlohmann::ordered_json attribute;
    attribute["scene"] = plan_.source_scene;
    attribute["point"] = p.index;
    service::add_render_counts(attribute, p.parameters, r.spp, r.result.stats);
    const std::string attribute_text = service::render_record_text(attribute);
    for (v1::OutputKind kind : service::output_kinds(plan_.settings)) {
      const std::string name = kind == v1::RGB_EXR ? p.file : p.stem() + service::output_extension(kind);
      const std::string temp = temp_name(name);
      service::write_point_output(temp, kind, r, plan_.settings, attribute_text);
      record.files.push_back({v1::OutputKind_Name(kind), name, fs::file_size(temp), service::sha256_hex_file(temp)});
      service::commit_file(temp, (fs::path(results_) / name).string());
    }
  }

  // Unique per process, so that two runs of one task (a retry racing a straggler) never write
  // the same temporary file; hidden, so that nothing lists it.
  std::string temp_name(const std::string& name) const {
    return (fs::path(results_) / (".partial-" + host_ + "-" + std::to_string(::getpid()) + "-" + name)).string();
  }

  const Plan& plan_;
  const std::string dir_, results_, host_;
  service::SceneReuse scenes_;
};

}  // namespace

int sweep_run_command(int argc, char** argv) {
  const RunOptions o = parse(argc, argv);
  const Plan plan = read_plan(o.plan_dir);
  if (o.task >= plan.tasks)
    throw SweepInputError("task " + std::to_string(o.task) + " is not in the plan (tasks 0-" +
                          std::to_string(plan.tasks - 1) + ")");
  check_scene_files(plan, o.plan_dir);
  std::vector<const PlanPoint*> todo;
  size_t skipped = 0;
  for (const PlanPoint* p : plan.points_of_task(uint32_t(o.task))) {
    if (check_point(o.plan_dir, *p).state == PointState::Done) ++skipped;
    else todo.push_back(p);
  }
  const size_t stale = remove_stale_partials(plan_results_dir(o.plan_dir), host_name());
  if (stale > 0) std::printf("removed %zu temporary files left by killed runs on this host\n", stale);
  tbb::task_arena arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic);
  TaskRenderer renderer(plan, o.plan_dir);
  try {
    arena.execute([&] { renderer.render(plan.points_of_task(uint32_t(o.task)), todo); });
  } catch (const SceneError& e) {
    throw SweepInputError(e.what());
  }
  std::printf("task %lld: %zu points rendered, %zu already done\n", o.task, todo.size(), skipped);
  return 0;
}

}  // namespace spectra::cli
