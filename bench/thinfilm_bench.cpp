// Thin-film benchmark. Prints:
//  1. the cost of one BSDF sample (4 hero wavelengths, s and p) for a bare `dielectric`, a bare
//     `conductor` (Au), and `thinfilm` over each, thin-walled, and a 14-layer `multilayer`, in
//     ns per call: the median of 9 runs over the same angles and wavelength sets, the cases
//     interleaved within each run so that all see the same load of the shared machine, timed in
//     thread CPU time. The wavelength sets are drawn before the timing (they are not the BSDF's
//     work, and would add the same constant to every case);
//  2. the cost of the Fresnel term alone: the plain dielectric's fresnel_dielectric against the
//     film's FresnelTerm (4 hero wavelengths, s and p) and the optics calls inside it, the same
//     way;
//  3. speed against error for the soap bubble and the gold-film scenes: seconds, spp and relMSE
//     against a reference of our own at `--ref-spp` (same scene, another seed);
//  4. how fast the noise falls with spp there and in the diffuse Cornell box: the slope of
//     log relMSE against log spp (−1 for an unbiased Monte Carlo estimator without spectral
//     artefacts; the spectral noise of the film's colours shows as a larger constant, not as
//     another slope).
// Writes the figures also as CSV (--csv FILE).
//
//   build/bench/thinfilm_bench [--scenes DIR] [--ref-spp 512] [--width 64] [-t THREADS]
//                              [--skip-render] [--csv out/thinfilm_bench.csv]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "bench_bsdf.h"
#include "bench_timing.h"
#include "spectra/bsdfs/conductor.h"
#include "spectra/bsdfs/dielectric.h"
#include "spectra/bsdfs/multilayer.h"
#include "spectra/bsdfs/thinfilm.h"
#include "spectra/render/render.h"
#include "spectra/render/render_scene.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"
#include "spectra/optics/fresnel.h"
#include "spectra/optics/ior.h"
#include "spectra/color/spectrum.h"
#include "spectra/optics/airy_film.h"

#include "rel_mse.h"

using namespace spectra;

namespace {

using bench::bsdf_from;
using bench::median;
using bench::thread_ns;

// The same inputs for every case: directions, lobe numbers and wavelength sets.
struct SampleInputs {
  static constexpr int kN = 1 << 16;
  std::vector<Vec3> wi;
  std::vector<float> u1;
  std::vector<SampledWavelengths> w;
  SampleInputs() : wi(kN), u1(kN) {
    uint32_t state = 12345;
    const auto next = [&] {
      state = state * 1664525u + 1013904223u;
      return (state >> 8) * (1.0f / 16777216.0f);
    };
    w.reserve(kN);
    for (int i = 0; i < kN; ++i) {
      const float cos_t = 0.02f + 0.98f * next(), phi = 6.2831853f * next();
      const float sin_t = std::sqrt(1 - cos_t * cos_t);
      wi[i] = Vec3(sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t);
      u1[i] = next();
      w.push_back(SampledWavelengths::sample(next()));
    }
  }
};

// ns of thread CPU time per sample() call over the inputs, one pass.
double ns_per_sample(const Bsdf& bsdf, const SampleInputs& in) {
  const SurfaceInteraction si{};
  volatile float sink = 0;
  float acc = 0;
  const double t0 = thread_ns();
  for (int i = 0; i < SampleInputs::kN; ++i) {
    SampledWavelengths w = in.w[i];
    const auto s = bsdf.sample(si, in.wi[i], in.u1[i], Vec2(0.5f, 0.5f), w);
    if (s) acc += s->weight[0] + s->weight[3];
  }
  const double ns = (thread_ns() - t0) / SampleInputs::kN;
  sink = sink + acc;
  return ns;
}

// One timed loop of `calls` evaluations; returns ns per evaluation.
template <typename Fn>
double ns_per_eval(int calls, Fn fn) {
  volatile float sink = 0;
  float acc = 0;
  const double t0 = thread_ns();
  for (int i = 0; i < calls; ++i) acc += fn(i);
  const double ns = (thread_ns() - t0) / calls;
  sink = sink + acc;
  return ns;
}

struct Args {
  std::string scenes = "scenes", csv;
  int ref_spp = 512, width = 64, threads = 0;
  bool skip_render = false;
};

}  // namespace

int main(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", k.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (k == "--scenes") a.scenes = value();
    else if (k == "--ref-spp") a.ref_spp = std::atoi(value().c_str());
    else if (k == "--width") a.width = std::atoi(value().c_str());
    else if (k == "-t") a.threads = std::atoi(value().c_str());
    else if (k == "--csv") a.csv = value();
    else if (k == "--skip-render") a.skip_render = true;
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  FILE* csv = a.csv.empty() ? nullptr : std::fopen(a.csv.c_str(), "w");
  if (csv) std::fprintf(csv, "kind,name,value1,value2,value3\n");

  // ---- 1. cost per BSDF sample ------------------------------------------------------------
  std::vector<SceneDescription> keep;
  const std::string glass = R"(<bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>)";
  const std::string gold = R"(<bsdf type="conductor"><string name="material" value="Au"/></bsdf>)";
  std::string bragg = R"(<bsdf type="multilayer"><integer name="repeat" value="7"/>
      <bsdf type="layer"><float name="ior" value="2.35"/><float name="thickness" value="58"/></bsdf>
      <bsdf type="layer"><float name="ior" value="1.46"/><float name="thickness" value="94"/></bsdf>)" + glass + "</bsdf>";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"dielectric (bare)", glass},
      {"thinfilm over dielectric", R"(<bsdf type="thinfilm"><float name="thickness" value="500"/>)" + glass + "</bsdf>"},
      {"thinfilm thin-walled (bubble)",
       R"(<bsdf type="thinfilm"><float name="thickness" value="500"/><boolean name="thin_walled" value="true"/></bsdf>)"},
      {"thinfilm absorbing (k=0.05)",
       R"(<bsdf type="thinfilm"><float name="thickness" value="500"/><float name="film_k" value="0.05"/>)" + glass + "</bsdf>"},
      {"conductor Au (bare)", gold},
      {"thinfilm over conductor Au", R"(<bsdf type="thinfilm"><float name="thickness" value="230"/><float name="film_ior" value="2.6"/>)" + gold + "</bsdf>"},
      {"multilayer 14 layers over dielectric", bragg},
  };
  constexpr int kRuns = 9;
  const SampleInputs inputs;
  std::vector<std::unique_ptr<Bsdf>> bsdfs;
  for (const auto& c : cases) bsdfs.push_back(bsdf_from(c.second, keep));
  std::vector<std::vector<double>> sample_ns(cases.size());
  for (int r = 0; r < kRuns; ++r)
    for (size_t c = 0; c < cases.size(); ++c) sample_ns[c].push_back(ns_per_sample(*bsdfs[c], inputs));
  std::printf("== BSDF sample cost (4 hero wavelengths, s and p; ns of thread CPU time, median of %d "
              "interleaved runs of %d calls)\n", kRuns, SampleInputs::kN);
  double base_dielectric = 0, base_conductor = 0;
  for (size_t c = 0; c < cases.size(); ++c) {
    const std::string& name = cases[c].first;
    const double ns = median(sample_ns[c]);
    if (name == "dielectric (bare)") base_dielectric = ns;
    if (name == "conductor Au (bare)") base_conductor = ns;
    const double base = name.find("Au") != std::string::npos ? base_conductor : base_dielectric;
    std::printf("  %-38s %8.1f ns/sample  %5.2fx its bare base\n", name.c_str(), ns, ns / base);
    if (csv) std::fprintf(csv, "ns_per_sample,\"%s\",%.2f,%.3f,\n", name.c_str(), ns, ns / base);
  }

  // ---- 2. cost of the Fresnel term alone ------------------------------------------------------
  // Each evaluation is a call the compiler cannot inline into the timing loop (a function
  // pointer for the plain dielectric, the FresnelTerm virtual for the film), as in the BSDFs, so
  // that no case is vectorised across loop iterations, which no renderer does.
  {
    constexpr int kCalls = 1 << 16;
    std::vector<float> cosines(kCalls), eta(kCalls);
    uint32_t state = 777;
    const auto next = [&] {
      state = state * 1664525u + 1013904223u;
      return (state >> 8) * (1.0f / 16777216.0f);
    };
    for (int i = 0; i < kCalls; ++i) {
      cosines[i] = 0.02f + 0.98f * next();
      eta[i] = 1.45f + 0.1f * next();
    }
    DielectricFresnel<float> (*volatile dielectric_fn)(float, float) = &fresnel_dielectric;
    PolarizedRT<float> (*volatile airy_float_fn)(float, float, std::complex<float>, float, std::complex<float>,
                                                 float) = &airy_film;
    PolarizedRTLanes (*volatile lanes_fn)(const AiryFilmLanesInput&) = &airy_film_lanes;
    const auto dielectric_f = dielectric_fn;
    const auto airy_float = airy_float_fn;
    const auto lanes = lanes_fn;
    const auto film_term =
        make_thin_film_term(make_constant(1.0), make_constant(1.33), make_uniform_spectrum(0.0f), 500.0f);
    const auto absorbing_term =
        make_thin_film_term(make_constant(1.0), make_constant(1.33), make_uniform_spectrum(0.05f), 500.0f);
    const SurfaceInteraction si{};
    const SampledSpectrum n_glass(1.5f), k_zero(0.0f), n_gold(0.27f), k_gold(2.9f);
    struct Eval {
      std::string name;
      std::function<double()> run;
      std::vector<double> ns;
    };
    std::vector<Eval> evals;
    evals.push_back({"fresnel_dielectric float, 1 call (the plain dielectric)", [&] {
                       return ns_per_eval(kCalls, [&](int i) { return dielectric_f(cosines[i], eta[i]).R; });
                     }});
    evals.push_back({"fresnel_dielectric float, 4 calls (one per wavelength)", [&] {
                       return ns_per_eval(kCalls, [&](int i) {
                         float r = 0;
                         for (int j = 0; j < 4; ++j) r += dielectric_f(cosines[i], eta[i] + 0.01f * j).R;
                         return r;
                       });
                     }});
    evals.push_back({"thinfilm FresnelTerm::eval, glass (4 wavelengths)", [&] {
                       return ns_per_eval(kCalls, [&](int i) {
                         return film_term->eval(cosines[i], n_glass, k_zero, inputs.w[i], si).R[0];
                       });
                     }});
    evals.push_back({"thinfilm FresnelTerm::eval, absorbing film", [&] {
                       return ns_per_eval(kCalls, [&](int i) {
                         return absorbing_term->eval(cosines[i], n_glass, k_zero, inputs.w[i], si).R[0];
                       });
                     }});
    evals.push_back({"thinfilm FresnelTerm::eval, gold substrate", [&] {
                       return ns_per_eval(kCalls, [&](int i) {
                         return film_term->eval(cosines[i], n_gold, k_gold, inputs.w[i], si).R[0];
                       });
                     }});
    evals.push_back({"thinfilm FresnelTerm::eval, from inside (TIR)", [&] {
                       return ns_per_eval(kCalls, [&](int i) {
                         return film_term->eval(-cosines[i], n_glass, k_zero, inputs.w[i], si).R[0];
                       });
                     }});
    evals.push_back({"airy_film_lanes (4 wavelengths, double)", [&] {
                       return ns_per_eval(kCalls, [&](int i) {
                         AiryFilmLanesInput in;
                         for (int j = 0; j < 4; ++j) {
                           in.cos_theta_i[j] = cosines[i];
                           in.eta_ambient[j] = 1.0;
                           in.film_n[j] = 1.33;
                           in.film_k[j] = 0.0;
                           in.thickness_nm[j] = 500.0;
                           in.substrate_n[j] = 1.5;
                           in.substrate_k[j] = 0.0;
                           in.wavelength_nm[j] = inputs.w[i].lambda_nm(j);
                         }
                         return float(lanes(in).R_s[0]);
                       });
                     }});
    evals.push_back({"before: 4 x airy_film float (one per wavelength)", [&] {
                       return ns_per_eval(kCalls, [&](int i) {
                         float r = 0;
                         for (int j = 0; j < 4; ++j)
                           r += airy_float(cosines[i], 1.0f, {1.33f, 0.0f}, 500.0f, {1.5f, 0.0f},
                                           inputs.w[i].lambda_nm(j))
                                    .R_s;
                         return r;
                       });
                     }});
    evals.push_back({"AiryFilm<double>: prepare + 4 wavelengths", [&] {
                       return ns_per_eval(kCalls, [&](int i) {
                         const AiryFilm<double> film(cosines[i], 1.0, {1.33, 0.0}, {1.5, 0.0});
                         double r = 0;
                         for (int j = 0; j < 4; ++j) r += film(500.0, inputs.w[i].lambda_nm(j)).R_s;
                         return float(r);
                       });
                     }});
    for (int r = 0; r < kRuns; ++r)
      for (Eval& e : evals) e.ns.push_back(e.run());
    std::printf("\n== Fresnel term cost (ns of thread CPU time per evaluation, median of %d interleaved runs "
                "of %d calls)\n", kRuns, kCalls);
    const double base = median(evals.front().ns);
    for (const Eval& e : evals) {
      const double ns = median(e.ns);
      std::printf("  %-58s %7.1f ns  %5.2fx fresnel_dielectric\n", e.name.c_str(), ns, ns / base);
      if (csv) std::fprintf(csv, "ns_per_fresnel,\"%s\",%.2f,%.3f,\n", e.name.c_str(), ns, ns / base);
    }
  }
  if (a.skip_render) return 0;

  // ---- 2./3. speed against error ------------------------------------------------------------
  struct SceneCase {
    std::string file;
    std::map<std::string, std::string> defines;
  };
  const int height = a.width * 3 / 4;
  const std::vector<SceneCase> scenes = {
      {"soap_bubble.xml", {{"thickness", "500"}}},
      {"gold_film_sphere.xml", {}},
      {"cbox.xml", {}},
  };
  std::printf("\n== speed vs error at %dx%d against %d-spp references (another seed)\n", a.width, height, a.ref_spp);
  std::printf("  %-22s %6s %9s %12s\n", "scene", "spp", "seconds", "relMSE");
  for (const SceneCase& sc : scenes) {
    std::map<std::string, std::string> defines = sc.defines;
    const std::string path = a.scenes + "/" + sc.file;
    SceneDescription desc;
    try {
      // Every scene of ours declares resolution_x/resolution_y; the Cornell box may not.
      auto d = defines;
      d["resolution_x"] = std::to_string(a.width);
      d["resolution_y"] = std::to_string(height);
      desc = load_scene_description(path, d);
    } catch (const SceneError&) {
      desc = load_scene_description(path, defines);
    }
    const auto scene = build_scene(desc);
    if (scene->film.width != a.width) {
      std::printf("  %-22s (renders at its own %dx%d)\n", sc.file.c_str(), scene->film.width, scene->film.height);
    }
    RenderSettings rs;
    rs.threads = a.threads;
    rs.spp = uint32_t(a.ref_spp);
    rs.seed = 1000003;
    const RenderResult ref = render(*scene, rs);
    std::printf("  %-22s %6d %9.2f %12s  (reference, %lld NaN/Inf)\n", sc.file.c_str(), a.ref_spp, ref.stats.seconds,
                "-", (long long)ref.stats.invalid_samples);
    std::vector<double> log_spp, log_err;
    for (int spp : {4, 8, 16, 32, 64}) {
      rs.spp = uint32_t(spp);
      rs.seed = 7;
      const RenderResult r = render(*scene, rs);
      const double e = rel_mse(r.image, ref.image);
      std::printf("  %-22s %6d %9.3f %12.5f\n", sc.file.c_str(), spp, r.stats.seconds, e);
      if (csv) std::fprintf(csv, "render,%s,%d,%.4f,%.6f\n", sc.file.c_str(), spp, r.stats.seconds, e);
      log_spp.push_back(std::log(double(spp)));
      log_err.push_back(std::log(e));
    }
    // Least-squares slope of log relMSE on log spp.
    double mx = 0, my = 0;
    for (size_t i = 0; i < log_spp.size(); ++i) mx += log_spp[i] / log_spp.size(), my += log_err[i] / log_spp.size();
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < log_spp.size(); ++i) sxy += (log_spp[i] - mx) * (log_err[i] - my), sxx += (log_spp[i] - mx) * (log_spp[i] - mx);
    const double slope = sxy / sxx, at64 = std::exp(my + slope * (std::log(64.0) - mx));
    std::printf("  %-22s slope of log relMSE vs log spp: %.3f (relMSE at 64 spp from the fit: %.5f)\n", sc.file.c_str(),
                slope, at64);
    if (csv) std::fprintf(csv, "slope,%s,%.4f,%.6f,\n", sc.file.c_str(), slope, at64);
  }
  if (csv) std::fclose(csv);
  return 0;
}
