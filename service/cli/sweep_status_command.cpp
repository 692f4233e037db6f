// `spectra sweep status PLAN_DIR`: how far a planned sweep is: its done, missing and corrupt
// points (sweep_results.h) and the tasks to run again. Exit 0 whatever the progress.
//
//   plan plan-1a2b3c4d5e6f: 16 points in 8 tasks: 14 done, 2 missing, 0 corrupt
//   missing: point 6 (task 3), point 7 (task 3)
//   tasks to run: 3
#include <cstdio>

#include "cli_args.h"
#include "sweep_command.h"
#include "sweep_plan.h"
#include "sweep_progress.h"

namespace spectra::cli {

int sweep_status_command(int argc, char** argv) {
  ArgReader args(argc, argv, 3);
  std::string plan_dir;
  while (!args.done()) {
    const std::string a = args.next();
    if (!a.empty() && a[0] == '-') throw UsageError("unknown option '" + a + "'");
    if (!plan_dir.empty()) throw UsageError("more than one plan folder given");
    plan_dir = a;
  }
  if (plan_dir.empty()) throw UsageError("no plan folder given");
  const Plan plan = read_plan(plan_dir);
  const SweepProgress progress = check_progress(plan, plan_dir);
  std::printf("plan %s: %zu points in %u tasks: %zu done, %zu missing, %zu corrupt\n", plan.id.c_str(),
              plan.points.size(), plan.tasks, progress.done.size(), progress.missing.size(), progress.corrupt.size());
  if (!progress.missing.empty()) {
    std::printf("missing:");
    for (size_t i = 0; i < progress.missing.size(); ++i) {
      const PlanPoint& p = *progress.missing[i];
      std::printf("%s point %u (task %u)", i ? "," : "", p.index, p.task);
    }
    std::printf("\n");
  }
  for (const auto& [point, problem] : progress.corrupt)
    std::printf("corrupt: point %u (task %u): %s\n", point->index, point->task, problem.c_str());
  if (!progress.complete()) std::printf("tasks to run: %s\n", progress.tasks_to_run().c_str());
  return 0;
}

}  // namespace spectra::cli
