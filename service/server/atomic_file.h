#pragma once
// Files that appear whole or not at all: written under a temporary name, flushed to disk
// (fsync) and renamed into place, so that a crash or a killed process never leaves a partial
// file under the final name.
#include <string>

namespace spectra::service {

// Writes `data` to `temp_path` (default `path` + ".tmp"), fsyncs it and renames it to `path`;
// std::runtime_error.
void write_file_atomically(const std::string& path, const std::string& data, const std::string& temp_path = "");
// Flushes an already written `temp_path` to disk and renames it to `path`.
void commit_file(const std::string& temp_path, const std::string& path);

}  // namespace spectra::service
