#include <cstdio>
#include <functional>
#include <map>
#include <set>

#include "cli_args.h"
#include "commands.h"
#include "server/input_limit_flags.h"
#include "server/sweep.h"
#include "spectra/render/integrator.h"
#include "spectra/render/one_pass_sweep.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"
#include "submit_sweep.h"

namespace spectra::cli {

int info_command(int argc, char** argv) {
  ArgReader args(argc, argv, 2);
  std::string scene_path;
  std::map<std::string, std::string> defines;
  std::string root_dir;  // --root: the folder the scene's files may come from; "": the scene's
  std::vector<SweepArg> axes;  // --sweep: say how the sweep would run
  bool zip = false;
  InputLimits limits;  // the defaults, or what the input limit flags set
  while (!args.done()) {
    const std::string a = args.next();
    if (a == "--sweep") axes.push_back(parse_sweep_arg(args.value_of(a)));
    else if (a == "--zip") zip = true;
    else if (a == "-D") defines.insert(parse_define(args.value_of(a)));
    else if (a.rfind("-D", 0) == 0 && a.size() > 2) defines.insert(parse_define(a.substr(2)));
    else if (a == "--root") root_dir = args.value_of(a);
    else if (const service::InputLimitFlag* f = service::find_input_limit_flag(a))
      f->set(limits, parse_integer(a, args.value_of(a), f->min, f->max));
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option '" + a + "'");
    else if (scene_path.empty()) scene_path = a;
    else throw UsageError("more than one scene given");
  }
  if (scene_path.empty()) throw UsageError("no scene file given");
  const SceneDescription desc = load_scene_description(scene_path, defines, root_dir, limits);
  for (const std::string& w : desc.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());

  // Count plugins by category and type from the description, before building. A node declared
  // once and referenced elsewhere (`ref`) sits in the tree at both places but is one object.
  std::map<std::string, std::map<std::string, int>> plugins;
  std::set<const SceneNode*> seen;
  std::function<void(const SceneNode&, int)> visit = [&](const SceneNode& n, int depth) {
    if (!seen.insert(&n).second) return;
    if (depth > 0) ++plugins[n.category][n.type];
    for (const auto& c : n.children)
      if (c) visit(*c, depth + 1);
  };
  visit(*desc.root, 0);
  const auto scene = build_scene(desc);  // validates everything, including unused parameters
  for (const std::string& w : scene->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());

  std::printf("scene: %s\n", scene_path.c_str());
  std::printf("parameters:%s\n", desc.parameters.empty() ? " (none)" : "");
  for (const auto& [name, value] : desc.parameters) std::printf("  %s = %s\n", name.c_str(), value.c_str());
  std::printf("plugins:\n");
  for (const auto& [category, types] : plugins)
    for (const auto& [type, count] : types) std::printf("  %-10s %-14s x%d\n", category.c_str(), type.c_str(), count);
  std::printf("counts: %zu shapes, %zu triangles, %zu emitters\n", scene->shapes().size(),
              scene->triangle_count(), scene->emitters().size());
  std::printf("film: %dx%d, %s filter%s\n", scene->film.width, scene->film.height,
              scene->film.filter.type == FilterType::Box    ? "box"
              : scene->film.filter.type == FilterType::Tent ? "tent"
                                                            : "gaussian",
              scene->film.spectral_bins ? (", " + std::to_string(scene->film.spectral_bins) + " spectral bins").c_str() : "");
  std::printf("sampler: %s, %u spp, seed %llu\n",
              scene->sampler.kind == SamplerSettings::Kind::Sobol ? "sobol" : "independent",
              scene->sampler.sample_count, (unsigned long long)scene->sampler.seed);
  std::printf("integrator: %s\n", scene->integrator->to_string().c_str());
  std::printf("camera: %s\n", scene->camera->to_string().c_str());
  if (!axes.empty()) {
    // Every point loads and builds, as a render would check it, and the sweep says which way
    // it would run.
    std::vector<SceneDescription> points;
    for (const service::SweepPoint& p : service::expand_sweep(sweep_message(axes, zip), 1u << 16)) {
      std::map<std::string, std::string> d = defines;
      for (const auto& [name, value] : p) d[name] = value;
      points.push_back(load_scene_description(scene_path, d, root_dir));
    }
    const size_t n = points.size();
    const OnePassSweep sweep(std::move(points));
    std::printf("sweep: %zu points, %s: %s\n", n, sweep.decision().one_pass ? "one pass" : "point by point",
                sweep.decision().reason.c_str());
  }
  return 0;
}

}  // namespace spectra::cli
