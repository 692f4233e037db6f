#pragma once
// A folder of its own for the files a test binary writes: made when constructed, removed with all
// it holds when destroyed. The process id in its name keeps concurrent runs (ctest -j) apart.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace spectra::test {

class TempFolder {
 public:
  explicit TempFolder(const std::string& prefix)
      : path_(std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;  // a leftover folder must not fail a test binary at exit
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The one TempFolder of a test binary, made on first use and removed at exit; `prefix` names it
// (the first call's prefix is the one used).
inline const std::string& binary_temp_folder(const std::string& prefix) {
  static const TempFolder dir(prefix);
  static const std::string path = dir.path().string();
  return path;
}

}  // namespace spectra::test
