#pragma once
// Builds a RenderScene from a SceneDescription: only the plugins the scene names, each
// from its parameters, with every unread parameter reported as an error. Each plugin is
// built through its category's registry (plugin_registry.h), not by static self-registration.
#include <memory>
#include <string>
#include <vector>

#include "spectra/render/render_scene.h"
#include "spectra/scene/scene_description.h"

namespace spectra {

// Throws SceneError (file:line, parameter, reason) for anything the user can fix. With `cancel`,
// it is checked before each shape (mesh files are read there) and inside the BVH build, and a
// raised token ends the build with Cancelled, keeping nothing.
std::unique_ptr<RenderScene> build_scene(const SceneDescription& description, const CancelToken* cancel = nullptr);

// Parameter sweeps that change only materials or lights (Mitsuba 3's in-place parameter update,
// done here by rebuilding):
//
// geometry_key() serialises everything a RenderScene's shapes, BVH, camera, film, sampler and
// integrator are built from: every node and property except BSDF and emitter subtrees (and the
// bsdf, texture, spectrum and emitter declarations at scene level, which matter only through
// those subtrees). Two descriptions with equal keys differ at most in their BSDFs and emitters.
std::string geometry_key(const SceneDescription& description);

// What each material and light of a RenderScene is built from, as text: for shapes()[i] its BSDF
// subtree (shape_bsdfs[i]) and area emitter subtree (shape_emitters[i], empty when none), and
// for emitters()[j] its subtree. Two descriptions with equal geometry keys build equal BSDFs
// (emitters) where these keys are equal, so a sweep point differs from another only where its
// keys differ.
struct MaterialKeys {
  std::vector<std::string> shape_bsdfs, shape_emitters, emitters;
};
MaterialKeys material_keys(const SceneDescription& description);

// Rebuilds every BSDF and emitter of `scene` from `description`, keeping its shapes, meshes and
// BVH. `scene` must come from build_scene() of a description with the same geometry_key
// (std::invalid_argument otherwise). Validates like build_scene (SceneError naming file:line,
// e.g. a negative temperature); on any error the scene is left unchanged. Not thread-safe:
// nothing may render `scene` meanwhile. The result renders bit-identically to build_scene().
void rebuild_materials(RenderScene& scene, const SceneDescription& description);

// The plugin types build_scene understands, per category, for `spectra info` and errors.
std::string supported_plugins(const std::string& category);

}  // namespace spectra
