// The `perspective` sensor: a pinhole camera (perspective_camera.h) over the film's pixels.
#include <cmath>
#include <string>

#include "render/sensor_parameters.h"
#include "spectra/render/perspective_camera.h"

namespace spectra {

namespace {

std::unique_ptr<Camera> build_perspective(const SceneNode& node, const FilmSettings& film) {
  const FieldOfView fov = read_field_of_view(node, film);
  const ClipRange clip = read_clip_range(node);  // a pinhole has no use for focus_distance
  const Vec2 offset(float(node.get_float("principal_point_offset_x", 0.0)),
                    float(node.get_float("principal_point_offset_y", 0.0)));
  if (!(std::isfinite(offset.x) && std::isfinite(offset.y)))
    node.fail("principal_point_offset_x", "must be finite");
  const Transform to_world = node.get_transform("to_world");
  return std::make_unique<PerspectiveCamera>(to_world, float(fov.degrees), fov.axis, film.width, film.height,
                                             float(clip.near_clip), float(clip.far_clip), offset);
}

}  // namespace

Plugin<SensorFactory> perspective_sensor_plugin() {
  std::vector<ParameterDoc> docs = field_of_view_docs();
  for (ParameterDoc& d : clip_range_docs("accepted for Mitsuba compatibility (> 0); a pinhole ignores it")) docs.push_back(d);
  docs.push_back({"principal_point_offset_x", "float", "0",
                  "shifts the film over the image plane, in fractions of its width: film position x sees what x + "
                  "offset · width sees without it (Mitsuba 3's convention)"});
  docs.push_back({"principal_point_offset_y", "float", "0", "the same along y (down the image), in fractions of the height"});
  docs.push_back({"to_world", "transform", "identity", "camera to world"});
  return {"perspective", build_perspective, "A pinhole camera; nests the film and the sampler.", docs};
}

}  // namespace spectra
