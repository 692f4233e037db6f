#pragma once
// `spectra sweep plan|run|status|gather`: a sweep split into indexed tasks for a batch engine
// (sweep_plan.h). sweep_command() dispatches and maps errors to exit codes: 2 for bad input
// (SweepInputError, PlanError, an unreadable file), 1 for an internal error.
#include <stdexcept>

namespace spectra::cli {

// Bad input of a sweep subcommand (exit 2), with the message.
struct SweepInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int sweep_plan_command(int argc, char** argv);    // argv[2] == "plan"
int sweep_run_command(int argc, char** argv);     // argv[2] == "run"
int sweep_status_command(int argc, char** argv);  // argv[2] == "status"
int sweep_gather_command(int argc, char** argv);  // argv[2] == "gather"

}  // namespace spectra::cli
