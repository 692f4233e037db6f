#pragma once
// The files a scene references, so that a client can send a scene to a render server together
// with everything it reads (`spectra submit` uploads them as the job's assets).
//
// A scene reads files in two ways. The loader reads `include`d XML files and spectrum files
// while parsing (SceneDescription::files_read). Plugins read the rest when the scene is built,
// each through a string parameter named `filename` (Mitsuba 3's convention for every file a
// plugin reads: the obj/ply/serialized meshes, bitmap textures, envmaps), resolved by
// SceneNode::get_path. This lists both without building anything.
#include <string>
#include <vector>

#include "spectra/scene/scene_description.h"

namespace spectra {

// Absolute, lexically normal paths, each once, in first-reference order (included files and
// spectrum files first, then `filename` parameters depth first through the tree). A `filename`
// that does not resolve is a SceneError naming its file:line, exactly as get_path reports it.
// A file outside the scene's allowed folder (SceneNode::root_dir) is listed all the same, so that
// `spectra submit` can name it; get_path refuses it when the scene is built.
// Marks nothing used, so check_all_used() after a build is unaffected.
std::vector<std::string> referenced_files(const SceneDescription& desc);

}  // namespace spectra
