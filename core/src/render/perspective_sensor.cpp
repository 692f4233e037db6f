// The `perspective` sensor: a pinhole camera (camera.h) over the film's pixels.
#include <map>
#include <string>

#include "spectra/render/camera.h"
#include "spectra/render/film.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

std::unique_ptr<PerspectiveCamera> build_perspective(const SceneNode& node, const FilmSettings& film) {
  const double fov = node.has("fov") ? node.get_float("fov") : 39.3077;  // Mitsuba: 35 mm lens
  const std::string axis_name = node.get_string("fov_axis", "x");
  static const std::map<std::string, FovAxis> axes = {{"x", FovAxis::X},
                                                      {"y", FovAxis::Y},
                                                      {"diagonal", FovAxis::Diagonal},
                                                      {"smaller", FovAxis::Smaller},
                                                      {"larger", FovAxis::Larger}};
  auto axis = axes.find(axis_name);
  if (axis == axes.end()) node.fail("", "fov_axis must be x, y, diagonal, smaller or larger, got '" + axis_name + "'");
  const double near_clip = node.get_float("near_clip", 0.01);
  const double far_clip = node.get_float("far_clip", 10000.0);
  // Mitsuba's projective cameras all take a focus distance; a pinhole has no use for it.
  if (!(node.get_float("focus_distance", far_clip) > 0)) node.fail("", "focus_distance must be positive");
  const Transform to_world = node.get_transform("to_world");
  return std::make_unique<PerspectiveCamera>(to_world, float(fov), axis->second, film.width, film.height,
                                             float(near_clip), float(far_clip));
}

}  // namespace

Plugin<SensorFactory> perspective_sensor_plugin() {
  return {"perspective",
          build_perspective,
          "A pinhole camera; nests the film and the sampler.",
          {{"fov", "float", "39.3077", "field of view in degrees along fov_axis (Mitsuba's 35 mm lens)"},
           {"fov_axis", "string", "x", "x, y, diagonal, smaller or larger"},
           {"near_clip", "float", "0.01", "distance (scene units) before which nothing is seen"},
           {"far_clip", "float", "10000", "distance beyond which nothing is seen"},
           {"focus_distance", "float", "far_clip", "accepted for Mitsuba compatibility (> 0); a pinhole ignores it"},
           {"to_world", "transform", "identity", "camera to world"}}};
}

}  // namespace spectra
