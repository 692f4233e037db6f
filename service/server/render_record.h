#pragma once
// The `spectra` attribute of the EXR header: what rendered an image, as JSON. Every writer of an
// EXR (spectra render, the service's points, spectra sweep run) builds it here, so that one
// reader finds the same keys in all of them.
//
//   { <the caller's keys: "scene", or "job" and "point", ...>,
//     "parameters": { "<$name>": "<value>", ... },        in the order given
//     "spp": 64, "samples": 65536, "rays": 301234, "invalid_samples": 0,
//     "secondary_terminated": 12, <the caller's further keys: "seconds", "reused_geometry"> }
//
// The keys up to "secondary_terminated" depend only on the scene, its parameters and the seed,
// never on the clock or the machine, so an image rendered twice is the same file.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "spectra/render/render.h"

namespace spectra::service {

// Appends "parameters", "spp" and the render counts to `record` (an object).
void add_render_counts(nlohmann::ordered_json& record,
                       const std::vector<std::pair<std::string, std::string>>& parameters,
                       uint32_t spp, const RenderStats& stats);

// The attribute's text; invalid UTF-8 in a value (parameters are arbitrary bytes) is replaced.
std::string render_record_text(const nlohmann::ordered_json& record);

}  // namespace spectra::service
