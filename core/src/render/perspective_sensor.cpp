// The `perspective` sensor: a pinhole camera (camera.h) over the film's pixels.
#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "spectra/render/camera.h"
#include "spectra/render/film.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

// A focal length "<x>mm" (or a bare "<x>", spaces allowed), as Mitsuba 3 reads it.
double focal_length_mm(const SceneNode& node) {
  const std::string text = node.get_string("focal_length", "50mm");
  std::istringstream in(text);
  double mm = 0;
  std::string unit, rest;
  in >> mm;
  const bool number = !in.fail();
  in >> unit >> rest;
  if (!number || !(mm > 0) || !std::isfinite(mm) || !(unit.empty() || unit == "mm") || !rest.empty())
    node.fail("focal_length", "must be of the form <x>mm with x > 0, got '" + text + "'");
  return mm;
}

// The horizontal field of view of a focal length on the 36 × 24 mm frame, as Mitsuba 3's
// parse_fov (src/render/sensor.cpp): the frame's half-diagonal over the focal length gives the
// diagonal field of view, spread over the film's aspect a: tan(fov_x / 2) = tan(fov_d / 2) · a /
// √(1 + a²). 50 mm at 4:3 gives 38.18°.
double fov_x_of_focal_length(double mm, const FilmSettings& film) {
  const double aspect = double(film.width) / film.height;
  const double tan_half_diagonal = std::hypot(36.0, 24.0) / (2 * mm);
  return 2 * std::atan(tan_half_diagonal * aspect / std::sqrt(1 + aspect * aspect)) * 180 / 3.14159265358979323846;
}

std::unique_ptr<PerspectiveCamera> build_perspective(const SceneNode& node, const FilmSettings& film) {
  double fov = 0;
  FovAxis axis = FovAxis::X;
  if (node.has("fov")) {
    if (node.has("focal_length"))
      node.fail("focal_length", "give either fov or focal_length, not both (as Mitsuba 3)");
    fov = node.get_float("fov");
    const std::string axis_name = node.get_string("fov_axis", "x");
    static const std::map<std::string, FovAxis> axes = {{"x", FovAxis::X},
                                                        {"y", FovAxis::Y},
                                                        {"diagonal", FovAxis::Diagonal},
                                                        {"smaller", FovAxis::Smaller},
                                                        {"larger", FovAxis::Larger}};
    auto a = axes.find(axis_name);
    if (a == axes.end()) node.fail("", "fov_axis must be x, y, diagonal, smaller or larger, got '" + axis_name + "'");
    axis = a->second;
  } else {
    // Mitsuba reads fov_axis only with fov and refuses it otherwise, as we do.
    if (node.has("fov_axis"))
      node.fail("fov_axis", "applies only with fov: a focal length (50 mm when neither is given) sets the horizontal "
                            "field of view on the 36 x 24 mm frame, as in Mitsuba 3");
    fov = fov_x_of_focal_length(focal_length_mm(node), film);
  }
  const double near_clip = node.get_float("near_clip", 0.01);
  const double far_clip = node.get_float("far_clip", 10000.0);
  // Mitsuba's projective cameras all take a focus distance; a pinhole has no use for it.
  if (!(node.get_float("focus_distance", far_clip) > 0)) node.fail("", "focus_distance must be positive");
  const Transform to_world = node.get_transform("to_world");
  return std::make_unique<PerspectiveCamera>(to_world, float(fov), axis, film.width, film.height,
                                             float(near_clip), float(far_clip));
}

}  // namespace

Plugin<SensorFactory> perspective_sensor_plugin() {
  return {"perspective",
          build_perspective,
          "A pinhole camera; nests the film and the sampler.",
          {{"fov", "float", "from focal_length", "field of view in degrees along fov_axis; not with focal_length"},
           {"fov_axis", "string", "x", "x, y, diagonal, smaller or larger (only with fov)"},
           {"focal_length", "string", "50mm", "<x>mm on the 36 x 24 mm frame, when fov is not given (Mitsuba's rule: 38.18° horizontal at 4:3)"},
           {"near_clip", "float", "0.01", "distance (scene units) before which nothing is seen"},
           {"far_clip", "float", "10000", "distance beyond which nothing is seen"},
           {"focus_distance", "float", "far_clip", "accepted for Mitsuba compatibility (> 0); a pinhole ignores it"},
           {"to_world", "transform", "identity", "camera to world"}}};
}

}  // namespace spectra
