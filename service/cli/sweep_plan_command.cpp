// `spectra sweep plan SCENE.xml [--sweep ...]... [--zip] [--spp N] [--seed S] [--exposure STOPS]
// [--root DIR] [--points-per-task K] -o PLAN_DIR`: checks the whole sweep as the service does
// (every point loads and builds), copies the scene and its files into PLAN_DIR/scene and writes
// PLAN_DIR/plan.json (sweep_plan.h).
#include <cstdio>
#include <filesystem>
#include <random>

#include "commands.h"
#include "scene_assets.h"
#include "server/atomic_file.h"
#include "server/service_error.h"
#include "server/sha256.h"
#include "server/sweep_validation.h"
#include "server/text_file.h"
#include "sweep_command.h"
#include "sweep_plan.h"
#include "sweep_request.h"

namespace spectra::cli {

namespace {

namespace fs = std::filesystem;

constexpr size_t kAssetSweepSets = 64;        // as spectra submit: parameter sets tried for files
constexpr uint32_t kMaxPlanPoints = 1000000;  // a plan.json of about 100 MB

struct PlanOptions : SweepRequest {
  std::string out_dir;
  uint32_t points_per_task = 1;
};

PlanOptions parse(int argc, char** argv) {
  ArgReader args(argc, argv, 3);
  PlanOptions o;
  while (!args.done()) {
    const std::string a = args.next();
    if (read_sweep_request_arg(a, args, o)) continue;
    if (a == "--points-per-task") o.points_per_task = uint32_t(parse_integer(a, args.value_of(a), 1, kMaxPlanPoints));
    else if (a == "-o" || a == "--output") o.out_dir = args.value_of(a);
    else throw UsageError("unknown option '" + a + "'");
  }
  check_sweep_request(o);
  if (o.out_dir.empty()) throw UsageError("no plan folder given (-o PLAN_DIR)");
  return o;
}

std::string new_plan_id() {
  std::mt19937_64 rng{std::random_device{}()};
  char buf[32];
  std::snprintf(buf, sizeof buf, "plan-%012llx", (unsigned long long)(rng() & 0xffffffffffffull));
  return buf;
}

// Copies `from` to PLAN_DIR/scene/<name> and describes the copy.
PlanFile copy_scene_file(const std::string& from, const std::string& name, const std::string& plan_dir) {
  const std::string data = service::read_whole_file(from, "scene file");
  const fs::path to = fs::path(plan_scene_dir(plan_dir)) / name;
  fs::create_directories(to.parent_path());
  service::write_file_atomically(to.string(), data);
  return {name, data.size(), service::sha256_hex(data)};
}

}  // namespace

int sweep_plan_command(int argc, char** argv) {
  const PlanOptions o = parse(argc, argv);
  std::error_code ec;
  if (fs::exists(plan_path(o.out_dir), ec))
    throw SweepInputError("'" + o.out_dir + "' already holds a plan; plan into a new folder");

  Plan plan;
  plan.id = new_plan_id();
  plan.source_scene = o.scene;
  plan.combine = o.zip ? "zip" : "grid";
  plan.settings = render_settings(o);
  std::vector<service::SweepPoint> points;
  SceneAssets assets;
  try {
    points = service::expand_sweep(sweep_message(o.sweep, o.zip), kMaxPlanPoints);
    plan.scene = upload_name(o.scene, o.root);
    assets = collect_scene_assets(o.scene, asset_override_sets(o.sweep, kAssetSweepSets), o.root);
  } catch (const service::ServiceError& e) {
    throw SweepInputError(e.what());
  } catch (const AssetError& e) {
    throw SweepInputError(e.what());
  }

  fs::create_directories(o.out_dir);
  plan.files.push_back(copy_scene_file(o.scene, plan.scene, o.out_dir));
  for (const SceneAsset& f : assets.files) plan.files.push_back(copy_scene_file(f.path, f.name, o.out_dir));

  // Every point from the copy, as `sweep run` will load it: a file the scene reads but the
  // copy lacks is found here.
  service::ServiceLimits limits;
  limits.max_resolution = UINT32_MAX;
  limits.max_spp = UINT32_MAX;
  limits.input = InputLimits{};
  service::SceneReuse scenes;
  const std::string scene_path = (fs::path(plan_scene_dir(o.out_dir)) / plan.scene).string();
  try {
    service::validate_sweep_points(scenes, scene_path, plan_scene_dir(o.out_dir), points, plan.settings, limits, {},
                                   {});
  } catch (const service::ServiceError& e) {
    fs::remove_all(plan_scene_dir(o.out_dir), ec);
    throw SweepInputError(e.what());
  }
  scenes.release();

  std::vector<ParameterList> params(points.begin(), points.end());
  const std::vector<std::string> names = point_file_names(params, ".exr");
  plan.points_per_task = o.points_per_task;
  plan.tasks = uint32_t((points.size() + o.points_per_task - 1) / o.points_per_task);
  for (size_t i = 0; i < points.size(); ++i)
    plan.points.push_back({uint32_t(i), uint32_t(i / o.points_per_task), params[i], names[i]});
  fs::create_directories(plan_results_dir(o.out_dir));
  service::write_file_atomically(plan_path(o.out_dir), plan_json(plan));
  std::printf("plan %s: %zu points in %u tasks (%u per task), scene and %zu files -> %s; run tasks 0-%u\n",
              plan.id.c_str(), plan.points.size(), plan.tasks, plan.points_per_task, assets.files.size(),
              o.out_dir.c_str(), plan.tasks - 1);
  return 0;
}

}  // namespace spectra::cli
