#include "server/scene_request.h"

#include <cmath>
#include <map>
#include <set>

#include "server/input_limit_flags.h"
#include "server/service_error.h"
#include "spectra/render/integrator.h"

namespace spectra::service {

namespace {

std::string limit_message(const std::string& what, uint64_t value, uint64_t limit, const char* flag) {
  return what + " " + std::to_string(value) + " exceeds the server limit of " + std::to_string(limit) +
         " (" + flag + ")";
}

void set_integer(SceneNode& node, const std::string& name, int64_t value) {
  for (Property& p : node.properties)
    if (p.name == name) {
      p.type = PropertyType::Integer;
      p.number = double(value);
      return;
    }
  Property p;
  p.name = name;
  p.type = PropertyType::Integer;
  p.number = double(value);
  p.loc = node.loc;
  node.properties.push_back(std::move(p));
}

}  // namespace

void check_request_limits(const v1::SubmitSweepRequest& request, const ServiceLimits& limits) {
  const uint64_t bytes = request.ByteSizeLong();
  if (bytes > limits.max_request_bytes)
    throw resource_exhausted(limit_message("request size (scene and assets) of", bytes, limits.max_request_bytes,
                                           "--max-request-bytes") + " bytes");
  if (request.scene_xml().empty()) throw invalid_argument("scene_xml: the scene text is empty");
  const v1::RenderSettings& s = request.settings();
  if (s.spp() > limits.max_spp)
    throw resource_exhausted(limit_message("settings.spp", s.spp(), limits.max_spp, "--max-spp"));
  if (s.has_resolution()) {
    const uint32_t w = s.resolution().width(), h = s.resolution().height();
    if (w == 0 || h == 0)
      throw invalid_argument("settings.resolution: width and height must both be positive, got " +
                             std::to_string(w) + "x" + std::to_string(h));
    if (std::max(w, h) > limits.max_resolution)
      throw resource_exhausted(limit_message("settings.resolution side", std::max(w, h), limits.max_resolution,
                                             "--max-resolution") + " pixels");
  }
  if (!std::isfinite(s.time_budget_seconds()) || s.time_budget_seconds() < 0)
    throw invalid_argument("settings.time_budget_seconds must be a finite number >= 0");
  if (!std::isfinite(s.exposure_stops()) || std::fabs(s.exposure_stops()) > 64)
    throw invalid_argument("settings.exposure_stops must be a finite number in [-64, 64]");
  if (s.spectral_bins() > 470) throw invalid_argument("settings.spectral_bins must lie in [0, 470]");
  for (int k : s.outputs())
    if (!v1::OutputKind_IsValid(k))
      throw invalid_argument("settings.outputs: unknown output kind " + std::to_string(k));
}

std::string relative_path_problem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name.size() > 1024) return "is longer than 1024 characters";
  if (name[0] == '/') return "is an absolute path";
  if (name.find('\\') != std::string::npos || name.find('\0') != std::string::npos)
    return "contains a backslash or NUL";
  size_t start = 0;
  while (start <= name.size()) {
    size_t end = name.find('/', start);
    if (end == std::string::npos) end = name.size();
    const std::string part = name.substr(start, end - start);
    if (part == "..") return "climbs out of the upload folder ('..')";
    if (part.empty() || part == ".") return "has an empty or '.' path component";
    // NAME_MAX: a longer folder or file name cannot be created on the server's file system.
    if (part.size() > 255) return "has a path component longer than 255 characters";
    start = end + 1;
  }
  return "";
}

std::string checked_scene_name(const v1::SubmitSweepRequest& request) {
  const std::string name = request.scene_name().empty() ? "scene.xml" : request.scene_name();
  const std::string problem = relative_path_problem(name);
  if (!problem.empty()) throw invalid_argument("scene_name '" + name + "' " + problem);
  return name;
}

void check_asset_names(const v1::SubmitSweepRequest& request, const std::string& scene_name,
                       const ServiceLimits& limits) {
  std::set<std::string> names{scene_name};
  for (const v1::Asset& a : request.assets()) {
    const std::string problem = relative_path_problem(a.name());
    if (!problem.empty()) throw invalid_argument("asset '" + a.name() + "': the name " + problem);
    if (!names.insert(a.name()).second)
      throw invalid_argument("asset '" + a.name() + "' is given twice (or has the scene's name)");
  }
  // A file and a folder of the same name cannot both exist.
  std::set<std::string> folders;
  for (const std::string& n : names)
    for (size_t slash = n.find('/'); slash != std::string::npos; slash = n.find('/', slash + 1)) {
      if (names.count(n.substr(0, slash)))
        throw invalid_argument("asset '" + n.substr(0, slash) + "' is both a file and a folder");
      folders.insert(n.substr(0, slash));
    }
  // Each file and folder costs a block of disk however small it is.
  const uint64_t entries = names.size() + folders.size();
  if (entries > limits.max_upload_files)
    throw resource_exhausted(limit_message("the upload's count of files and folders,", entries,
                                           limits.max_upload_files, "--max-upload-files"));
}

SceneDescription load_point_description(const std::string& scene_path, const std::string& sandbox_dir,
                                        const SweepPoint& point, const v1::RenderSettings& settings,
                                        const InputLimits& limits) {
  std::map<std::string, std::string> overrides(point.begin(), point.end());
  SceneDescription desc = load_scene_description(scene_path, overrides, sandbox_dir, limits);
  if (settings.has_resolution() && desc.root) {
    for (const auto& sensor : desc.root->children) {
      if (sensor->category != "sensor") continue;
      std::shared_ptr<SceneNode> film;
      for (const auto& c : sensor->children)
        if (c->category == "film") film = c;
      if (!film) {
        film = std::make_shared<SceneNode>();
        film->category = "film";
        film->type = "hdrfilm";
        film->loc = sensor->loc;
        film->base_dir = sensor->base_dir;
        sensor->children.push_back(film);
        sensor->child_roles.resize(sensor->children.size() - 1);
        sensor->child_roles.push_back("");
      }
      set_integer(*film, "width", settings.resolution().width());
      set_integer(*film, "height", settings.resolution().height());
    }
  }
  return desc;
}

ServiceError scene_refusal(std::string message) {
  if (name_input_limit_flags(message)) return resource_exhausted(message);
  return invalid_argument(message);
}

void check_scene_limits(const RenderScene& scene, const v1::RenderSettings& settings, const ServiceLimits& limits) {
  const uint32_t side = uint32_t(std::max(scene.film.width, scene.film.height));
  if (side > limits.max_resolution)
    throw resource_exhausted(limit_message("the scene's film resolution side", side, limits.max_resolution,
                                           "--max-resolution") + " pixels");
  const uint32_t spp = settings.spp() ? settings.spp() : scene.sampler.sample_count;
  if (spp > limits.max_spp)
    throw resource_exhausted(
        limit_message("the scene's sample_count", spp, limits.max_spp, "--max-spp"));
  // An integrator may set its own work (sppm's iterations and photons per iteration).
  const uint64_t pixels = uint64_t(scene.film.width) * uint64_t(scene.film.height);
  if (scene.integrator) {
    const uint64_t work = scene.integrator->work_in_spp(spp, pixels);
    if (work > limits.max_spp)
      throw resource_exhausted(limit_message("the work of " + scene.integrator->to_string() + " in samples per pixel",
                                             work, limits.max_spp, "--max-spp"));
  }
}

std::string describe_point(const SweepPoint& point) {
  std::string out;
  for (const auto& [name, value] : point) out += (out.empty() ? "" : ", ") + name + "=" + value;
  return out.empty() ? "defaults" : out;
}

}  // namespace spectra::service
