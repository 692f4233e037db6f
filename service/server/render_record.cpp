#include "server/render_record.h"

namespace spectra::service {

void add_render_counts(nlohmann::ordered_json& record,
                       const std::vector<std::pair<std::string, std::string>>& parameters,
                       uint32_t spp, const RenderStats& stats) {
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (const auto& [name, value] : parameters) params[name] = value;
  record["parameters"] = std::move(params);
  record["spp"] = spp;
  record["samples"] = stats.samples;
  record["rays"] = stats.rays;
  record["invalid_samples"] = stats.invalid_samples;
  record["secondary_terminated"] = stats.secondary_terminated;
}

std::string render_record_text(const nlohmann::ordered_json& record) {
  return record.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace spectra::service
