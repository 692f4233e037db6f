#include "sweep_progress.h"

namespace spectra::cli {

std::string SweepProgress::tasks_to_run() const {
  std::vector<uint32_t> tasks;
  for (const PlanPoint* p : missing) tasks.push_back(p->task);
  for (const auto& c : corrupt) tasks.push_back(c.first->task);
  return task_list(tasks);
}

SweepProgress check_progress(const Plan& plan, const std::string& plan_dir) {
  SweepProgress out;
  for (const PlanPoint& p : plan.points) {
    PointCheck c = check_point(plan_dir, p);
    if (c.state == PointState::Done) out.done.emplace_back(&p, std::move(c.record));
    else if (c.state == PointState::Missing) out.missing.push_back(&p);
    else out.corrupt.emplace_back(&p, c.problem);
  }
  return out;
}

}  // namespace spectra::cli
