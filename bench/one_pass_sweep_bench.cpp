// What a one-pass sweep costs and how accurate its points are, against rendering each point on
// its own (one_pass_sweep.h):
// - time: the whole one-pass sweep (build and render of every point) against one point, the
//   middle one, built and rendered alone, side by side in one run, wall and CPU seconds, with
//   the load average before and after;
// - error: for every `--ref-every`-th point, relMSE against its own standalone reference at
//   `--ref-spp` (a different seed; cached as EXR in `--cache`), of the one-pass point and of a
//   standalone render at the same spp; their ratio per point, its median and its worst.
//   `--ref-points V,V,...` takes those values of the sweep instead (say, those whose references
//   are cached).
//
//   one_pass_sweep_bench SCENE NAME=START:STOP:STEP [-D name=value]... [--spp 64] [--ref-spp 4096]
//                        [--ref-every 1 | --ref-points V,...] [--cache DIR] [--threads N]
// e.g. one_pass_sweep_bench scenes/soap_bubble.xml thickness=0:1550:50 --spp 64
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "bench_timing.h"
#include "rel_mse.h"
#include "spectra/render/image.h"
#include "spectra/render/one_pass_sweep.h"
#include "spectra/render/render.h"
#include "spectra/render/scene_builder.h"

using namespace spectra;
using Clock = std::chrono::steady_clock;

namespace {

struct Args {
  std::string scene, name, cache = std::string(std::getenv("HOME") ? std::getenv("HOME") : ".") + "/.cache/spectra-bench";
  std::vector<std::string> values;
  std::map<std::string, std::string> defines;
  uint32_t spp = 64, ref_spp = 4096;
  int ref_every = 1, threads = 0;
  std::vector<std::string> ref_points;  // values of the sweep; empty: every ref_every-th
};

std::string format_value(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::vector<std::string> range_values(const std::string& range) {
  double start = 0, stop = 0, step = 0;
  if (std::sscanf(range.c_str(), "%lf:%lf:%lf", &start, &stop, &step) != 3 || !(step > 0)) {
    std::fprintf(stderr, "a range is START:STOP:STEP with STEP > 0, not '%s'\n", range.c_str());
    std::exit(2);
  }
  std::vector<std::string> values;
  for (int i = 0; start + i * step <= stop + 1e-9 * step; ++i) values.push_back(format_value(start + i * step));
  return values;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    const auto next = [&] {
      if (i + 1 >= argc) std::fprintf(stderr, "%s needs a value\n", s.c_str()), std::exit(2);
      return std::string(argv[++i]);
    };
    if (s == "--spp") a.spp = uint32_t(std::stoul(next()));
    else if (s == "--ref-spp") a.ref_spp = uint32_t(std::stoul(next()));
    else if (s == "--ref-every") a.ref_every = std::max(1, std::stoi(next()));
    else if (s == "--ref-points") {
      const std::string list = next();
      for (size_t b = 0; b <= list.size();) {
        const size_t e = std::min(list.find(',', b), list.size());
        if (e > b) a.ref_points.push_back(list.substr(b, e - b));
        b = e + 1;
      }
    }
    else if (s == "--cache") a.cache = next();
    else if (s == "--threads") a.threads = std::stoi(next());
    else if (s == "-D") {
      const std::string d = next();
      const size_t eq = d.find('=');
      a.defines[d.substr(0, eq)] = eq == std::string::npos ? "" : d.substr(eq + 1);
    } else if (a.scene.empty()) a.scene = s;
    else if (a.name.empty() && s.find('=') != std::string::npos) {
      a.name = s.substr(0, s.find('='));
      a.values = range_values(s.substr(s.find('=') + 1));
    } else {
      std::fprintf(stderr, "unknown argument '%s'\n", s.c_str());
      std::exit(2);
    }
  }
  for (const std::string& v : a.ref_points)
    if (std::find(a.values.begin(), a.values.end(), v) == a.values.end())
      std::fprintf(stderr, "--ref-points: %s is not a value of the sweep\n", v.c_str()), std::exit(2);
  if (a.scene.empty() || a.name.empty()) {
    std::fprintf(stderr, "usage: one_pass_sweep_bench SCENE NAME=START:STOP:STEP [-D n=v] [--spp N] [--ref-spp N] "
                         "[--ref-every K | --ref-points V,...] [--cache DIR] [--threads N]\n");
    std::exit(2);
  }
  return a;
}

struct Timed {
  double wall = 0, cpu = 0;
};

template <class F>
Timed timed(F&& f) {
  const double c0 = bench::process_cpu_seconds();
  const auto t0 = Clock::now();
  f();
  return {std::chrono::duration<double>(Clock::now() - t0).count(), bench::process_cpu_seconds() - c0};
}

SceneDescription point(const Args& a, const std::string& value) {
  std::map<std::string, std::string> d = a.defines;
  d[a.name] = value;
  return load_scene_description(a.scene, d);
}

RenderResult render_alone(const Args& a, const std::string& value, uint32_t spp, uint64_t seed) {
  RenderSettings s;
  s.spp = spp;
  s.seed = seed;
  s.threads = a.threads;
  return render(*build_scene(point(a, value)), s);
}

// The standalone reference of one point, rendered once and kept in the cache.
RgbImage reference(const Args& a, const std::string& value) {
  const std::string stem = std::filesystem::path(a.scene).stem().string();
  std::string key = stem + "_" + a.name + "=" + value;
  for (const auto& [n, v] : a.defines) key += "_" + n + "=" + v;
  const std::string path = a.cache + "/one_pass_ref_" + key + "_" + std::to_string(a.ref_spp) + "spp.exr";
  if (std::filesystem::exists(path)) return read_exr(path);
  std::filesystem::create_directories(a.cache);
  std::fprintf(stderr, "rendering the reference of %s=%s at %u spp...\n", a.name.c_str(), value.c_str(), a.ref_spp);
  const RenderResult r = render_alone(a, value, a.ref_spp, 1234567);
  write_exr(path, r.image);
  return r.image;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  const size_t n = a.values.size();
  const std::string& middle = a.values[n / 2];
  std::printf("%s, %s over %zu points (%s .. %s), %u spp, threads %d\n", a.scene.c_str(), a.name.c_str(), n,
              a.values.front().c_str(), a.values.back().c_str(), a.spp, a.threads);

  // Time, side by side: one point alone, the one-pass sweep, one point alone again.
  const std::string load_before = bench::load_averages();
  RenderSettings settings;
  settings.spp = a.spp;
  settings.seed = 1;
  settings.threads = a.threads;
  std::vector<RenderResult> swept;
  std::string decision;
  const Timed alone1 = timed([&] { render_alone(a, middle, a.spp, 1); });
  const Timed sweep = timed([&] {
    std::vector<SceneDescription> points;
    for (const std::string& v : a.values) points.push_back(point(a, v));
    const OnePassSweep s(std::move(points));
    decision = (s.decision().one_pass ? "one pass: " : "NOT one pass: ") + s.decision().reason;
    if (s.decision().one_pass) swept = s.render(settings);
  });
  const Timed alone2 = timed([&] { render_alone(a, middle, a.spp, 1); });
  const std::string load_after = bench::load_averages();
  std::printf("%s\n", decision.c_str());
  if (swept.empty()) return 1;
  const Timed alone = alone1.wall < alone2.wall ? alone1 : alone2;
  std::printf("load average before %s, after %s\n", load_before.c_str(), load_after.c_str());
  std::printf("one point alone (%s=%s): %.3f s wall, %.3f CPU s (the faster of two, around the sweep: %.3f, %.3f)\n",
              a.name.c_str(), middle.c_str(), alone.wall, alone.cpu, alone1.wall, alone2.wall);
  std::printf("one-pass sweep of %zu points: %.3f s wall, %.3f CPU s: %.2fx one point's wall time, %.2fx its CPU "
              "time (%zu separate renders would take about %.0fx)\n",
              n, sweep.wall, sweep.cpu, sweep.wall / alone.wall, sweep.cpu / alone.cpu, n, double(n));
  int64_t invalid = 0;
  for (const RenderResult& r : swept) invalid += r.stats.invalid_samples;
  std::printf("NaN/Inf samples dropped over all points: %lld\n", (long long)invalid);
  if (a.ref_spp == 0) return 0;

  std::printf("\n%10s %14s %14s %8s\n", a.name.c_str(), "relMSE alone", "relMSE 1-pass", "ratio");
  std::vector<double> ratios;
  std::vector<size_t> measured;
  for (size_t k = 0; k < n; k += size_t(a.ref_every))
    if (a.ref_points.empty()) measured.push_back(k);
  for (const std::string& v : a.ref_points) {
    measured.push_back(size_t(std::find(a.values.begin(), a.values.end(), v) - a.values.begin()));
  }
  for (size_t k : measured) {
    const RgbImage ref = reference(a, a.values[k]);
    const double e_alone = rel_mse(render_alone(a, a.values[k], a.spp, 1).image, ref);
    const double e_sweep = rel_mse(swept[k].image, ref);
    ratios.push_back(e_sweep / e_alone);
    std::printf("%10s %14.4e %14.4e %8.3f\n", a.values[k].c_str(), e_alone, e_sweep, ratios.back());
  }
  std::vector<double> sorted = ratios;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted.size() % 2 ? sorted[sorted.size() / 2]
                                          : 0.5 * (sorted[sorted.size() / 2 - 1] + sorted[sorted.size() / 2]);
  std::printf("relMSE ratio (one pass / alone) over %zu points: median %.3f, worst %.3f\n", ratios.size(), median,
              sorted.back());
  return 0;
}
