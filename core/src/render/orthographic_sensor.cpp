// The `orthographic` sensor (orthographic_camera.h) over the film's pixels.
#include "render/sensor_parameters.h"
#include "spectra/render/orthographic_camera.h"

namespace spectra {

Plugin<SensorFactory> orthographic_sensor_plugin() {
  std::vector<ParameterDoc> docs = clip_range_docs("accepted for Mitsuba compatibility (> 0); parallel rays ignore it");
  docs.push_back({"to_world", "transform", "identity",
                  "camera to world; may scale the view, which is [-1, 1] x [-1/a, 1/a] (a = width/height) before it"});
  return {"orthographic",
          [](const SceneNode& node, const FilmSettings& film) -> std::unique_ptr<Camera> {
            const ClipRange clip = read_clip_range(node);
            return std::make_unique<OrthographicCamera>(node.get_transform("to_world"), film.width, film.height,
                                                        float(clip.near_clip), float(clip.far_clip));
          },
          "Parallel rays from a rectangle (no perspective); nests the film and the sampler. The particle tracer "
          "cannot join light paths to it.",
          docs};
}

}  // namespace spectra
