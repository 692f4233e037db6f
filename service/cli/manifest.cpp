#include "manifest.h"

#include <cctype>
#include <fstream>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace spectra::cli {

namespace {

bool safe_byte(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '=' ||
         c == '_' || c == '-';
}

std::string sanitize(const std::string& s) {
  std::string out;
  for (char c : s) out += safe_byte(c) ? c : '-';
  return out;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string stem_of(const ParameterList& parameters) {
  if (parameters.empty()) return "point";
  std::string stem;
  for (size_t i = 0; i < parameters.size(); ++i)
    stem += (i ? "_" : "") + sanitize(parameters[i].first) + "=" + sanitize(parameters[i].second);
  // A leading '.' hides the file; a leading '-' reads as an option to every shell tool.
  if (stem[0] == '.' || stem[0] == '-') stem = "p" + stem;
  if (stem.size() > 200) stem.resize(200);
  return stem;
}

}  // namespace

std::vector<std::string> point_file_names(const std::vector<ParameterList>& points,
                                          const std::string& extension) {
  std::vector<std::string> names;
  std::set<std::string> taken;  // lower case
  for (const ParameterList& p : points) {
    const std::string stem = stem_of(p);
    std::string name = stem + extension;
    for (int k = 2; taken.count(lower(name)); ++k) name = stem + "_" + std::to_string(k) + extension;
    taken.insert(lower(name));
    names.push_back(name);
  }
  return names;
}

std::string point_label(const ParameterList& parameters) {
  std::string s;
  for (size_t i = 0; i < parameters.size(); ++i)
    s += (i ? ", " : "") + parameters[i].first + "=" + parameters[i].second;
  return s.empty() ? "defaults" : s;
}

std::string manifest_json(const Manifest& m) {
  // ordered_json keeps the keys in the order written here and the parameters in axis order.
  nlohmann::ordered_json j;
  j["scene"] = m.scene;
  j["server"] = m.server;
  j["job_id"] = m.job_id;
  j["spp"] = m.spp;
  if (m.seed) j["seed"] = *m.seed;
  j["combine"] = m.combine;
  j["contact_sheet"] = m.contact_sheet;
  if (m.one_pass) {
    j["one_pass"] = *m.one_pass;
    j["one_pass_reason"] = m.one_pass_reason;
  }
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const ManifestPoint& p : m.points) {
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (const auto& kv : p.parameters) params[kv.first] = kv.second;
    points.push_back({{"index", p.index},
                      {"parameters", params},
                      {"file", p.file},
                      {"size", p.size},
                      {"sha256", p.sha256},
                      {"seconds", p.seconds},
                      {"reused_geometry", p.reused_geometry}});
  }
  j["points"] = points;
  // Replace invalid UTF-8 (a parameter value is arbitrary bytes) instead of throwing.
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

void write_manifest(const std::string& path, const Manifest& m) {
  const std::string text = manifest_json(m);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace spectra::cli
