// `spectra sweep gather PLAN_DIR -o DIR`: what `spectra submit` writes, from a planned sweep's
// results: one EXR per point under the same name (hard-linked from PLAN_DIR/results, or copied
// where a link cannot be made), manifest.json and contact_sheet.png. Every file's SHA-256 is
// checked first. An incomplete sweep writes nothing and exits 1, printing the tasks to run again
// on stdout as the argument of a resubmission ("3,17,42" for sbatch --array=3,17,42).
#include <cstdio>
#include <filesystem>

#include "cli_args.h"
#include "png_rgb8.h"
#include "server/text_file.h"
#include "sweep_command.h"
#include "sweep_plan.h"
#include "sweep_progress.h"
#include "sweep_summary.h"

namespace spectra::cli {

namespace {

namespace fs = std::filesystem;

// A link shares the verified bytes without a copy; a folder on another file system gets one.
void link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::remove(to, ec);
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

}  // namespace

int sweep_gather_command(int argc, char** argv) {
  ArgReader args(argc, argv, 3);
  std::string plan_dir, out_dir;
  while (!args.done()) {
    const std::string a = args.next();
    if (a == "-o" || a == "--output") out_dir = args.value_of(a);
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option '" + a + "'");
    else if (plan_dir.empty()) plan_dir = a;
    else throw UsageError("more than one plan folder given");
  }
  if (plan_dir.empty()) throw UsageError("no plan folder given");
  if (out_dir.empty()) throw UsageError("no output folder given (-o DIR)");
  const Plan plan = read_plan(plan_dir);
  const SweepProgress progress = check_progress(plan, plan_dir);
  if (!progress.complete()) {
    std::fprintf(stderr, "spectra sweep gather: %zu of %zu points are not done (%zu missing, %zu corrupt); "
                 "run these tasks again: %s\n",
                 progress.missing.size() + progress.corrupt.size(), plan.points.size(), progress.missing.size(),
                 progress.corrupt.size(), progress.tasks_to_run().c_str());
    for (const auto& [point, problem] : progress.corrupt)
      std::fprintf(stderr, "spectra sweep gather: point %u (task %u): %s\n", point->index, point->task, problem.c_str());
    std::printf("%s\n", progress.tasks_to_run().c_str());
    return 1;
  }
  fs::create_directories(out_dir);
  const fs::path results = plan_results_dir(plan_dir);
  Manifest manifest;
  manifest.scene = plan.source_scene;
  manifest.job_id = plan.id;
  manifest.spp = plan.settings.spp();
  if (plan.settings.has_seed()) manifest.seed = plan.settings.seed();
  manifest.combine = plan.combine;
  std::vector<ContactTile> tiles;
  double seconds = 0;
  for (const auto& [point, record] : progress.done) {
    const RecordFile& exr = *record.file("RGB_EXR");
    link_or_copy(results / exr.name, fs::path(out_dir) / point->file);
    manifest.points.push_back({point->index, point->parameters, point->file, exr.size, exr.sha256, record.seconds,
                               record.reused_geometry});
    seconds += record.seconds;
    if (const RecordFile* png = record.file("PNG_PREVIEW")) {
      const std::string bytes = service::read_whole_file((results / png->name).string(), "preview");
      tiles.push_back({point_label(point->parameters), decode_png_rgb8(bytes, png->name)});
    }
  }
  write_sweep_summary(out_dir, manifest, tiles, "spectra sweep gather");
  std::printf("plan %s: %zu/%zu points gathered (%.2f s of rendering on the tasks' hosts) -> %s (manifest.json%s)\n",
              plan.id.c_str(), manifest.points.size(), plan.points.size(), seconds, out_dir.c_str(),
              manifest.contact_sheet.empty() ? "" : ", contact_sheet.png");
  return 0;
}

}  // namespace spectra::cli
