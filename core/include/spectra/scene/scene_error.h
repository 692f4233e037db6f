#pragma once
// Bad-input errors. Every message names where the problem is (file:line) and, where there is
// one, the parameter, so a user can fix a scene without reading our code. The CLI maps these to
// exit code 2; anything else is an internal error (exit code 1).
#include <stdexcept>
#include <string>

namespace spectra {

struct SourceLocation {
  std::string file;  // as the user named it (path of the scene or included file)
  int line = 0;      // 1-based; 0 when unknown
  std::string to_string() const { return line > 0 ? file + ":" + std::to_string(line) : file; }
};

class SceneError : public std::runtime_error {
 public:
  explicit SceneError(const std::string& message) : std::runtime_error(message) {}
  SceneError(const SourceLocation& loc, const std::string& message)
      : std::runtime_error(loc.to_string() + ": " + message) {}
};

}  // namespace spectra
