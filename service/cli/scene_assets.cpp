#include "scene_assets.h"

#include <filesystem>
#include <set>

#include "root_hint.h"
#include "spectra/scene/scene_description.h"
#include "spectra/scene/scene_files.h"

namespace spectra::cli {

namespace fs = std::filesystem;

namespace {

fs::path upload_folder(const std::string& scene_path, const std::string& root_dir) {
  std::error_code ec;
  if (!root_dir.empty()) return fs::absolute(fs::path(root_dir), ec).lexically_normal();
  return fs::absolute(fs::path(scene_path), ec).parent_path().lexically_normal();
}

}  // namespace

std::string upload_name(const std::string& scene_path, const std::string& root_dir) {
  if (root_dir.empty()) return fs::path(scene_path).filename().string();
  std::error_code ec;
  const fs::path scene = fs::absolute(fs::path(scene_path), ec).lexically_normal();
  const fs::path rel = scene.lexically_relative(upload_folder(scene_path, root_dir));
  if (rel.empty() || *rel.begin() == "..")
    throw AssetError("the scene '" + scene_path + "' lies outside the folder given with --root ('" + root_dir + "')");
  return rel.generic_string();
}

SceneAssets collect_scene_assets(const std::string& scene_path,
                                 const std::vector<std::map<std::string, std::string>>& override_sets,
                                 const std::string& root_dir) {
  SceneAssets out;
  const fs::path folder = upload_folder(scene_path, root_dir);
  std::map<std::string, std::string> by_name;  // name -> absolute path
  // The scene's own defaults come last: when the sweep is what breaks the scene (an unknown
  // parameter), its files still go up, and the server names the real problem.
  std::vector<std::map<std::string, std::string>> sets = override_sets;
  sets.emplace_back();
  bool loaded = false;
  for (const auto& overrides : sets) {
    if (loaded && overrides.empty()) break;
    std::vector<std::string> files;
    try {
      files = referenced_files(load_scene_description(scene_path, overrides, root_dir));
      loaded = true;
    } catch (const SceneError& e) {
      // Such a file would not be uploaded, and the server's refusal could not say why.
      if (is_outside_root_error(e.what())) throw AssetError(with_root_hint(e.what()));
      if (out.local_error.empty()) out.local_error = e.what();
      continue;
    }
    for (const std::string& f : files) {
      const fs::path rel = fs::path(f).lexically_relative(folder);
      if (rel.empty() || *rel.begin() == "..")
        throw AssetError("the scene references '" + f + "', which lies outside the " +
                         (root_dir.empty() ? "scene folder '" : "--root folder '") + folder.string() +
                         "'; spectra submit uploads files under their path relative to that folder, "
                         "so move it inside or give --root DIR, a folder holding the scene and its files");
      by_name.emplace(rel.generic_string(), f);
    }
  }
  if (loaded) out.local_error.clear();
  for (const auto& kv : by_name) out.files.push_back({kv.first, kv.second});
  return out;
}

}  // namespace spectra::cli
