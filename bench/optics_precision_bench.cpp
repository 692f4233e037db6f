// Float against double for the thin-film optics: the error of each precision against a long
// double evaluation over a grid of hard cases, and the cost of one evaluation (ns) next to the
// plain Fresnel terms the BSDFs use today. Prints the tables quoted in bench/README.md and
// spectra/optics/airy_film.h. Not a test: it asserts nothing.
//
//   cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release
//   cmake --build build-bench --target optics_precision_bench && build-bench/bench/optics_precision_bench
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "bench_timing.h"
#include "spectra/optics/complex_fresnel.h"
#include "spectra/optics/fresnel.h"
#include "spectra/optics/transfer_matrix_stack.h"
#include "spectra/optics/airy_film.h"

namespace {

using namespace spectra;
using LD = long double;
constexpr double kPi = 3.14159265358979323846;

struct Case {
  bool critical;  // exactly at a critical angle
  double cos_theta, eta_ambient;
  std::complex<double> film;
  double thickness_nm;
  std::complex<double> substrate;
  double wavelength_nm;
};

std::vector<Case> grid() {
  std::vector<Case> cases;
  const std::vector<std::complex<double>> films = {{1.33, 0}, {2.4, 0}, {1.0, 0},     {1.2, 0},
                                                   {1.5, 0.05}, {0.47, 2.4}};
  const std::vector<std::complex<double>> substrates = {{1.5, 0}, {1.0, 0}, {0.27, 2.9}};
  std::vector<double> cosines;
  for (int deg = 0; deg <= 90; deg += 5) cosines.push_back(std::sin((90 - deg) * kPi / 180));
  cosines.push_back(std::cos(89.9 * kPi / 180));
  const double critical_sub = std::cos(std::asin(1 / 1.5));     // 1.5 → 1.0 (TIR at the substrate)
  const double critical_film = std::cos(std::asin(1.2 / 1.5));  // 1.5 → 1.2 (frustrated TIR)
  cosines.push_back(critical_sub);
  cosines.push_back(critical_film);
  for (double n0 : {1.0, 1.5})
    for (auto film : films)
      for (auto sub : substrates)
        for (double d : {0.0, 10.0, 100.0, 300.0, 700.0, 1500.0, 5000.0, 20000.0})
          for (double c : cosines)
            for (double lambda : {360.0, 450.0, 550.0, 650.0, 830.0})
              cases.push_back({c == critical_sub || c == critical_film, c, n0, film, d, sub, lambda});
  return cases;
}

struct Errors {
  std::vector<double> values;
  void add(double e) { values.push_back(e); }
  double quantile(double q) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    return values[std::min(values.size() - 1, size_t(q * values.size()))];
  }
};

template <typename Rt>
double worst(const Rt& a, const PolarizedRT<LD>& ref) {
  return double(std::max({std::abs(LD(a.R_s) - ref.R_s), std::abs(LD(a.R_p) - ref.R_p),
                          std::abs(LD(a.T_s) - ref.T_s), std::abs(LD(a.T_p) - ref.T_p)}));
}

void precision() {
  const std::vector<Case> cases = grid();
  // Thickness classes: interference films (what the renderer's bubbles, oil and coatings use)
  // and thick ones, where the phase 2π n d cosθ / λ reaches ~1000 rad and its rounding dominates.
  // The critical angles are a class of their own: there R and T depend on the square root of
  // N² − n₀² sin²θ₀ ≈ 0, so the rounding of that difference (ε) shows as √ε in the result, in any
  // algorithm (the same holds for tmm, see tools/tmm_reference.py).
  Errors float_thin, float_thick, double_thin, double_thick, float_critical, double_critical,
      lanes_thin, lanes_thick, lanes_critical, matrix_ld;
  int nonfinite = 0;
  for (const Case& c : cases) {
    const std::complex<LD> film(c.film), sub(c.substrate);
    const auto ref = airy_film(LD(c.cos_theta), LD(c.eta_ambient), film, LD(c.thickness_nm), sub,
                               LD(c.wavelength_nm));
    const OpticalLayer<LD> layer{film, LD(c.thickness_nm)};
    const auto ref_matrix = multilayer(LD(c.cos_theta), LD(c.eta_ambient), &layer, 1, sub,
                                       LD(c.wavelength_nm));
    const auto d = airy_film(c.cos_theta, c.eta_ambient, c.film, c.thickness_nm, c.substrate,
                             c.wavelength_nm);
    const auto f = airy_film(float(c.cos_theta), float(c.eta_ambient),
                             std::complex<float>(c.film), float(c.thickness_nm),
                             std::complex<float>(c.substrate), float(c.wavelength_nm));
    // The four-lane path with this case in every lane.
    AiryFilmLanesInput in;
    for (int i = 0; i < kAiryLanes; ++i) {
      in.cos_theta_i[i] = c.cos_theta;
      in.eta_ambient[i] = c.eta_ambient;
      in.film_n[i] = c.film.real();
      in.film_k[i] = c.film.imag();
      in.thickness_nm[i] = c.thickness_nm;
      in.substrate_n[i] = c.substrate.real();
      in.substrate_k[i] = c.substrate.imag();
      in.wavelength_nm[i] = c.wavelength_nm;
    }
    const PolarizedRTLanes lanes = airy_film_lanes(in);
    const PolarizedRT<double> l{lanes.R_s[0], lanes.R_p[0], lanes.T_s[0], lanes.T_p[0]};
    for (double v : {double(f.R_s), double(f.R_p), double(f.T_s), double(f.T_p), d.R_s, d.R_p,
                     d.T_s, d.T_p, l.R_s, l.R_p, l.T_s, l.T_p})
      nonfinite += !std::isfinite(v);
    const bool thick = c.thickness_nm > 1500;
    (c.critical ? lanes_critical : thick ? lanes_thick : lanes_thin).add(worst(l, ref));
    (c.critical ? float_critical : thick ? float_thick : float_thin).add(worst(f, ref));
    (c.critical ? double_critical : thick ? double_thick : double_thin).add(worst(d, ref));
    matrix_ld.add(worst(ref_matrix, ref));
  }
  std::printf("precision: max over R_s, R_p, T_s, T_p of |value - long double|, %zu cases "
              "(2 ambients x 6 films x 3 substrates x 8 thicknesses x 22 angles x 5 wavelengths)\n",
              cases.size());
  std::printf("%-34s %8s %12s %12s %12s %12s\n", "", "cases", "median", "p99", "p99.9", "max");
  auto row = [](const char* name, Errors& e) {
    std::printf("%-34s %8zu %12.3g %12.3g %12.3g %12.3g\n", name, e.values.size(), e.quantile(0.5),
                e.quantile(0.99), e.quantile(0.999), e.quantile(1.0));
  };
  row("float,  d <= 1500 nm", float_thin);
  row("float,  d = 5 and 20 um", float_thick);
  row("float,  at the critical angles", float_critical);
  row("double, d <= 1500 nm", double_thin);
  row("double, d = 5 and 20 um", double_thick);
  row("double, at the critical angles", double_critical);
  row("airy_film_lanes, d <= 1500 nm", lanes_thin);
  row("airy_film_lanes, d = 5 and 20 um", lanes_thick);
  row("airy_film_lanes, at the critical angles", lanes_critical);
  row("long double matrix vs long double Airy", matrix_ld);
  std::printf("non-finite results: %d\n\n", nonfinite);
}

// The stacks of the multilayer BSDF: 5 and 14 layers (a TiO2/SiO2 Bragg mirror, one layer of
// it replaced by a variable one), lossless or with absorbing layers, over glass, air (thin-walled)
// and gold, at every angle of grid() and 5 wavelengths. Error of float, double and the four-lane
// evaluation against long double; the lanes get this stack in lane 0 and other angles and
// wavelengths in the others.
void stack_precision() {
  std::vector<double> cosines;
  for (int deg = 0; deg <= 90; deg += 5) cosines.push_back(std::sin((90 - deg) * kPi / 180));
  cosines.push_back(std::cos(89.9 * kPi / 180));
  // The SiO2 layers' critical angle from the ambient n0 = 2.35.
  cosines.push_back(std::cos(std::asin(1.46 / 2.35)));
  std::printf("precision of stacks: max over R_s, R_p, T_s, T_p of |value - long double "
              "multilayer|, 3 variable layers x 2 losses x 3 substrates x %zu angles x 5 "
              "wavelengths x 2 ambients\n", cosines.size());
  std::printf("%-34s %8s %12s %12s %12s %12s\n", "", "cases", "median", "p99", "p99.9", "max");
  const std::vector<std::complex<double>> variable = {{1.2, 0}, {1.0, 0}, {2.0, 0}};
  const std::vector<std::complex<double>> substrates = {{1.5, 0}, {1.0, 0}, {0.27, 2.9}};
  for (int count : {5, 14}) {
    Errors e_float, e_double, e_lanes;
    for (double n0 : {1.0, 2.35})
      for (auto var : variable)
        for (bool absorbing : {false, true})
          for (auto sub : substrates)
            for (double c : cosines)
              for (double lambda : {360.0, 450.0, 550.0, 650.0, 830.0}) {
                std::vector<OpticalLayer<double>> d(count);
                for (int j = 0; j < count; ++j)
                  d[j] = j % 2 ? OpticalLayer<double>{{1.46, 0}, 94}
                               : OpticalLayer<double>{{2.35, absorbing ? 0.02 : 0.0}, 58};
                d[count / 2] = {var, 300};
                std::vector<OpticalLayer<LD>> ld;
                std::vector<OpticalLayer<float>> f;
                std::vector<MultilayerLanesLayer> lanes(count);
                for (int j = 0; j < count; ++j) {
                  ld.push_back({std::complex<LD>(d[j].ior), LD(d[j].thickness_nm)});
                  f.push_back({std::complex<float>(d[j].ior), float(d[j].thickness_nm)});
                  for (int i = 0; i < kAiryLanes; ++i) {
                    lanes[j].n[i] = d[j].ior.real();
                    lanes[j].k[i] = d[j].ior.imag();
                    lanes[j].thickness_nm[i] = d[j].thickness_nm;
                  }
                }
                const auto ref = multilayer(LD(c), LD(n0), ld.data(), count,
                                            std::complex<LD>(sub), LD(lambda));
                e_double.add(worst(multilayer(c, n0, d.data(), count, sub, lambda), ref));
                e_float.add(worst(multilayer(float(c), float(n0), f.data(), count,
                                             std::complex<float>(sub), float(lambda)), ref));
                MultilayerLanesInput in;
                for (int i = 0; i < kAiryLanes; ++i) {
                  in.cos_theta_i[i] = i == 0 ? c : 0.2 * i;
                  in.eta_ambient[i] = n0;
                  in.substrate_n[i] = sub.real();
                  in.substrate_k[i] = sub.imag();
                  in.wavelength_nm[i] = lambda + 50 * i;
                }
                const PolarizedRTLanes l = multilayer_lanes(in, lanes.data(), count);
                const PolarizedRT<double> lane0{l.R_s[0], l.R_p[0], l.T_s[0], l.T_p[0]};
                e_lanes.add(worst(lane0, ref));
              }
    auto row = [&](const char* what, Errors& e) {
      const std::string name = std::string(what) + ", " + std::to_string(count) + " layers";
      std::printf("%-34s %8zu %12.3g %12.3g %12.3g %12.3g\n", name.c_str(), e.values.size(),
                  e.quantile(0.5), e.quantile(0.99), e.quantile(0.999), e.quantile(1.0));
    };
    row("multilayer float", e_float);
    row("multilayer double", e_double);
    row("multilayer_lanes", e_lanes);
  }
  std::printf("\n");
}

using spectra::bench::thread_ns;

// ns of thread CPU time per call: the fastest of 9 passes over `n` inputs in each of 3 rounds
// (the rows are timed in turn, round after round, so that a disturbance hits all rows alike), and
// the median pass.
struct Timing {
  std::string name;
  double min_ns = 1e30;
  std::vector<double> passes;
};
std::vector<Timing> timings;
int round_index = 0;

template <typename Fn>
void time_it(const char* name, int n, Fn&& fn) {
  Timing* t = nullptr;
  for (auto& existing : timings)
    if (existing.name == name) t = &existing;
  if (!t) {
    timings.push_back({name});
    t = &timings.back();
  }
  volatile float sink = 0;
  for (int r = 0; r < 9; ++r) {
    const double t0 = thread_ns();
    float acc = 0;
    for (int i = 0; i < n; ++i) acc += fn(i);
    const double t1 = thread_ns();
    sink = sink + acc;
    t->passes.push_back((t1 - t0) / n);
    t->min_ns = std::min(t->min_ns, (t1 - t0) / n);
  }
}

void cost_round(int n, const std::vector<float>& cosines, const std::vector<float>& thickness,
                const std::vector<float>& lambda, const std::vector<float>& film_n);

void cost() {
  // Random ordinary inputs: soap and oil films, 0–1500 nm, any angle, the visible range.
  constexpr int n = 200000;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<float> cosines(n), thickness(n), lambda(n), film_n(n);
  for (int i = 0; i < n; ++i) {
    cosines[i] = u(rng);
    thickness[i] = 1500 * u(rng);
    lambda[i] = 360 + 470 * u(rng);
    film_n[i] = 1.3f + 0.2f * u(rng);
  }
  std::printf("cost: ns of thread CPU time per call (one wavelength, s and p), %d random inputs, "
              "fastest of 3 rounds x 9 passes, and the median pass\n", n);
  for (round_index = 0; round_index < 3; ++round_index) cost_round(n, cosines, thickness, lambda, film_n);
  std::printf("%-62s %8s %8s %9s\n", "", "min", "median", "vs diel.");
  const double base = timings.front().min_ns;
  for (auto& t : timings) {
    std::sort(t.passes.begin(), t.passes.end());
    std::printf("%-62s %8.1f %8.1f %8.1fx\n", t.name.c_str(), t.min_ns, t.passes[t.passes.size() / 2],
                t.min_ns / base);
  }
}

// One call of airy_film_lanes, as the renderer makes it: four hero wavelengths 117.5 nm apart
// from `wavelength_nm`, a film over glass (n = 1.5) in air whose index n + ik grows by
// film_n_step a wavelength (a dispersive film when > 0). Filling the input is part of the cost.
// Returns R_s of lanes 0 and 2 plus R_p of lanes 1 and 3, for the sink.
float lanes_R(double cos_theta_i, double film_n, double film_n_step, double film_k,
              double thickness_nm, double wavelength_nm) {
  AiryFilmLanesInput in;
  for (int w = 0; w < 4; ++w) {
    in.cos_theta_i[w] = cos_theta_i;
    in.eta_ambient[w] = 1.0;
    in.film_n[w] = film_n + film_n_step * w;
    in.film_k[w] = film_k;
    in.thickness_nm[w] = thickness_nm;
    in.substrate_n[w] = 1.5;
    in.substrate_k[w] = 0.0;
    in.wavelength_nm[w] = wavelength_nm + 117.5 * w;
  }
  const PolarizedRTLanes f = airy_film_lanes(in);
  return float(f.R_s[0] + f.R_p[1] + f.R_s[2] + f.R_p[3]);
}

void cost_round(int n, const std::vector<float>& cosines, const std::vector<float>& thickness,
                const std::vector<float>& lambda, const std::vector<float>& film_n) {
  time_it("fresnel_dielectric float (plain dielectric)", n,
          [&](int i) { return fresnel_dielectric(cosines[i], film_n[i]).R; });
  time_it("fresnel_conductor float", n,
          [&](int i) { return fresnel_conductor(cosines[i], 0.27f, 2.9f).R; });
  time_it("fresnel_interface float (complex, with T)", n, [&](int i) {
    return fresnel_interface(cosines[i], 1.0f, {film_n[i], 0.0f}).R();
  });
  time_it("airy_film float, glass substrate", n, [&](int i) {
    return airy_film(cosines[i], 1.0f, {film_n[i], 0.0f}, thickness[i], {1.5f, 0.0f}, lambda[i]).R();
  });
  time_it("airy_film float, gold substrate", n, [&](int i) {
    return airy_film(cosines[i], 1.0f, {film_n[i], 0.0f}, thickness[i], {0.27f, 2.9f}, lambda[i])
        .R();
  });
  time_it("airy_film float, absorbing film", n, [&](int i) {
    return airy_film(cosines[i], 1.0f, {film_n[i], 0.05f}, thickness[i], {1.5f, 0.0f}, lambda[i])
        .R();
  });
  time_it("airy_film_thin_walled float", n, [&](int i) {
    return airy_film_thin_walled(cosines[i], 1.0f, {film_n[i], 0.0f}, thickness[i], lambda[i]).R();
  });
  // What a BSDF pays per path vertex for a non-dispersive film: prepare once, 4 hero wavelengths.
  time_it("AiryFilm float: prepare + 4 wavelengths", n, [&](int i) {
    const AiryFilm<float> film(cosines[i], 1.0f, {film_n[i], 0.0f}, {1.5f, 0.0f});
    float sum = 0;
    for (int w = 0; w < 4; ++w) sum += film(thickness[i], lambda[i] + 117.5f * w).R();
    return sum;
  });
  time_it("AiryFilm double: prepare + 4 wavelengths", n, [&](int i) {
    const AiryFilm<double> film(cosines[i], 1.0, {film_n[i], 0.0}, {1.5, 0.0});
    double sum = 0;
    for (int w = 0; w < 4; ++w) sum += film(thickness[i], lambda[i] + 117.5 * w).R();
    return float(sum);
  });
  // The renderer's path since the SIMD work: all four hero wavelengths (here each with its own
  // film index, as for a dispersive film) in one call.
  time_it("airy_film_lanes: 4 wavelengths (any film)", n, [&](int i) {
    return lanes_R(cosines[i], film_n[i], 0.01, 0.0, thickness[i], lambda[i]);
  });
  time_it("airy_film_lanes: 4 wavelengths, absorbing film", n, [&](int i) {
    return lanes_R(cosines[i], film_n[i], 0.0, 0.05, thickness[i], lambda[i]);
  });
  time_it("4 x airy_film float (dispersive film)", n, [&](int i) {
    float sum = 0;
    for (int w = 0; w < 4; ++w)
      sum += airy_film(cosines[i], 1.0f, {film_n[i] + 0.01f * w, 0.0f}, thickness[i], {1.5f, 0.0f},
                       lambda[i] + 117.5f * w)
                 .R();
    return sum;
  });
  time_it("airy_film double", n, [&](int i) {
    return float(airy_film(double(cosines[i]), 1.0, {double(film_n[i]), 0.0}, double(thickness[i]),
                           {1.5, 0.0}, double(lambda[i]))
                     .R());
  });
  time_it("multilayer float, 1 layer", n, [&](int i) {
    const OpticalLayer<float> layer{{film_n[i], 0.0f}, thickness[i]};
    return multilayer(cosines[i], 1.0f, &layer, 1, {1.5f, 0.0f}, lambda[i]).R();
  });
  time_it("multilayer float, 5 layers", n, [&](int i) {
    const OpticalLayer<float> layers[5] = {{{film_n[i], 0.0f}, thickness[i]},
                                        {{2.4f, 0.0f}, 57.0f},
                                        {{1.46f, 0.0f}, 94.0f},
                                        {{2.4f, 0.0f}, 57.0f},
                                        {{1.46f, 0.0f}, 94.0f}};
    return multilayer(cosines[i], 1.0f, layers, 5, {1.5f, 0.0f}, lambda[i]).R();
  });
  time_it("TransferMatrixStack double, 5 layers: prepare + 4 wavelengths", n, [&](int i) {
    const OpticalLayer<double> layers[5] = {{{double(film_n[i]), 0.0}, double(thickness[i])},
                                         {{2.4, 0.0}, 57.0},
                                         {{1.46, 0.0}, 94.0},
                                         {{2.4, 0.0}, 57.0},
                                         {{1.46, 0.0}, 94.0}};
    const TransferMatrixStack<double> stack(double(cosines[i]), 1.0, layers, 5, {1.5, 0.0});
    double sum = 0;
    for (int w = 0; w < 4; ++w) sum += stack(double(lambda[i]) + 117.5 * w).R();
    return float(sum);
  });
  time_it("multilayer double, 5 layers", n, [&](int i) {
    const OpticalLayer<double> layers[5] = {{{double(film_n[i]), 0.0}, double(thickness[i])},
                                         {{2.4, 0.0}, 57.0},
                                         {{1.46, 0.0}, 94.0},
                                         {{2.4, 0.0}, 57.0},
                                         {{1.46, 0.0}, 94.0}};
    return float(multilayer(double(cosines[i]), 1.0, layers, 5, {1.5, 0.0}, double(lambda[i])).R());
  });
  // The multilayer BSDF's stacks: four hero wavelengths 117.5 nm apart, each a 5- or 14-layer
  // stack (the Bragg mirror of thinfilm_bench, its first layer variable) over glass, before (four
  // float calls, as the BSDF made them) and with multilayer_lanes (filling the lane input
  // included, as the BSDF does for a dispersive stack).
  const auto bragg_float = [&](int i, int count, float k) {
    OpticalLayer<float> layers[14];
    for (int j = 0; j < count; ++j)
      layers[j] = j % 2 ? OpticalLayer<float>{{1.46f, 0.0f}, 94.0f}
                        : OpticalLayer<float>{{2.35f, k}, 58.0f};
    layers[0] = {{film_n[i], k}, thickness[i]};
    float sum = 0;
    for (int w = 0; w < 4; ++w)
      sum += multilayer(cosines[i], 1.0f, layers, count, {1.5f, 0.0f}, lambda[i] + 117.5f * w).R();
    return sum;
  };
  const auto bragg_lanes = [&](int i, int count, double k) {
    MultilayerLanesLayer layers[14];
    for (int j = 0; j < count; ++j)
      for (int w = 0; w < 4; ++w) {
        layers[j].n[w] = j == 0 ? film_n[i] + 0.01 * w : j % 2 ? 1.46 : 2.35;
        layers[j].k[w] = j % 2 ? 0.0 : k;
        layers[j].thickness_nm[w] = j == 0 ? thickness[i] : j % 2 ? 94.0 : 58.0;
      }
    MultilayerLanesInput in;
    for (int w = 0; w < 4; ++w) {
      in.cos_theta_i[w] = cosines[i];
      in.eta_ambient[w] = 1.0;
      in.substrate_n[w] = 1.5;
      in.substrate_k[w] = 0.0;
      in.wavelength_nm[w] = lambda[i] + 117.5 * w;
    }
    const PolarizedRTLanes f = multilayer_lanes(in, layers, count);
    return float(f.R_s[0] + f.R_p[1] + f.R_s[2] + f.R_p[3]);
  };
  // The float rows over an eighth of the inputs: at ~9 µs a call they would otherwise take most
  // of the bench's time.
  const int n_slow = n / 8;
  time_it("4 x multilayer float, 5 layers", n_slow,
          [&](int i) { return bragg_float(i, 5, 0.0f); });
  time_it("multilayer_lanes: 4 wavelengths, 5 layers", n,
          [&](int i) { return bragg_lanes(i, 5, 0.0); });
  time_it("4 x multilayer float, 14 layers", n_slow,
          [&](int i) { return bragg_float(i, 14, 0.0f); });
  time_it("multilayer_lanes: 4 wavelengths, 14 layers", n,
          [&](int i) { return bragg_lanes(i, 14, 0.0); });
  time_it("4 x multilayer float, 14 layers, absorbing (k=0.02)", n_slow,
          [&](int i) { return bragg_float(i, 14, 0.02f); });
  time_it("multilayer_lanes: 4 wavelengths, 14 layers, absorbing", n,
          [&](int i) { return bragg_lanes(i, 14, 0.02); });
}

}  // namespace

int main() {
  precision();
  stack_precision();
  cost();
  return 0;
}
