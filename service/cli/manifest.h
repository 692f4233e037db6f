#pragma once
// What `spectra submit` writes next to the images of a sweep: manifest.json (one entry per
// point: its parameters, its file, the file's size and SHA-256, and the seconds the server spent
// on it) and the file names of the points.
//
// manifest.json:
//   { "scene": "scenes/cbox_blackbody.xml", "server": "127.0.0.1:50051", "job_id": "...",
//     "spp": 64, "seed": 0, "combine": "grid", "contact_sheet": "contact_sheet.png",
//     "one_pass": true, "one_pass_reason": "...",   (when the renderer said how it ran the sweep)
//     "points": [ { "index": 0, "parameters": { "temperature": "2500" },
//                   "file": "temperature=2500.exr", "size": 1234, "sha256": "<64 hex>",
//                   "seconds": 3.25, "reused_geometry": false }, ... ] }
// Parameter values are the strings the server substituted for `$name`; parameters keep the
// order of the sweep axes. "seed" is present only when given. `spectra sweep gather` writes the
// same file with "server": "" and the plan's id as "job_id", and "seconds" measured on the
// task's host.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace spectra::cli {

using ParameterList = std::vector<std::pair<std::string, std::string>>;  // (name, value)

struct ManifestPoint {
  uint32_t index = 0;
  ParameterList parameters;
  std::string file;  // relative to the manifest's folder
  uint64_t size = 0;
  std::string sha256;  // lower-case hex
  double seconds = 0;  // server wall clock for the point (build + render)
  bool reused_geometry = false;
};

struct Manifest {
  std::string scene, server, job_id;
  uint32_t spp = 0;  // 0: the scene's own sample count
  std::optional<uint64_t> seed;
  std::string combine = "grid";  // "grid" or "zip"
  std::string contact_sheet;     // empty when none was written
  // Whether every point came from one pass over shared paths (spectra/render/one_pass_sweep.h), and
  // why or why not; written as "one_pass" and "one_pass_reason" when set.
  std::optional<bool> one_pass;
  std::string one_pass_reason;
  std::vector<ManifestPoint> points;
};

std::string manifest_json(const Manifest& m);  // pretty-printed, ends with a newline
// std::runtime_error naming the path when it cannot be written.
void write_manifest(const std::string& path, const Manifest& m);

// One file name per point, from its parameter values: "thickness=500.exr",
// "temperature=3500_scale=2.exr" ("_" between parameters, in the given order). Only
// [A-Za-z0-9.+=_-] survive; any other byte becomes '-', and a name that would start with '.'
// or '-' gets a "p" in front. No parameters gives "point". Stems are cut at 200 bytes. Names are
// unique even on a case-insensitive file system: a repeat gets "_2", "_3", ... before the
// extension. `extension` includes the dot (".exr").
std::vector<std::string> point_file_names(const std::vector<ParameterList>& points,
                                          const std::string& extension);

// "thickness=500, scale=2": the label of a point in the contact sheet and in messages.
std::string point_label(const ParameterList& parameters);

}  // namespace spectra::cli
