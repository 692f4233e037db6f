// Our rays per second per thread beside bare Embree's on the same scene and the same kind of rays.
//
// 1. Renders the scene with `render()` (the path integrator and everything it does per ray) and
//    reports its rays/s per thread, by wall clock and by process CPU time.
// 2. Records a set of rays of the kind a path tracer traces: camera rays, then at each hit a
//    shadow ray towards a point sampled on a randomly chosen emitter and a cosine-weighted
//    bounce, to `--depth` segments (our RenderScene finds the hits).
// 3. Traces that set again, on one thread, through
//      - RenderScene::intersect / RenderScene::occluded (Embree plus our hit completion),
//      - bare rtcIntersect1 / rtcOccluded1 on a scene of its own built here from the same
//        triangles (the same build quality as RenderScene),
//      - rtcIntersect8 / rtcOccluded8 and rtcIntersect16 / rtcOccluded16 packets of 8 and 16
//        consecutive rays, and
//      - rtcIntersect1M / rtcOccluded1M streams,
//    timed by thread CPU time, the median of --repeats passes.
// Scenes with analytic shapes (spheres, disks) are refused: bare Embree would need our own
// intersection routines for them, so the comparison would not be bare.
//
//   embree_rays_bench [SCENE.xml] [--spp N] [--threads T] [--depth D] [--repeats R]
//                     [--camera-samples M] [-D name=value]...
#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "bench_timing.h"
#include "spectra/render/render.h"
#include "spectra/render/render_scene.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"
#include "spectra/math/warp.h"

using namespace spectra;

namespace {

struct RaySet {
  std::vector<Ray> closest;   // rays that need the nearest hit
  std::vector<Ray> shadow;    // rays that only need to know whether anything is in the way
};

double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

RaySet record_rays(const RenderScene& scene, int camera_samples, int depth) {
  RaySet set;
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> uni(0.0f, 0.99999994f);
  const auto& emitters = scene.emitters();
  for (int i = 0; i < camera_samples; ++i) {
    const Vec2 film(uni(rng) * float(scene.film.width), uni(rng) * float(scene.film.height));
    Ray ray = scene.camera->generate_ray(film);
    const SampledWavelengths w = SampledWavelengths::sample(uni(rng));
    for (int d = 0; d < depth; ++d) {
      set.closest.push_back(ray);
      const auto si = scene.intersect(ray);
      if (!si) break;
      if (!emitters.empty()) {
        const Emitter& e = *emitters[std::min(size_t(uni(rng) * emitters.size()), emitters.size() - 1)];
        const Vec2 u(uni(rng), uni(rng));
        if (const auto ls = e.sample(si->p, u, w))
          set.shadow.push_back(std::isinf(ls->dist) ? si->spawn(ls->wi) : si->spawn_to(ls->p));
      }
      // Bounce on the side the ray came from.
      Frame frame = si->shading;
      if (dot(frame.n, ray.d) > 0) frame = Frame(-frame.s, frame.t, -frame.n);
      ray = si->spawn(frame.to_world(warp::square_to_cosine_hemisphere(Vec2(uni(rng), uni(rng)))));
    }
  }
  return set;
}

// An Embree scene of the scene's triangles, built as RenderScene builds its own.
struct BareScene {
  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene scene = rtcNewScene(device);
  explicit BareScene(const RenderScene& ours) {
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    for (const auto& shape : ours.shapes()) {
      const TriangleMesh* mesh = shape->mesh();
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      float* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                             3 * sizeof(float), mesh->positions.size()));
      for (size_t i = 0; i < mesh->positions.size(); ++i)
        v[3 * i] = mesh->positions[i].x, v[3 * i + 1] = mesh->positions[i].y, v[3 * i + 2] = mesh->positions[i].z;
      uint32_t* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                     3 * sizeof(uint32_t), mesh->triangle_count()));
      std::copy(mesh->indices.begin(), mesh->indices.end(), idx);
      rtcCommitGeometry(g);
      rtcAttachGeometry(scene, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene);
  }
  ~BareScene() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
};

void to_embree(const Ray& r, RTCRay& e) {
  e.org_x = r.o.x, e.org_y = r.o.y, e.org_z = r.o.z;
  e.dir_x = r.d.x, e.dir_y = r.d.y, e.dir_z = r.d.z;
  e.tnear = r.t_min, e.tfar = r.t_max;
  e.mask = ~0u, e.flags = 0, e.time = 0, e.id = 0;
}

template <int N, typename RayN>
void to_embree_packet(const Ray* rays, int n, RayN& p, int* valid) {
  for (int k = 0; k < N; ++k) {
    const Ray& r = rays[std::min(k, n - 1)];
    valid[k] = k < n ? -1 : 0;
    p.org_x[k] = r.o.x, p.org_y[k] = r.o.y, p.org_z[k] = r.o.z;
    p.dir_x[k] = r.d.x, p.dir_y[k] = r.d.y, p.dir_z[k] = r.d.z;
    p.tnear[k] = r.t_min, p.tfar[k] = r.t_max;
    p.mask[k] = ~0u, p.flags[k] = 0, p.time[k] = 0, p.id[k] = 0;
  }
}

volatile unsigned g_sink;  // keeps the traversals from being optimised away

// Thread CPU ns per ray of `trace` over the whole set, the median of `repeats` passes.
template <typename F>
double ns_per_ray(size_t rays, int repeats, F&& trace) {
  std::vector<double> runs;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = bench::thread_ns();
    trace();
    runs.push_back((bench::thread_ns() - t0) / double(rays));
  }
  return bench::median(runs);
}

// Packets of N consecutive recorded rays: closest hits (rtcIntersectN) or shadow rays
// (rtcOccludedN), in thread CPU ns per ray.
void intersect_packet(const int* valid, RTCScene scene, RTCIntersectContext* ctx, RTCRayHit8* rh) {
  rtcIntersect8(valid, scene, ctx, rh);
}
void intersect_packet(const int* valid, RTCScene scene, RTCIntersectContext* ctx, RTCRayHit16* rh) {
  rtcIntersect16(valid, scene, ctx, rh);
}
void occluded_packet(const int* valid, RTCScene scene, RTCIntersectContext* ctx, RTCRay8* r) {
  rtcOccluded8(valid, scene, ctx, r);
}
void occluded_packet(const int* valid, RTCScene scene, RTCIntersectContext* ctx, RTCRay16* r) {
  rtcOccluded16(valid, scene, ctx, r);
}

template <int N, typename RayHitN, typename RayN>
double packet_ns(RTCScene scene, const RaySet& set, int repeats, bool closest) {
  const std::vector<Ray>& rays = closest ? set.closest : set.shadow;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  return ns_per_ray(rays.size(), repeats, [&] {
    unsigned hits = 0;
    alignas(64) RayHitN rh;
    alignas(64) RayN r;
    alignas(64) int valid[N];
    for (size_t i = 0; i < rays.size(); i += N) {
      const int n = int(std::min<size_t>(N, rays.size() - i));
      if (closest) {
        to_embree_packet<N>(&rays[i], n, rh.ray, valid);
        for (int k = 0; k < N; ++k) rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        intersect_packet(valid, scene, &ctx, &rh);
        for (int k = 0; k < n; ++k) hits += rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
      } else {
        to_embree_packet<N>(&rays[i], n, r, valid);
        occluded_packet(valid, scene, &ctx, &r);
        for (int k = 0; k < n; ++k) hits += r.tfar[k] < 0;
      }
    }
    g_sink = hits;
  });
}


}  // namespace

int main(int argc, char** argv) {
  std::string scene_path = "scenes/cbox.xml";
  int spp = 64, threads = 2, depth = 8, repeats = 5, camera_samples = 200000;
  bool ftz = false;
  std::map<std::string, std::string> defines;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) { std::fprintf(stderr, "embree_rays_bench: %s needs a value\n", a.c_str()); std::exit(2); }
      return argv[++i];
    };
    if (a == "--spp") spp = std::atoi(next());
    else if (a == "--threads") threads = std::atoi(next());
    else if (a == "--depth") depth = std::atoi(next());
    else if (a == "--repeats") repeats = std::atoi(next());
    else if (a == "--camera-samples") camera_samples = std::atoi(next());
    else if (a == "--ftz") ftz = true;
    else if (a == "-D") {
      const std::string kv = next();
      const size_t eq = kv.find('=');
      if (eq == std::string::npos) { std::fprintf(stderr, "embree_rays_bench: -D wants name=value\n"); return 2; }
      defines[kv.substr(0, eq)] = kv.substr(eq + 1);
    } else if (!a.empty() && a[0] != '-') scene_path = a;
    else { std::fprintf(stderr, "embree_rays_bench: unknown option %s\n", a.c_str()); return 2; }
  }
  std::unique_ptr<RenderScene> scene;
  try {
    scene = build_scene(load_scene_description(scene_path, defines));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embree_rays_bench: %s\n", e.what());
    return 2;
  }
  for (const auto& s : scene->shapes())
    if (!s->mesh()) {
      std::fprintf(stderr, "embree_rays_bench: %s has an analytic shape (%s); bare Embree cannot trace it\n",
                   scene_path.c_str(), s->to_string().c_str());
      return 2;
    }
  auto read_load = [] {
    char loadavg[64] = "?";
    if (std::FILE* load = std::fopen("/proc/loadavg", "r")) {
      if (!std::fgets(loadavg, sizeof loadavg, load)) std::strcpy(loadavg, "?");
      std::fclose(load);
      loadavg[std::strcspn(loadavg, "\n")] = 0;
    }
    return std::string(loadavg);
  };
  const std::string load_before = read_load();

  // 1. The renderer.
  RenderSettings settings;
  settings.spp = uint32_t(spp);
  settings.threads = threads;
  const double cpu0 = process_cpu_seconds();
  const RenderResult result = render(*scene, settings);
  const double render_cpu = process_cpu_seconds() - cpu0;
  const double rays = double(result.stats.rays);
  const double render_wall_per_thread = rays / (result.stats.seconds * threads) * 1e-6;
  const double render_cpu_rate = rays / render_cpu * 1e-6;

  // 2-3. The recorded rays, traced by each route.
  const RaySet set = record_rays(*scene, camera_samples, depth);
  const BareScene bare(*scene);
  const size_t nc = set.closest.size(), ns = set.shadow.size();
  if (ftz) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  }

  const double ours_closest = ns_per_ray(nc, repeats, [&] {
    unsigned hits = 0;
    for (const Ray& r : set.closest) hits += scene->intersect(r).has_value();
    g_sink = hits;
  });
  const double ours_shadow = ns_per_ray(ns, repeats, [&] {
    unsigned hits = 0;
    for (const Ray& r : set.shadow) hits += scene->occluded(r);
    g_sink = hits;
  });
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  const double bare_closest = ns_per_ray(nc, repeats, [&] {
    unsigned hits = 0;
    for (const Ray& r : set.closest) {
      RTCRayHit rh;
      to_embree(r, rh.ray);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(bare.scene, &ctx, &rh);
      hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    }
    g_sink = hits;
  });
  const double bare_shadow = ns_per_ray(ns, repeats, [&] {
    unsigned hits = 0;
    for (const Ray& r : set.shadow) {
      RTCRay e;
      to_embree(r, e);
      rtcOccluded1(bare.scene, &ctx, &e);
      hits += e.tfar < 0;
    }
    g_sink = hits;
  });
  const double packet_closest = packet_ns<8, RTCRayHit8, RTCRay8>(bare.scene, set, repeats, true);
  const double packet_shadow = packet_ns<8, RTCRayHit8, RTCRay8>(bare.scene, set, repeats, false);
  const double packet16_closest = packet_ns<16, RTCRayHit16, RTCRay16>(bare.scene, set, repeats, true);
  const double packet16_shadow = packet_ns<16, RTCRayHit16, RTCRay16>(bare.scene, set, repeats, false);
  constexpr size_t kStream = 256;
  std::vector<RTCRayHit> stream_hits(kStream);
  std::vector<RTCRay> stream_rays(kStream);
  const double stream_closest = ns_per_ray(nc, repeats, [&] {
    unsigned hits = 0;
    for (size_t i = 0; i < nc; i += kStream) {
      const size_t n = std::min(kStream, nc - i);
      for (size_t k = 0; k < n; ++k) {
        to_embree(set.closest[i + k], stream_hits[k].ray);
        stream_hits[k].hit.geomID = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect1M(bare.scene, &ctx, stream_hits.data(), unsigned(n), sizeof(RTCRayHit));
      for (size_t k = 0; k < n; ++k) hits += stream_hits[k].hit.geomID != RTC_INVALID_GEOMETRY_ID;
    }
    g_sink = hits;
  });
  const double stream_shadow = ns_per_ray(ns, repeats, [&] {
    unsigned hits = 0;
    for (size_t i = 0; i < ns; i += kStream) {
      const size_t n = std::min(kStream, ns - i);
      for (size_t k = 0; k < n; ++k) to_embree(set.shadow[i + k], stream_rays[k]);
      rtcOccluded1M(bare.scene, &ctx, stream_rays.data(), unsigned(n), sizeof(RTCRay));
      for (size_t k = 0; k < n; ++k) hits += stream_rays[k].tfar < 0;
    }
    g_sink = hits;
  });
  const std::string load_after = read_load();

  // Mrays/s of a mix with the renderer's share of shadow rays.
  const double shadow_share = double(ns) / double(nc + ns);
  auto mix_rate = [&](double closest_ns, double shadow_ns) {
    return 1e3 / ((1 - shadow_share) * closest_ns + shadow_share * shadow_ns);
  };
  const double bare_rate = mix_rate(bare_closest, bare_shadow);
  std::printf("embree_rays_bench: %s, %zu triangles, %d spp render on %d threads; load before %s, after %s\n",
              scene_path.c_str(), scene->triangle_count(), spp, threads, load_before.c_str(), load_after.c_str());
  std::printf("  render(): %.3f s wall, %.3f s CPU, %.0f rays (%.2f per sample): %.2f Mrays/s per thread by wall, "
              "%.2f by CPU\n",
              result.stats.seconds, render_cpu, rays, rays / double(result.stats.samples), render_wall_per_thread,
              render_cpu_rate);
  std::printf("  recorded: %zu closest-hit rays, %zu shadow rays (%.0f%% shadow), one thread, median of %d\n", nc,
              ns, 100 * shadow_share, repeats);
  std::printf("  %-34s %8s %8s %12s\n", "route", "ns/ray", "ns/shad", "Mrays/s mix");
  std::printf("  %-34s %8.1f %8.1f %12.2f\n", "RenderScene::intersect / occluded", ours_closest, ours_shadow,
              mix_rate(ours_closest, ours_shadow));
  std::printf("  %-34s %8.1f %8.1f %12.2f\n", "bare rtcIntersect1 / rtcOccluded1", bare_closest, bare_shadow,
              bare_rate);
  std::printf("  %-34s %8.1f %8.1f %12.2f\n", "rtcIntersect8 / rtcOccluded8", packet_closest, packet_shadow,
              mix_rate(packet_closest, packet_shadow));
  std::printf("  %-34s %8.1f %8.1f %12.2f\n", "rtcIntersect16 / rtcOccluded16", packet16_closest, packet16_shadow,
              mix_rate(packet16_closest, packet16_shadow));
  std::printf("  %-34s %8.1f %8.1f %12.2f\n", "rtcIntersect1M / rtcOccluded1M (256)", stream_closest, stream_shadow,
              mix_rate(stream_closest, stream_shadow));
  std::printf("  renderer / bare rtcIntersect1: %.0f%% by CPU time (%.2f of %.2f Mrays/s per thread)\n",
              100 * render_cpu_rate / bare_rate, render_cpu_rate, bare_rate);
  return 0;
}
