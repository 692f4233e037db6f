#pragma once
// The parameters Mitsuba 3's projective sensors share (its ProjectiveCamera and parse_fov in
// src/render/sensor.cpp): the field of view from fov/fov_axis or a 35 mm focal length, the clip
// distances and the focus distance, read and checked in one place for every sensor plugin.
#include <vector>

#include "spectra/render/camera.h"
#include "spectra/render/film.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

struct FieldOfView {
  double degrees = 0;
  FovAxis axis = FovAxis::X;
};
// fov (along fov_axis) or focal_length (default 50mm): SceneError at the parameter otherwise.
FieldOfView read_field_of_view(const SceneNode& node, const FilmSettings& film);

struct ClipRange {
  double near_clip = 0.01, far_clip = 10000;
  double focus_distance = 10000;  // default far_clip, as Mitsuba's
};
// near_clip, far_clip and focus_distance: 0 < near_clip < far_clip, focus_distance > 0.
ClipRange read_clip_range(const SceneNode& node);

// The rows of docs/plugins.md for the parameters above.
std::vector<ParameterDoc> field_of_view_docs();
std::vector<ParameterDoc> clip_range_docs(const char* focus_distance_meaning);

// Mitsuba 3 refuses scale factors in a lens camera's to_world (ProjectiveCamera has_scale: a
// column of the linear part whose length is not 1); mirrors pass.
void require_no_scale(const SceneNode& node, const Transform& to_world, const char* sensor);

}  // namespace spectra
