#include "server/sweep_validation.h"

#include "server/scene_request.h"
#include "spectra/scene/scene_error.h"

namespace spectra::service {

void validate_sweep_points(SceneReuse& scenes, const std::string& scene_path, const std::string& sandbox_dir,
                           const std::vector<SweepPoint>& points, const v1::RenderSettings& settings,
                           const ServiceLimits& limits, const std::function<void(size_t)>& between_steps,
                           const std::function<std::string(const std::string&)>& shown) {
  const auto show = [&](const std::string& m) { return shown ? shown(m) : m; };
  for (size_t i = 0; i < points.size(); ++i) {
    if (between_steps) between_steps(i);
    try {
      const SceneDescription desc = load_point_description(scene_path, sandbox_dir, points[i], settings, limits.input);
      if (between_steps) between_steps(i);
      scenes.prepare(desc);
      check_scene_limits(scenes.scene(), settings, limits);
    } catch (const SceneError& e) {
      const std::string where =
          points.size() > 1 ? " (sweep point " + std::to_string(i) + ": " + describe_point(points[i]) + ")" : "";
      throw scene_refusal(show(e.what()) + where);
    } catch (const std::invalid_argument& e) {
      throw invalid_argument(show(e.what()));
    }
  }
}

}  // namespace spectra::service
