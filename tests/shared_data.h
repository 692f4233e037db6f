#pragma once
// The project's shared data (../shared: third-party scenes and meshes) lies outside the
// repository. A suite that needs it skips, saying what is missing, on a machine without it; under
// CI (the environment variable CI=true) the absence is a failure, so that CI cannot pass by
// skipping these suites.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace spectra::test {

// True when `path` is missing (the caller then skips); records a failure first under CI.
inline bool shared_data_missing(const std::filesystem::path& path) {
  if (std::filesystem::exists(path)) return false;
  const char* ci = std::getenv("CI");
  if (ci && std::string(ci) == "true")
    ADD_FAILURE() << path << " is missing: CI must run the suites that read ../shared";
  return true;
}

}  // namespace spectra::test
