#include "sweep_plan.h"

#include <google/protobuf/util/json_util.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "server/text_file.h"

namespace spectra::cli {

namespace {

constexpr const char* kFormat = "spectra-sweep-plan/1";
using json = nlohmann::ordered_json;

template <typename T>
T field(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw PlanError(where + ": no \"" + key + "\"");
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw PlanError(where + ": \"" + key + "\" has the wrong type");
  }
}

// A name inside the results folder: no folder part, not hidden, no NUL.
bool plain_file_name(const std::string& name) {
  return !name.empty() && name[0] != '.' && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

}  // namespace

std::string PlanPoint::stem() const { return file.size() > 4 ? file.substr(0, file.size() - 4) : file; }

std::vector<const PlanPoint*> Plan::points_of_task(uint32_t task) const {
  std::vector<const PlanPoint*> out;
  for (const PlanPoint& p : points)
    if (p.task == task) out.push_back(&p);
  return out;
}

std::string plan_path(const std::string& plan_dir) { return (std::filesystem::path(plan_dir) / "plan.json").string(); }
std::string plan_scene_dir(const std::string& plan_dir) { return (std::filesystem::path(plan_dir) / "scene").string(); }
std::string plan_results_dir(const std::string& plan_dir) {
  return (std::filesystem::path(plan_dir) / "results").string();
}

std::string plan_json(const Plan& plan) {
  json j;
  j["format"] = kFormat;
  j["id"] = plan.id;
  j["scene"] = plan.scene;
  j["source_scene"] = plan.source_scene;
  j["combine"] = plan.combine;
  json files = json::array();
  for (const PlanFile& f : plan.files) files.push_back({{"name", f.name}, {"size", f.size}, {"sha256", f.sha256}});
  j["files"] = files;
  std::string settings;
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  if (!google::protobuf::util::MessageToJsonString(plan.settings, &settings, options).ok())
    throw std::runtime_error("cannot encode the plan's render settings");
  j["settings"] = json::parse(settings);
  j["points_per_task"] = plan.points_per_task;
  j["tasks"] = plan.tasks;
  json points = json::array();
  for (const PlanPoint& p : plan.points) {
    json params = json::object();
    for (const auto& [name, value] : p.parameters) params[name] = value;
    points.push_back({{"index", p.index}, {"task", p.task}, {"parameters", params}, {"file", p.file}});
  }
  j["points"] = points;
  return j.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

Plan read_plan(const std::string& plan_dir) {
  const std::string path = plan_path(plan_dir);
  std::string text;
  try {
    text = service::read_whole_file(path, "sweep plan");
  } catch (const service::FileReadError& e) {
    throw PlanError(std::string(e.what()) + " (is '" + plan_dir + "' a folder that `spectra sweep plan` wrote?)");
  }
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw PlanError(path + ": not JSON: " + e.what());
  }
  if (field<std::string>(j, "format", path) != kFormat)
    throw PlanError(path + ": \"format\" is not \"" + std::string(kFormat) + "\"");
  Plan plan;
  plan.id = field<std::string>(j, "id", path);
  plan.scene = field<std::string>(j, "scene", path);
  plan.source_scene = field<std::string>(j, "source_scene", path);
  plan.combine = field<std::string>(j, "combine", path);
  for (const json& f : field<json>(j, "files", path)) {
    const std::string where = path + ": files[" + std::to_string(plan.files.size()) + "]";
    plan.files.push_back({field<std::string>(f, "name", where), field<uint64_t>(f, "size", where),
                          field<std::string>(f, "sha256", where)});
  }
  google::protobuf::util::JsonParseOptions options;
  if (!google::protobuf::util::JsonStringToMessage(field<json>(j, "settings", path).dump(), &plan.settings, options)
           .ok())
    throw PlanError(path + ": \"settings\" are not spectra.v1.RenderSettings");
  plan.points_per_task = field<uint32_t>(j, "points_per_task", path);
  plan.tasks = field<uint32_t>(j, "tasks", path);
  for (const json& p : field<json>(j, "points", path)) {
    const std::string where = path + ": points[" + std::to_string(plan.points.size()) + "]";
    PlanPoint point;
    point.index = field<uint32_t>(p, "index", where);
    point.task = field<uint32_t>(p, "task", where);
    point.file = field<std::string>(p, "file", where);
    const json parameters = field<json>(p, "parameters", where);
    for (const auto& [name, value] : parameters.items()) {
      if (!value.is_string()) throw PlanError(where + ": parameter '" + name + "' is not a string");
      point.parameters.emplace_back(name, value.get<std::string>());
    }
    if (point.index != plan.points.size()) throw PlanError(where + ": \"index\" is not " + std::to_string(plan.points.size()));
    if (point.task >= plan.tasks) throw PlanError(where + ": task " + std::to_string(point.task) + " is not below \"tasks\"");
    if (!plain_file_name(point.file) || point.file.size() < 5 ||
        point.file.compare(point.file.size() - 4, 4, ".exr") != 0)
      throw PlanError(where + ": \"file\" is not a plain .exr file name");
    plan.points.push_back(std::move(point));
  }
  if (plan.points.empty()) throw PlanError(path + ": no points");
  return plan;
}

}  // namespace spectra::cli
