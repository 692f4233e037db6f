#pragma once
// The files `spectra submit` uploads with a scene: every file the scene references (included XML,
// meshes, textures, spectrum files; spectra/scene/scene_files.h), each under its path relative to the
// scene's folder, which is the name the server stores it under in the job's upload folder.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace spectra::cli {

struct SceneAsset {
  std::string name;  // relative to the scene folder (or --root), '/'-separated, no "..": "meshes/tri.obj"
  std::string path;  // absolute path on this machine
};

struct SceneAssets {
  std::vector<SceneAsset> files;  // sorted by name, each once
  // The first error met when loading the scene locally, when it loaded under no override set
  // and not with its own defaults either ("" otherwise). The scene is still uploaded, so that
  // the server reports the problem authoritatively.
  std::string local_error;
};

// A referenced file outside the scene folder cannot be named by a relative upload path.
struct AssetError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Loads `scene_path` once per override set (scene_description.h; nothing is built), or with its
// own defaults when no set loads, and collects the union of the files it references, named
// relative to `root_dir` (--root; the scene's folder when empty), which is also the loader's
// sandbox. AssetError for a referenced file outside that folder (e.g. through
// `<path value="../common"/>` without a --root that holds it).
SceneAssets collect_scene_assets(const std::string& scene_path,
                                 const std::vector<std::map<std::string, std::string>>& override_sets,
                                 const std::string& root_dir = "");
// The scene's upload name: its file name, or under a `root_dir` its path relative to it
// ("scenes/hello.xml"). AssetError when the scene lies outside root_dir.
std::string upload_name(const std::string& scene_path, const std::string& root_dir);

}  // namespace spectra::cli
