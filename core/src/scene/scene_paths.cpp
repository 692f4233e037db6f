#include "scene/scene_paths.h"

#include <filesystem>
#include <system_error>

namespace spectra::scene {

namespace fs = std::filesystem;

std::string absolute_normal(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(path), ec);
  if (ec) p = fs::path(path);
  return p.lexically_normal().string();
}

bool is_inside(const std::string& path, const std::string& dir) {
  const fs::path p(path), d(dir);
  auto pi = p.begin();
  for (auto di = d.begin(); di != d.end(); ++di) {
    // A trailing separator shows up as an empty last component; it does not narrow the folder.
    if (di->empty()) continue;
    if (pi == p.end() || *pi != *di) return false;
    ++pi;
  }
  return true;
}

std::string resolved(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::path(absolute_normal(path)), ec);
  return ec ? absolute_normal(path) : p.lexically_normal().string();
}

void require_inside_root(const std::string& path, const std::string& root,
                         const SourceLocation& loc, const std::string& what,
                         const std::string& as_written) {
  const std::string real = resolved(path);
  if (is_inside(real, root)) return;
  const std::string via = real == absolute_normal(path) ? "" : " (through a symbolic link)";
  throw SceneError(loc, what + ": '" + as_written + "' resolves to '" + real + "'" + via +
                            ", which lies outside the allowed folder '" + root +
                            "'; a scene may read only files inside its own folder (or the "
                            "folder a server allows)");
}

std::string resolve_relative_file(const std::string& value, const std::vector<std::string>& dirs,
                                  const SourceLocation& loc, const std::string& what,
                                  const std::string& root) {
  if (value.empty()) throw SceneError(loc, what + ": the file name is empty");
  const fs::path rel(value);
  if (rel.is_absolute() || rel.has_root_name() || rel.has_root_directory())
    throw SceneError(loc, what + ": '" + value +
                              "' is an absolute path; scene files must be named relative to the "
                              "scene folder");
  const fs::path normal = rel.lexically_normal();
  const bool climbs = !normal.empty() && *normal.begin() == "..";
  if (climbs && root.empty())
    throw SceneError(loc, what + ": '" + value +
                              "' leaves the scene folder; files must stay inside the folder of "
                              "the scene (or of a <path> folder)");
  std::string looked, outside;
  for (const std::string& dir : dirs) {
    const fs::path candidate = (fs::path(dir) / normal).lexically_normal();
    // A name that climbs out of the allowed folder is refused before the file system is asked,
    // so that a scene on a server cannot learn which files exist outside its folder. `..` is
    // taken from the folder with its links resolved, as the kernel takes it.
    if (climbs) {
      const std::string lands = (fs::path(resolved(dir)) / normal).lexically_normal().string();
      if (!is_inside(lands, root)) {
        if (outside.empty()) outside = lands;
        continue;
      }
    }
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
    if (fs::is_directory(candidate, ec))
      throw SceneError(loc, what + ": '" + value + "' is a folder, expected a file");
    looked += (looked.empty() ? "" : ", ") + dir;
  }
  if (!outside.empty())
    throw SceneError(loc, what + ": '" + value + "' leads to '" + outside + "', which lies outside the allowed folder '" +
                              root + "'; a scene may read only files inside its own folder (or the folder a server allows)");
  throw SceneError(loc, what + ": file '" + value + "' not found (looked in " + looked + ")");
}

}  // namespace spectra::scene
