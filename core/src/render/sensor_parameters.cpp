#include "render/sensor_parameters.h"

#include <cmath>
#include <map>
#include <sstream>
#include <string>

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

}  // namespace

FieldOfView read_field_of_view(const SceneNode& node, const FilmSettings& film) {
  FieldOfView fov;
  if (node.has("fov")) {
    if (node.has("focal_length"))
      node.fail("focal_length", "give either fov or focal_length, not both (as Mitsuba 3)");
    fov.degrees = node.get_float("fov");
    const std::string axis_name = node.get_string("fov_axis", "x");
    static const std::map<std::string, FovAxis> axes = {{"x", FovAxis::X},
                                                        {"y", FovAxis::Y},
                                                        {"diagonal", FovAxis::Diagonal},
                                                        {"smaller", FovAxis::Smaller},
                                                        {"larger", FovAxis::Larger}};
    auto a = axes.find(axis_name);
    if (a == axes.end()) node.fail("", "fov_axis must be x, y, diagonal, smaller or larger, got '" + axis_name + "'");
    fov.axis = a->second;
  } else {
    // Mitsuba reads fov_axis only with fov and refuses it otherwise, as we do.
    if (node.has("fov_axis"))
      node.fail("fov_axis", "applies only with fov: a focal length (50 mm when neither is given) sets the horizontal "
                            "field of view on the 36 x 24 mm frame, as in Mitsuba 3");
    fov.degrees = fov_x_of_focal_length(focal_length_mm(node), film);
  }
  return fov;
}

ClipRange read_clip_range(const SceneNode& node) {
  ClipRange c;
  c.near_clip = node.get_float("near_clip", 0.01);
  c.far_clip = node.get_float("far_clip", 10000.0);
  if (!(c.near_clip > 0)) node.fail("near_clip", "must be positive, got " + std::to_string(c.near_clip));
  if (!(c.far_clip > c.near_clip))
    node.fail("far_clip", "must exceed near_clip (" + std::to_string(c.near_clip) + "), got " + std::to_string(c.far_clip));
  c.focus_distance = node.get_float("focus_distance", c.far_clip);
  if (!(c.focus_distance > 0)) node.fail("focus_distance", "must be positive, got " + std::to_string(c.focus_distance));
  return c;
}

std::vector<ParameterDoc> field_of_view_docs() {
  return {{"fov", "float", "from focal_length", "field of view in degrees along fov_axis; not with focal_length"},
          {"fov_axis", "string", "x", "x, y, diagonal, smaller or larger (only with fov)"},
          {"focal_length", "string", "50mm",
           "<x>mm on the 36 x 24 mm frame, when fov is not given (Mitsuba's rule: 38.18° horizontal at 4:3)"}};
}

std::vector<ParameterDoc> clip_range_docs(const char* focus_distance_meaning) {
  return {{"near_clip", "float", "0.01", "distance (scene units) before which nothing is seen"},
          {"far_clip", "float", "10000", "distance beyond which nothing is seen"},
          {"focus_distance", "float", "far_clip", focus_distance_meaning}};
}

void require_no_scale(const SceneNode& node, const Transform& to_world, const char* sensor) {
  for (const Vec3 axis : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)}) {
    const float length = norm(to_world.apply_vector(axis));
    if (!(std::fabs(length - 1.0f) <= 1e-3f))
      node.fail("to_world", std::string("a ") + sensor + " sensor's to_world may not scale (an axis of length " +
                                std::to_string(length) + "), as in Mitsuba 3");
  }
}

}  // namespace spectra
