#pragma once
// What `spectra submit` and `spectra sweep plan` both take: a scene, the sweep over its `$name`
// parameters and the render settings, with the same flags:
//   SCENE.xml [--sweep name=v1,v2,...]... [--sweep name=start:stop:step]... [--zip] [--spp N]
//   [--seed S] [--exposure STOPS] [--point-by-point] [--root DIR]
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli_args.h"
#include "spectra/v1/render.pb.h"
#include "submit_sweep.h"

namespace spectra::cli {

struct SweepRequest {
  std::string scene;
  std::string root;  // --root: the folder the scene's files are named relative to; "": the scene's
  std::vector<SweepArg> sweep;
  bool zip = false;
  uint32_t spp = 0;  // 0: the scene's own sample count
  std::optional<uint64_t> seed;
  double exposure = 0;  // stops, for the PNG previews
  bool point_by_point = false;  // --point-by-point: never one pass (render.proto)
};

// Takes `arg` (and its value from `args`) when it is one of the flags above or the scene; false
// when it is none of them. UsageError for a bad value or a second scene.
bool read_sweep_request_arg(const std::string& arg, ArgReader& args, SweepRequest& request);
// UsageError for no scene, or a parameter swept twice.
void check_sweep_request(const SweepRequest& request);
// The render settings of every point: spp, seed, exposure, an RGB EXR and a PNG preview.
v1::RenderSettings render_settings(const SweepRequest& request);

}  // namespace spectra::cli
