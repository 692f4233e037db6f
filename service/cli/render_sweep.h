#pragma once
// `spectra render SCENE --sweep ... -o DIR`: a sweep rendered on this machine, without a server.
// It writes what `spectra submit` writes (one EXR and PNG per point, named by their values,
// manifest.json and contact_sheet.png) and renders every point in one pass when the points
// differ only in BSDF and emitter values (spectra/render/one_pass_sweep.h), else point by point
// reusing the geometry where it does not change. The manifest says which, and why.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cli_args.h"
#include "output_file.h"
#include "spectra/render/render.h"
#include "submit_sweep.h"

namespace spectra::cli {

struct RenderSweepOptions {
  std::string scene, root, out_dir;
  std::map<std::string, std::string> defines;  // -D: every point's
  std::vector<SweepArg> axes;
  bool zip = false;
  RenderSettings settings;
  int spectral_bins = -1;  // -1: the film's
  double exposure = 0;
  uint32_t max_points = 1u << 16;
  // The one-pass sweep's films together (one_pass_film_bytes per point): a UsageError above.
  uint64_t max_film_bytes = uint64_t(4) << 30;
};

// Exit code 0; SceneError, UsageError and std::runtime_error as `spectra render`.
int render_sweep(const RenderSweepOptions& options);

}  // namespace spectra::cli
