#include "server/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace spectra::service {

void write_file_atomically(const std::string& path, const std::string& data, const std::string& temp_path) {
  const std::string temp = temp_path.empty() ? path + ".tmp" : temp_path;
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write '" + temp + "'");
  size_t written = 0;
  while (written < data.size()) {
    const ssize_t n = ::write(fd, data.data() + written, data.size() - written);
    if (n <= 0) {
      ::close(fd);
      throw std::runtime_error("cannot write '" + temp + "'");
    }
    written += size_t(n);
  }
  const bool synced = ::fsync(fd) == 0;
  ::close(fd);
  if (!synced) throw std::runtime_error("cannot flush '" + temp + "' to disk");
  std::filesystem::rename(temp, path);
}

void commit_file(const std::string& temp_path, const std::string& path) {
  const int fd = ::open(temp_path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open '" + temp_path + "'");
  ::fsync(fd);
  ::close(fd);
  std::filesystem::rename(temp_path, path);
}

}  // namespace spectra::service
