#pragma once
// The results of a planned sweep (sweep_plan.h): per point its files and, written after them
// and only once they are in place, its record PLAN_DIR/results/<stem>.json:
//   { "index": 3, "task": 1, "parameters": { "t": "0.3" },
//     "files": [ { "kind": "RGB_EXR", "name": "t=0.3.exr", "size": 1234, "sha256": "<64 hex>" },
//                { "kind": "PNG_PREVIEW", "name": "t=0.3.png", ... } ],
//     "seconds": 1.25, "render_seconds": 1.2, "host": "node07", "reused_geometry": false }
// A point is done when its record reads back, belongs to it, and every file it lists has the
// listed size and SHA-256. A point without a record is missing (never started, or killed before
// its files were all in place: a partial file has a temporary name and no record). Anything else
// is corrupt: the point is rendered again by its task's next run.
#include <cstdint>
#include <string>
#include <vector>

#include "sweep_plan.h"

namespace spectra::cli {

struct RecordFile {
  std::string kind;  // spectra.v1.OutputKind name: "RGB_EXR", "PNG_PREVIEW"
  std::string name;  // in PLAN_DIR/results
  uint64_t size = 0;
  std::string sha256;
};

struct PointRecord {
  uint32_t index = 0, task = 0;
  ParameterList parameters;
  std::vector<RecordFile> files;
  double seconds = 0;         // load, build, render and write, on `host`
  double render_seconds = 0;  // of which the render loop
  std::string host;
  bool reused_geometry = false;
  const RecordFile* file(const std::string& kind) const;
};

std::string record_path(const std::string& plan_dir, const PlanPoint& point);
std::string record_json(const PointRecord& record);

enum class PointState { Done, Missing, Corrupt };

struct PointCheck {
  PointState state = PointState::Missing;
  std::string problem;  // why it is corrupt
  PointRecord record;   // when done
};

PointCheck check_point(const std::string& plan_dir, const PlanPoint& point);

// "3,17,42": the tasks of the points that are not done, ascending, each once (the argument of
// sbatch --array for a resubmission).
std::string task_list(const std::vector<uint32_t>& tasks);

}  // namespace spectra::cli
