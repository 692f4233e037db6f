// What geometry reuse saves in a sweep that changes only a light: N points of a
// light-temperature sweep over a scene with a large mesh, once building every point from scratch
// (load_scene_description + build_scene: mesh parse and BVH build each time), once building the
// first point and then only rebuilding materials and emitters (rebuild_materials). Prints the
// seconds of each, for the scene setup alone and with a small render, and writes a CSV line.
//
//   sweep_reuse_bench [--triangles N] [--points N] [--spp N] [--csv FILE]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "spectra/render/render.h"
#include "spectra/render/render_scene.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"

using namespace spectra;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A UV sphere of about `triangles` triangles, as OBJ text.
void write_sphere_obj(const std::string& path, int triangles) {
  const int rings = std::max(4, int(std::sqrt(triangles / 2.0))), segments = rings;
  std::ofstream out(path);
  for (int i = 0; i <= rings; ++i) {
    const double theta = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments;
      out << "v " << std::sin(theta) * std::cos(phi) << " " << std::cos(theta) << " " << std::sin(theta) * std::sin(phi) << "\n";
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = i * segments + j + 1, b = i * segments + (j + 1) % segments + 1;
      const int c = a + segments, d = b + segments;
      out << "f " << a << " " << c << " " << b << "\nf " << b << " " << c << " " << d << "\n";
    }
}

const char* kScene = R"(<scene version="3.0.0">
  <default name="temperature" value="3000"/>
  <integrator type="path"><integer name="max_depth" value="3"/></integrator>
  <sensor type="perspective"><float name="fov" value="40"/>
    <transform name="to_world"><lookat origin="0, 0.5, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="1"/></sampler>
    <film type="hdrfilm"><integer name="width" value="64"/><integer name="height" value="48"/></film></sensor>
  <shape type="obj"><string name="filename" value="sphere.obj"/>
    <bsdf type="diffuse"><float name="reflectance" value="0.7"/></bsdf></shape>
  <shape type="rectangle"><transform name="to_world"><rotate x="1" angle="90"/><translate y="2"/></transform>
    <emitter type="area"><spectrum type="blackbody" name="radiance">
      <float name="temperature" value="$temperature"/><string name="normalize" value="luminance"/>
    </spectrum></emitter></shape>
</scene>)";

}  // namespace

int main(int argc, char** argv) {
  int triangles = 400000, points = 8, spp = 1;
  std::string csv;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--triangles")) triangles = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--points")) points = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--spp")) spp = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--csv")) csv = argv[i + 1];
  }
  const std::string dir = (std::filesystem::temp_directory_path() / "spectra_sweep_reuse_bench").string();
  std::filesystem::create_directories(dir);
  write_sphere_obj(dir + "/sphere.obj", triangles);
  std::ofstream(dir + "/scene.xml") << kScene;
  const std::string scene_path = dir + "/scene.xml";
  RenderSettings settings;
  settings.spp = uint32_t(spp);

  auto temperature = [&](int i) { return std::to_string(2000 + 1000 * i); };
  double fresh_setup = 0, fresh_total = 0, reuse_setup = 0, reuse_total = 0;
  size_t tris = 0;
  {
    const auto t0 = Clock::now();
    for (int i = 0; i < points; ++i) {
      const auto s0 = Clock::now();
      const auto scene = build_scene(load_scene_description(scene_path, {{"temperature", temperature(i)}}));
      fresh_setup += seconds_since(s0);
      tris = scene->triangle_count();
      render(*scene, settings);
    }
    fresh_total = seconds_since(t0);
  }
  {
    const auto t0 = Clock::now();
    std::unique_ptr<RenderScene> scene;
    for (int i = 0; i < points; ++i) {
      const auto s0 = Clock::now();
      const SceneDescription desc = load_scene_description(scene_path, {{"temperature", temperature(i)}});
      if (scene && scene->geometry_key == geometry_key(desc)) rebuild_materials(*scene, desc);
      else scene = build_scene(desc);
      reuse_setup += seconds_since(s0);
      render(*scene, settings);
    }
    reuse_total = seconds_since(t0);
  }
  std::printf("sweep_reuse_bench: %d points of a light-temperature sweep, %zu triangles, 64x48 at %d spp\n",
              points, tris, spp);
  std::printf("  scene setup:    %.3f s from scratch, %.3f s with reuse (%.1fx less)\n", fresh_setup, reuse_setup,
              reuse_setup > 0 ? fresh_setup / reuse_setup : 0.0);
  std::printf("  setup + render: %.3f s from scratch, %.3f s with reuse (%.1fx less)\n", fresh_total, reuse_total,
              reuse_total > 0 ? fresh_total / reuse_total : 0.0);
  if (!csv.empty()) {
    const bool header = !std::filesystem::exists(csv);
    std::ofstream out(csv, std::ios::app);
    if (header) out << "points,triangles,spp,setup_fresh_s,setup_reuse_s,total_fresh_s,total_reuse_s\n";
    out << points << "," << tris << "," << spp << "," << fresh_setup << "," << reuse_setup << "," << fresh_total << ","
        << reuse_total << "\n";
  }
  std::filesystem::remove_all(dir);
  return 0;
}
