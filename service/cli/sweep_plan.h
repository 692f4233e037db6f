#pragma once
// A sweep split into indexed tasks for a batch engine (Slurm job arrays, Kubernetes Indexed
// Jobs): the folder that `spectra sweep plan` writes and `run`, `status` and `gather` read.
//
//   PLAN_DIR/plan.json          this Plan as JSON (below)
//   PLAN_DIR/scene/             the scene and every file it references, under their upload names
//   PLAN_DIR/results/           per point: its EXR and PNG, then <stem>.json, its record
//
// plan.json:
//   { "format": "spectra-sweep-plan/1", "id": "plan-1a2b3c4d5e6f", "scene": "box.xml",
//     "source_scene": "scenes/box.xml", "combine": "grid",
//     "files": [ { "name": "box.xml", "size": 812, "sha256": "<64 hex>" }, ... ],
//     "settings": { <spectra.v1.RenderSettings as protobuf JSON> },
//     "points_per_task": 2, "tasks": 8,
//     "points": [ { "index": 0, "task": 0, "parameters": { "t": "0.1" }, "file": "t=0.1.exr" }, ... ] }
// Task i renders points [i·points_per_task, (i+1)·points_per_task). File names are those of
// `spectra submit` (manifest.h), so `gather` writes the same folder as `submit`.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "manifest.h"
#include "spectra/v1/render.pb.h"

namespace spectra::cli {

// A plan folder that cannot be used as one (exit 2): names the file and the reason.
struct PlanError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct PlanFile {
  std::string name;  // relative to PLAN_DIR/scene
  uint64_t size = 0;
  std::string sha256;
};

struct PlanPoint {
  uint32_t index = 0, task = 0;
  ParameterList parameters;  // in sweep-axis order
  std::string file;          // the EXR's name, as `spectra submit` names it
  std::string stem() const;  // `file` without ".exr": the record is stem + ".json", the PNG stem + ".png"
};

struct Plan {
  std::string id, scene, source_scene, combine = "grid";
  std::vector<PlanFile> files;
  v1::RenderSettings settings;
  uint32_t points_per_task = 1, tasks = 0;
  std::vector<PlanPoint> points;

  std::vector<const PlanPoint*> points_of_task(uint32_t task) const;
};

std::string plan_path(const std::string& plan_dir);           // PLAN_DIR/plan.json
std::string plan_scene_dir(const std::string& plan_dir);      // PLAN_DIR/scene
std::string plan_results_dir(const std::string& plan_dir);    // PLAN_DIR/results

std::string plan_json(const Plan& plan);
// PlanError naming plan.json and the field for a missing, unreadable or inconsistent plan.
Plan read_plan(const std::string& plan_dir);

}  // namespace spectra::cli
