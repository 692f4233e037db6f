#pragma once
// Timing helpers shared by the benchmarks: thread CPU time, and the median of repeated runs.
#include <sys/resource.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

namespace spectra::bench {

// This thread's CPU time in ns: the machine is shared by several users, and wall-clock time would
// count the slices in which other processes ran.
inline double thread_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * double(t.tv_sec) + double(t.tv_nsec);
}

// The median of `v` (the upper one of an even count), robust to the runs a disturbance slowed.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// CPU seconds of the whole process (all its threads), user and system.
inline double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// The 1-, 5- and 15-minute load averages as /proc/loadavg gives them ("?" where it cannot be read).
inline std::string load_averages() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a.empty() ? "?" : a + " " + b + " " + c;
}

}  // namespace spectra::bench
