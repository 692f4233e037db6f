// Rough-base benchmark: the cost of `roughconductor` and `roughdielectric`, bare and under a
// coating (`thinfilm`, `multilayer`), per call of sample(), eval() and eval_and_sample() (with a
// light direction), 4 hero wavelengths, in ns per call: the fastest of several runs over the same
// set of directions, random numbers and wavelength sets, in thread CPU time (on a shared machine
// the wall clock counts the time other processes take; the fastest run is the least disturbed). The bare rows are the no-regression figures
// of the coating hook (fresnel_term.h: a null term keeps the inline Fresnel code); run this
// binary built from two commits to compare them. A coated case that the build cannot make (an
// older commit without coated rough bases) prints "n/a".
//
//   build/bench/rough_base_bench [--runs 15] [--bare-only] [--csv out/rough_base_bench.csv]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_bsdf.h"
#include "bench_timing.h"
#include "spectra/scene/scene_error.h"

using namespace spectra;

namespace {

using bench::bsdf_from;
using bench::thread_ns;

struct Inputs {
  std::vector<Vec3> wi, wo;
  std::vector<float> u1, ul;
  std::vector<Vec2> u2;
};

// Directions over the upper hemisphere, or over the whole sphere for a two-sided interface.
Inputs make_inputs(bool both_sides) {
  constexpr int kN = 1 << 15;
  Inputs in;
  uint32_t state = 12345;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) * (1.0f / 16777216.0f);
  };
  const auto direction = [&] {
    const float cos_t = 0.02f + 0.98f * next(), phi = 6.2831853f * next();
    const float sin_t = std::sqrt(1 - cos_t * cos_t);
    const float side = both_sides && next() < 0.5f ? -1.0f : 1.0f;
    return Vec3(sin_t * std::cos(phi), sin_t * std::sin(phi), side * cos_t);
  };
  for (int i = 0; i < kN; ++i) {
    in.wi.push_back(direction());
    in.wo.push_back(direction());
    in.u1.push_back(next());
    in.ul.push_back(next());
    const float a = next();
    in.u2.emplace_back(a, next());
  }
  return in;
}

enum class Call { Sample, Eval, EvalAndSample };

double ns_per_call(const Bsdf& bsdf, const Inputs& in, Call call, int runs) {
  const SurfaceInteraction si{};
  const size_t n = in.wi.size();
  std::vector<double> times;
  volatile float sink = 0;
  for (int r = 0; r < runs; ++r) {
    float acc = 0;
    const double t0 = thread_ns();
    for (size_t i = 0; i < n; ++i) {
      SampledWavelengths w = SampledWavelengths::sample(in.ul[i]);
      if (call == Call::Sample) {
        const auto s = bsdf.sample(si, in.wi[i], in.u1[i], in.u2[i], w);
        if (s) acc += s->weight[0] + s->weight[3] + s->pdf;
      } else if (call == Call::Eval) {
        acc += bsdf.eval(si, in.wi[i], in.wo[i], w)[0] + bsdf.pdf(si, in.wi[i], in.wo[i], w);
      } else {
        const BsdfVertex v = bsdf.eval_and_sample(si, in.wi[i], &in.wo[i], in.u1[i], in.u2[i], w);
        acc += v.f_light[0] + v.pdf_light + (v.sample ? v.sample->weight[0] : 0.0f);
      }
    }
    times.push_back((thread_ns() - t0) / double(n));
    sink = sink + acc;
  }
  return *std::min_element(times.begin(), times.end());
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 15;
  std::string csv_path;
  bool bare_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--runs" && i + 1 < argc) runs = std::atoi(argv[++i]);
    else if (k == "--bare-only") bare_only = true;
    else if (k == "--csv" && i + 1 < argc) csv_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: rough_base_bench [--runs N] [--bare-only] [--csv FILE]\n");
      return 2;
    }
  }
  FILE* csv = csv_path.empty() ? nullptr : std::fopen(csv_path.c_str(), "w");
  if (csv) std::fprintf(csv, "name,sample_ns,eval_ns,eval_and_sample_ns\n");

  const std::string au = R"(<string name="distribution" value="ggx"/><string name="material" value="Au"/>
      <float name="alpha" value="0.2"/>)";
  const std::string glass = R"(<string name="distribution" value="ggx"/><float name="int_ior" value="1.5"/>
      <float name="alpha" value="0.2"/>)";
  const std::string rc = "<bsdf type=\"roughconductor\">" + au + "</bsdf>";
  const std::string rd = "<bsdf type=\"roughdielectric\">" + glass + "</bsdf>";
  const std::string film = R"(<bsdf type="thinfilm"><float name="thickness" value="230"/><float name="film_ior" value="2.6"/>)";
  struct Case {
    std::string name, xml;
    bool both_sides;
  };
  const std::vector<Case> cases = {
      {"roughconductor Au (bare)", rc, false},
      {"roughdielectric 1.5 (bare)", rd, true},
      {"roughdielectric sf11 (bare, dispersive)",
       R"(<bsdf type="roughdielectric"><string name="distribution" value="ggx"/><string name="int_ior" value="glass:sf11"/>
          <float name="alpha" value="0.2"/></bsdf>)",
       true},
      {"thinfilm over roughconductor Au", film + rc + "</bsdf>", false},
      {"thinfilm over roughdielectric 1.5", film + rd + "</bsdf>", true},
      {"multilayer 4 layers over roughconductor", R"(<bsdf type="multilayer"><integer name="repeat" value="2"/>
          <bsdf type="layer"><float name="ior" value="2.35"/><float name="thickness" value="58"/></bsdf>
          <bsdf type="layer"><float name="ior" value="1.46"/><float name="thickness" value="94"/></bsdf>)" + rc + "</bsdf>",
       false},
  };
  std::printf("== rough BSDF cost, ns per call (4 hero wavelengths; fastest of %d runs of 32768 calls, thread CPU time)\n",
              runs);
  std::printf("  %-42s %10s %10s %16s\n", "bsdf", "sample", "eval+pdf", "eval_and_sample");
  std::vector<SceneDescription> keep;
  const Inputs upper = make_inputs(false), sphere = make_inputs(true);
  for (const Case& c : cases) {
    if (bare_only && c.name.find("(bare") == std::string::npos) continue;
    std::unique_ptr<Bsdf> bsdf;
    try {
      bsdf = bsdf_from(c.xml, keep);
    } catch (const SceneError&) {
      std::printf("  %-42s %10s\n", c.name.c_str(), "n/a");
      continue;
    }
    const Inputs& in = c.both_sides ? sphere : upper;
    const double s = ns_per_call(*bsdf, in, Call::Sample, runs);
    const double e = ns_per_call(*bsdf, in, Call::Eval, runs);
    const double es = ns_per_call(*bsdf, in, Call::EvalAndSample, runs);
    std::printf("  %-42s %10.1f %10.1f %16.1f\n", c.name.c_str(), s, e, es);
    if (csv) std::fprintf(csv, "%s,%.2f,%.2f,%.2f\n", c.name.c_str(), s, e, es);
  }
  if (csv) std::fclose(csv);
  return 0;
}
