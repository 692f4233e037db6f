#include "sweep_results.h"

#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "server/sha256.h"
#include "server/text_file.h"

namespace spectra::cli {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

const RecordFile* PointRecord::file(const std::string& kind) const {
  for (const RecordFile& f : files)
    if (f.kind == kind) return &f;
  return nullptr;
}

std::string record_path(const std::string& plan_dir, const PlanPoint& point) {
  return (fs::path(plan_results_dir(plan_dir)) / (point.stem() + ".json")).string();
}

std::string record_json(const PointRecord& r) {
  json params = json::object();
  for (const auto& [name, value] : r.parameters) params[name] = value;
  json files = json::array();
  for (const RecordFile& f : r.files)
    files.push_back({{"kind", f.kind}, {"name", f.name}, {"size", f.size}, {"sha256", f.sha256}});
  const json j = {{"index", r.index},     {"task", r.task},       {"parameters", params},
                  {"files", files},       {"seconds", r.seconds}, {"render_seconds", r.render_seconds}, {"host", r.host},
                  {"reused_geometry", r.reused_geometry}};
  return j.dump(1, ' ', false, json::error_handler_t::replace) + "\n";
}

namespace {

PointRecord parse_record(const std::string& text) {
  const json j = json::parse(text);  // json::exception for anything malformed
  PointRecord r;
  r.index = j.at("index").get<uint32_t>();
  r.task = j.at("task").get<uint32_t>();
  for (const auto& [name, value] : j.at("parameters").items()) r.parameters.emplace_back(name, value.get<std::string>());
  for (const json& f : j.at("files"))
    r.files.push_back({f.at("kind").get<std::string>(), f.at("name").get<std::string>(), f.at("size").get<uint64_t>(),
                       f.at("sha256").get<std::string>()});
  r.seconds = j.at("seconds").get<double>();
  r.render_seconds = j.at("render_seconds").get<double>();
  r.host = j.at("host").get<std::string>();
  r.reused_geometry = j.at("reused_geometry").get<bool>();
  return r;
}

}  // namespace

PointCheck check_point(const std::string& plan_dir, const PlanPoint& point) {
  PointCheck c;
  const std::string path = record_path(plan_dir, point);
  std::error_code ec;
  if (!fs::exists(path, ec)) return c;  // Missing
  c.state = PointState::Corrupt;
  try {
    c.record = parse_record(service::read_whole_file(path, "point record"));
  } catch (const std::exception& e) {
    c.problem = "unreadable record " + fs::path(path).filename().string() + ": " + e.what();
    return c;
  }
  if (c.record.index != point.index || c.record.parameters != point.parameters) {
    c.problem = "the record belongs to another point";
    return c;
  }
  const RecordFile* exr = c.record.file("RGB_EXR");
  if (!exr || exr->name != point.file) {
    c.problem = "the record does not list " + point.file;
    return c;
  }
  for (const RecordFile& f : c.record.files) {
    const fs::path file = fs::path(plan_results_dir(plan_dir)) / f.name;
    if (f.name.empty() || f.name.find('/') != std::string::npos || !fs::is_regular_file(file, ec)) {
      c.problem = f.name + " is missing";
      return c;
    }
    if (fs::file_size(file, ec) != f.size) {
      c.problem = f.name + " has " + std::to_string(fs::file_size(file, ec)) + " bytes, not " + std::to_string(f.size);
      return c;
    }
    std::string sha256;
    try {
      sha256 = service::sha256_hex_file(file.string());
    } catch (const std::exception& e) {
      c.problem = e.what();
      return c;
    }
    if (sha256 != f.sha256) {
      c.problem = f.name + " does not match its SHA-256";
      return c;
    }
  }
  c.state = PointState::Done;
  return c;
}

std::string task_list(const std::vector<uint32_t>& tasks) {
  const std::set<uint32_t> unique(tasks.begin(), tasks.end());
  std::string out;
  for (uint32_t t : unique) out += (out.empty() ? "" : ",") + std::to_string(t);
  return out;
}

}  // namespace spectra::cli
