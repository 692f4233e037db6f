#pragma once
// Timing helpers shared by the benchmarks: thread CPU time, and the median of repeated runs.
#include <algorithm>
#include <ctime>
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

}  // namespace spectra::bench
