#include "sweep_command.h"

#include <cstdio>
#include <cstring>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "server/text_file.h"
#include "sweep_plan.h"

namespace spectra::cli {

int sweep_command(int argc, char** argv) {
  if (argc < 3) throw UsageError("sweep needs a subcommand: plan, run, status or gather");
  const std::string sub = argv[2];
  try {
    if (sub == "plan") return sweep_plan_command(argc, argv);
    if (sub == "run") return sweep_run_command(argc, argv);
    if (sub == "status") return sweep_status_command(argc, argv);
    if (sub == "gather") return sweep_gather_command(argc, argv);
  } catch (const SweepInputError& e) {
    std::fprintf(stderr, "spectra sweep %s: %s\n", sub.c_str(), e.what());
    return 2;
  } catch (const PlanError& e) {
    std::fprintf(stderr, "spectra sweep %s: %s\n", sub.c_str(), e.what());
    return 2;
  } catch (const service::FileReadError& e) {
    std::fprintf(stderr, "spectra sweep %s: %s\n", sub.c_str(), e.what());
    return 2;
  }
  throw UsageError("unknown sweep subcommand '" + sub + "' (plan, run, status or gather)");
}

}  // namespace spectra::cli
