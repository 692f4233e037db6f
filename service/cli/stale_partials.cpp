#include "stale_partials.h"

#include <signal.h>

#include <cerrno>
#include <filesystem>
#include <system_error>

namespace spectra::cli {

namespace fs = std::filesystem;

namespace {

// The writer's pid in ".partial-<host>-<pid>-<name>", or -1 when the name is not one of this
// host's temporary files.
long writer_pid(const std::string& file, const std::string& host) {
  const std::string prefix = ".partial-" + host + "-";
  if (file.compare(0, prefix.size(), prefix) != 0) return -1;
  long pid = 0;
  size_t i = prefix.size();
  for (; i < file.size() && file[i] >= '0' && file[i] <= '9' && pid < (1L << 40); ++i) pid = pid * 10 + (file[i] - '0');
  if (i == prefix.size() || i >= file.size() || file[i] != '-' || pid <= 0) return -1;
  return pid;
}

bool process_is_gone(long pid) { return ::kill(pid_t(pid), 0) != 0 && errno == ESRCH; }

}  // namespace

size_t remove_stale_partials(const std::string& results_dir, const std::string& host) {
  size_t removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(results_dir, ec)) {
    const long pid = writer_pid(entry.path().filename().string(), host);
    if (pid > 0 && process_is_gone(pid) && fs::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

}  // namespace spectra::cli
