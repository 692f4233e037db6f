#pragma once
// Reading the parameters of `principled` and `principledthin` (Mitsuba 3's names, defaults and
// ranges; the tables are in spectra/bsdfs/principled.h and principledthin.h). Every weight is a
// float or a texture read through eval_float, refused outside [0, 1] (diff_trans: [0, 2]) with a
// SceneError at its file:line; base_color is a reflectance (an rgb is upsampled as for `diffuse`).
#include <memory>
#include <string>
#include <vector>

#include "spectra/scene/plugin_registry.h"
#include "spectra/scene/scene_description.h"
#include "spectra/textures/texture.h"

namespace spectra {

// A weight that may vary over the surface, and whether it can be non-zero anywhere: a lobe whose
// weight is 0 everywhere is left out, as Mitsuba leaves out a lobe whose float parameter is 0
// (principledhelpers.h, get_flag).
struct PrincipledWeight {
  std::shared_ptr<const Texture> texture;
  bool active = false;
  float at(const SurfaceInteraction& si) const { return active ? texture->eval_float(si) : 0.0f; }
};

// What both plugins read.
struct PrincipledCommon {
  std::shared_ptr<const Texture> base_color, roughness;
  PrincipledWeight anisotropic, spec_trans, spec_tint, sheen, sheen_tint, flatness;
};

PrincipledCommon read_principled_common(const SceneNode& node);
// The parameter table: the rows of what both plugins read, then a plugin's own.
std::vector<ParameterDoc> principled_docs(const std::vector<ParameterDoc>& own);
// "base_color=..., roughness=...", then ", name=..." for each weight in use, for to_string().
std::string describe_principled_common(const PrincipledCommon& c);
// ", name=texture" when the weight is in use, else nothing.
std::string describe_weight(const char* name, const PrincipledWeight& w);
// A weight parameter in [min_allowed, max_allowed] (default 0).
PrincipledWeight read_principled_weight(const SceneNode& node, const std::string& name,
                                        float max_allowed = 1.0f);
// A sampling rate (a plain float ≥ 0, default 1).
float read_sampling_rate(const SceneNode& node, const std::string& name);

}  // namespace spectra
