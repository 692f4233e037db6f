// Large-mesh benchmark: load time of a generated 1M-triangle binary PLY, Embree BVH build time,
// and the path tracer's ray throughput on it. Prints medians of several runs.
//
//   build/bench/mesh_bench [--triangles N] [--runs R] [-t THREADS]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "spectra/render/perspective_camera.h"
#include "spectra/bsdfs/diffuse.h"
#include "spectra/render/integrator.h"
#include "spectra/shapes/mesh.h"
#include "spectra/render/render.h"
#include "spectra/render/render_scene.h"

using namespace spectra;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// A bumpy height field over [-1,1]² with per-vertex normals and uvs: n×n quads, 2n² triangles.
TriangleMesh make_terrain(int n) {
  TriangleMesh m;
  const int verts = n + 1;
  m.positions.reserve(size_t(verts) * verts);
  for (int j = 0; j < verts; ++j)
    for (int i = 0; i < verts; ++i) {
      const float x = -1 + 2.0f * i / n, y = -1 + 2.0f * j / n;
      const float h = 0.05f * std::sin(23 * x) * std::cos(17 * y) + 0.02f * std::sin(71 * x + 53 * y);
      m.positions.push_back(Vec3(x, h, y));
      const float dhdx = 0.05f * 23 * std::cos(23 * x) * std::cos(17 * y) + 0.02f * 71 * std::cos(71 * x + 53 * y);
      const float dhdy = -0.05f * 17 * std::sin(23 * x) * std::sin(17 * y) + 0.02f * 53 * std::cos(71 * x + 53 * y);
      m.normals.push_back(normalize(Vec3(-dhdx, 1, -dhdy)));
      m.uvs.push_back(Vec2(float(i) / n, float(j) / n));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = j * verts + i, b = a + 1, c = a + verts, d = c + 1;
      for (uint32_t k : {a, c, b, b, c, d}) m.indices.push_back(k);
    }
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  long triangles = 1000000;
  int runs = 5, threads = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--triangles") && i + 1 < argc) triangles = std::atol(argv[++i]);
    else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "-t") && i + 1 < argc) threads = std::atoi(argv[++i]);
  }
  const int n = std::max(1, int(std::lround(std::sqrt(triangles / 2.0))));
  const TriangleMesh terrain = make_terrain(n);
  const std::string path = (std::filesystem::temp_directory_path() / "spectra_mesh_bench.ply").string();
  write_ply(path, terrain);
  std::printf("mesh: %zu triangles, %zu vertices, %.1f MB PLY\n", terrain.triangle_count(),
              terrain.positions.size(), std::filesystem::file_size(path) / 1e6);

  std::vector<double> load_s, build_s, mrays;
  for (int r = 0; r < runs; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    TriangleMesh m = load_ply(path);
    load_s.push_back(seconds_since(t0));

    RenderScene scene;
    auto shape = make_mesh_shape(std::move(m), false, false, "terrain");
    shape->bsdf = make_diffuse_bsdf(make_uniform_spectrum(0.6f));
    scene.add_shape(std::move(shape));
    scene.add_emitter(make_constant_emitter(make_d65_spectrum(1.0f)));
    scene.commit();
    build_s.push_back(scene.bvh_build_seconds);

    scene.film.width = 256;
    scene.film.height = 256;
    scene.camera = std::make_unique<PerspectiveCamera>(
        Transform::look_at(Vec3(0, 0.6f, 1.6f), Vec3(0, 0, 0), Vec3(0, 1, 0)), 50.0f, FovAxis::X, 256, 256,
        0.01f, 100.0f);
    scene.sampler.sample_count = 8;
    scene.integrator = make_path_integrator(5, 5, false);
    RenderSettings settings;
    settings.threads = threads;
    const RenderResult res = render(scene, settings);
    mrays.push_back(res.stats.rays / res.stats.seconds * 1e-6);
  }
  std::filesystem::remove(path);
  std::printf("PLY load: median %.3f s over %d runs\n", median(load_s), runs);
  std::printf("BVH build: median %.3f s\n", median(build_s));
  std::printf("path tracing (diffuse terrain under a sky, max_depth 5): median %.2f Mrays/s\n", median(mrays));
  return 0;
}
