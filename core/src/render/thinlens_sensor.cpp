// The `thinlens` sensor (thinlens_camera.h) over the film's pixels.
#include <cmath>

#include "render/sensor_parameters.h"
#include "spectra/render/thinlens_camera.h"

namespace spectra {

Plugin<SensorFactory> thinlens_sensor_plugin() {
  std::vector<ParameterDoc> docs = field_of_view_docs();
  for (ParameterDoc& d : clip_range_docs("distance (scene units, along the axis) of the plane in focus")) docs.push_back(d);
  docs.push_back({"aperture_radius", "float", "required", "radius of the lens in scene units, >= 0 (0: a pinhole)"});
  docs.push_back({"to_world", "transform", "identity", "camera to world; rotations and mirrors only (no scale, as Mitsuba)"});
  return {"thinlens",
          [](const SceneNode& node, const FilmSettings& film) -> std::unique_ptr<Camera> {
            const FieldOfView fov = read_field_of_view(node, film);
            const ClipRange clip = read_clip_range(node);
            const double radius = node.get_float("aperture_radius");
            if (!(radius >= 0) || !std::isfinite(radius))
              node.fail("aperture_radius", "must be >= 0, got " + std::to_string(radius));
            const Transform to_world = node.get_transform("to_world");
            require_no_scale(node, to_world, "thinlens");
            return std::make_unique<ThinLensCamera>(to_world, float(fov.degrees), fov.axis, film.width, film.height,
                                                    float(clip.near_clip), float(clip.far_clip), float(radius),
                                                    float(clip.focus_distance));
          },
          "A perspective camera with a thin lens: depth of field around focus_distance; nests the film and the "
          "sampler.",
          docs};
}

}  // namespace spectra
