#include "spectra/scene/scene_files.h"

#include <set>

#include "scene/scene_paths.h"

namespace spectra {

std::vector<std::string> referenced_files(const SceneDescription& desc) {
  std::vector<std::string> files;
  std::set<std::string> seen;
  const auto add = [&](const std::string& path) {
    if (seen.insert(path).second) files.push_back(path);
  };
  for (const std::string& f : desc.files_read) add(f);
  if (!desc.root) return files;

  // Iterative depth-first walk; a node shared through `ref`s is visited once (the loader has
  // already rejected reference cycles and bounded the depth).
  std::set<const SceneNode*> visited;
  std::vector<const SceneNode*> stack = {desc.root.get()};
  while (!stack.empty()) {
    const SceneNode* node = stack.back();
    stack.pop_back();
    if (!node || !visited.insert(node).second) continue;
    for (const Property& p : node->properties)
      if (p.name == "filename" && p.type == PropertyType::String)
        add(scene::resolve_relative_file(p.text, node->file_dirs(), p.loc,
                                         "parameter 'filename' of " + node->describe(),
                                         node->root_dir));
    // Reverse, so that children are visited in document order.
    for (auto it = node->children.rbegin(); it != node->children.rend(); ++it)
      stack.push_back(it->get());
  }
  return files;
}

}  // namespace spectra
