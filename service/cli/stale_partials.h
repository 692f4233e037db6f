#pragma once
// A task killed while writing leaves its temporary files (".partial-<host>-<pid>-<name>", see
// sweep_run_command.cpp) in the results folder: listed nowhere and harmless, but they pile up on
// shared storage with every preempted job. A new run on the same host removes those whose process
// is gone; another host's cannot be checked from here and stay, as does any whose writer still runs.
#include <cstddef>
#include <string>

namespace spectra::cli {

// The number of files removed from `results_dir`.
size_t remove_stale_partials(const std::string& results_dir, const std::string& host);

}  // namespace spectra::cli
