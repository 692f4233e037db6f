// sppm_convergence_bench: how `sppm`'s error falls with its iterations on a caustic seen through
// glass (L S D S E), tests/data/scenes/glass_pane_caustic.xml by default, which no other
// integrator of ours renders in reasonable time.
//
// For each iteration count n (doubling from --from to --to) it renders the scene with seed 2 and
// prints the wall-clock seconds, the relMSE (bench/rel_mse.h) against a long render of seed 1
// (--ref iterations) and the least-squares slope of log relMSE on log n over the points. relMSE
// against iterations does not depend on the machine's load; the seconds do, so each row prints
// the process's CPU use over the wall clock of the render (2.00 on 2 idle cores) and the load
// average before it: a row whose CPU use is below 0.9 × threads ran on a loaded machine. Run it
// from the repository root (the default scene path is relative to it).
//
//   build-h/bench/sppm_convergence_bench [SCENE] [--width 160 --height 120] [--photons 40000]
//                                        [--from 4 --to 256] [--ref 2048] [--threads 2]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "bench_timing.h"
#include "rel_mse.h"
#include "spectra/render/render.h"
#include "spectra/render/render_scene.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"

using namespace spectra;

namespace {

struct Run {
  RgbImage image;
  double seconds, cpu_per_wall;
  std::string load_before;
};

Run render_with(const std::string& scene_path, std::map<std::string, std::string> defines, int iterations,
                uint64_t seed, int threads) {
  defines["spp"] = std::to_string(iterations);
  const auto scene = build_scene(load_scene_description(scene_path, defines));
  RenderSettings settings;
  settings.seed = seed;
  settings.threads = threads;
  Run run;
  run.load_before = bench::load_averages();
  const double cpu0 = bench::process_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  RenderResult r = render(*scene, settings);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.cpu_per_wall = (bench::process_cpu_seconds() - cpu0) / run.seconds;
  if (r.stats.invalid_samples != 0) std::printf("warning: %lld NaN/Inf contributions\n", (long long)r.stats.invalid_samples);
  run.image = std::move(r.image);
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // rows as they come, also into a file
  std::string scene = "tests/data/scenes/glass_pane_caustic.xml";  // from the repository root
  std::string width = "160", height = "120", photons = "40000";
  int from = 4, to = 256, ref = 2048, threads = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--width") width = next();
    else if (a == "--height") height = next();
    else if (a == "--photons") photons = next();
    else if (a == "--from") from = std::atoi(next().c_str());
    else if (a == "--to") to = std::atoi(next().c_str());
    else if (a == "--ref") ref = std::atoi(next().c_str());
    else if (a == "--threads") threads = std::atoi(next().c_str());
    else if (!a.empty() && a[0] != '-') scene = a;
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (from < 1 || to < from || ref < to || threads < 1) {
    std::fprintf(stderr, "need 1 <= --from <= --to <= --ref and --threads >= 1\n");
    return 2;
  }
  const std::map<std::string, std::string> defines{{"width", width}, {"height", height}, {"photons", photons}};
  std::printf("scene %s, %sx%s, %s photons per iteration, %d threads\n", scene.c_str(), width.c_str(),
              height.c_str(), photons.c_str(), threads);
  const Run reference = render_with(scene, defines, ref, 1, threads);
  std::printf("reference: %d iterations, seed 1, %.2f s (cpu/wall %.2f, load average %s before)\n", ref,
              reference.seconds, reference.cpu_per_wall, reference.load_before.c_str());
  std::printf("%10s %10s %12s %9s %8s\n", "iterations", "seconds", "relMSE", "cpu/wall", "load");
  std::vector<double> xs, ys;
  for (int n = from; n <= to; n *= 2) {
    const Run run = render_with(scene, defines, n, 2, threads);
    const double e = rel_mse(run.image, reference.image);
    std::printf("%10d %10.3f %12.6f %9.2f %8s\n", n, run.seconds, e, run.cpu_per_wall, run.load_before.c_str());
    xs.push_back(std::log(double(n)));
    ys.push_back(std::log(e));
  }
  double mx = 0, my = 0;
  for (size_t i = 0; i < xs.size(); ++i) mx += xs[i] / xs.size(), my += ys[i] / xs.size();
  double num = 0, den = 0;
  for (size_t i = 0; i < xs.size(); ++i) num += (xs[i] - mx) * (ys[i] - my), den += (xs[i] - mx) * (xs[i] - mx);
  if (den > 0) std::printf("slope of log relMSE against log iterations: %.3f\n", num / den);
  return 0;
}
