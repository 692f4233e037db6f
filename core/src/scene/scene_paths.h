#pragma once
// File-path rules for scenes (private to core/src/scene). A scene names files by relative paths
// only, looked up in the `<path>` folders and the scene folder, and each must resolve, symbolic
// links followed, inside the allowed folder (the loader's sandbox, else the scene folder), however
// it climbs with `..` on the way. That keeps a scene portable (it can be zipped and uploaded as-is) and keeps
// an uploaded scene from reading other files on a render server.
#include <string>
#include <vector>

#include "spectra/scene/scene_error.h"

namespace spectra::scene {

// `what` names the parameter in errors, e.g. "parameter 'filename' of shape 'obj'".
// Tries each of `dirs` in order; returns the first existing regular file as an absolute,
// lexically normal path. SceneError (at `loc`) when `value` is empty or absolute, or no
// candidate exists. `root` is the allowed folder (SceneNode::root_dir) when there is one: then
// `value` may climb with `..` (Mitsuba's test scenes name `../../ply/x.ply`), and the caller's
// require_inside_root() decides, on the resolved file, whether it stays inside. Without one
// nothing would check that later, so `..` out of the folder is refused here.
std::string resolve_relative_file(const std::string& value, const std::vector<std::string>& dirs,
                                  const SourceLocation& loc, const std::string& what,
                                  const std::string& root);

// Absolute, lexically normal form of `path` (relative paths are taken from the working dir).
std::string absolute_normal(const std::string& path);

// Is `path` (absolute, normal) equal to or inside folder `dir` (absolute, normal)? Lexical: it
// does not follow symbolic links.
bool is_inside(const std::string& path, const std::string& dir);

// `path` with every symbolic link resolved (std::filesystem::weakly_canonical: the part that
// exists is resolved, the rest kept), absolute and normal.
std::string resolved(const std::string& path);

// The one rule for every file and folder a scene reads: it must resolve, symbolic links
// followed, inside `root` (resolved()): the caller's sandbox (a server's upload folder), or
// else the scene folder. The lexical checks above cannot see a link inside the folder that
// points out of it, or a `<path value="..">` folder. SceneError at `loc` naming `what` (the
// parameter or element), the file as the scene wrote it and the folder it left.
void require_inside_root(const std::string& path, const std::string& root,
                         const SourceLocation& loc, const std::string& what,
                         const std::string& as_written);

}  // namespace spectra::scene
