#pragma once
// Every point of a plan checked (sweep_results.h): what `status` lists and `gather` needs.
#include <string>
#include <utility>
#include <vector>

#include "sweep_plan.h"
#include "sweep_results.h"

namespace spectra::cli {

struct SweepProgress {
  std::vector<std::pair<const PlanPoint*, PointRecord>> done;
  std::vector<const PlanPoint*> missing;
  std::vector<std::pair<const PlanPoint*, std::string>> corrupt;  // with the problem
  bool complete() const { return missing.empty() && corrupt.empty(); }
  std::string tasks_to_run() const;  // "3,17,42"
};

SweepProgress check_progress(const Plan& plan, const std::string& plan_dir);

}  // namespace spectra::cli
