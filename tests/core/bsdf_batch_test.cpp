// Bsdf's batch calls (sample_for_each, sample_delta_lobes_for_each, eval_pdf_for_each, and the same through
// prepare_for_each's BsdfPoints), which a one-pass sweep makes for all its points' BSDFs at a vertex, against each point's own call:
// they must agree bit for bit (the batch shares the thickness-independent optics of films that
// differ only in thickness, airy_film_lanes_thicknesses, which runs the same two steps as
// airy_film_lanes). Over thin-walled films (plain, absorbing, dispersive film_ior and ext_ior,
// textured thickness with `bubble_thickness` at many hit points), films over smooth and rough
// dielectrics and conductors, a multilayer, mixed classes and indices (which must fall back to
// each point's own call), at angles from normal to grazing, from both sides, at several
// wavelength sets. A control swaps two points' order and must see a difference, so the
// comparison can tell thicknesses apart.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "bsdf_test_helpers.h"
#include "film_bsdf_helpers.h"
#include "optics/airy_film_lanes.h"
#include "spectra/bsdfs/bsdf.h"

namespace spectra {
namespace {

using test::bsdf_from;
using test::direction_at;

// Exact for the thicknesses used (multiples of 1 nm).
std::string num(double v) { return std::to_string(v); }

// ------------------------------------------------------------------------- bitwise comparison

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}
bool same_bits(const SampledWavelengths& a, const SampledWavelengths& b) {
  for (int i = 0; i < kNumWavelengths; ++i)
    if (!same_bits(a.lambda_nm(i), b.lambda_nm(i)) || !same_bits(a.pdf(i), b.pdf(i))) return false;
  return true;
}
bool same_bits(const SampledSpectrum& a, const SampledSpectrum& b) {
  for (int i = 0; i < kNumWavelengths; ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}
bool same_bits(const std::optional<BsdfSample>& a, const std::optional<BsdfSample>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return same_bits(a->wo.x, b->wo.x) && same_bits(a->wo.y, b->wo.y) && same_bits(a->wo.z, b->wo.z) &&
         same_bits(a->weight, b->weight) && same_bits(a->pdf, b->pdf) && a->lobe == b->lobe &&
         same_bits(a->eta, b->eta);
}
bool same_bits(const DeltaLobes& a, const DeltaLobes& b) {
  return same_bits(a.reflection, b.reflection) && same_bits(a.transmission, b.transmission) &&
         same_bits(a.reflection_w, b.reflection_w) && same_bits(a.transmission_w, b.transmission_w);
}

// ------------------------------------------------------------------------------ the test grid

struct Points {
  std::vector<std::unique_ptr<Bsdf>> owned;
  std::vector<const Bsdf*> ptrs;
  int size() const { return int(ptrs.size()); }
};
Points points_from(const std::vector<std::string>& xml) {
  Points p;
  for (const std::string& x : xml) {
    p.owned.push_back(bsdf_from(x));
    p.ptrs.push_back(p.owned.back().get());
  }
  return p;
}

// Incidence angles in degrees: normal, oblique, the critical angles of the indices used (glass
// 41.8°, water 48.8°), grazing, and exactly 90°.
const double kAngles[] = {0.0, 1.0, 12.0, 30.0, 41.8, 45.0, 48.75, 60.0, 75.0, 85.0, 89.0, 89.9, 90.0};

std::vector<SampledWavelengths> wavelength_sets() {
  std::vector<SampledWavelengths> sets;
  for (float u : {0.0f, 0.137f, 0.5f, 0.911f}) sets.push_back(SampledWavelengths::sample(u));
  sets.push_back(SampledWavelengths::sample(0.3f, WavelengthSampling::Uniform));
  SampledWavelengths terminated = SampledWavelengths::sample(0.62f);
  terminated.terminate_secondary();
  sets.push_back(terminated);
  return sets;
}

// Hit points on the unit sphere, many for a textured thickness, else one.
std::vector<SurfaceInteraction> hits(bool textured) {
  std::vector<SurfaceInteraction> out;
  if (!textured) return {SurfaceInteraction{}};
  for (double theta : {0.0, 35.0, 90.0, 130.0, 180.0})
    for (double phi : {0.0, 100.0, 250.0}) {
      SurfaceInteraction si{};
      si.p = direction_at(theta, phi);
      out.push_back(si);
    }
  return out;
}

struct Counts {
  long calls = 0, mismatches = 0;
};

// Every batch call against the points' own calls over the whole grid: the lead's *_for_each
// calls, or with `prepared` the same calls through Bsdf::prepare_for_each's BsdfPoints.
Counts compare_over_grid(const Points& p, bool eval_pdf, bool textured, bool prepared) {
  Counts c;
  const int n = p.size();
  const Bsdf& lead = *p.ptrs[0];
  const std::unique_ptr<BsdfPoints> points = lead.prepare_for_each(p.ptrs.data(), n);
  const size_t count = static_cast<size_t>(n);
  std::vector<std::optional<BsdfSample>> batch(count);
  std::vector<SampledWavelengths> batch_w(count);
  std::vector<DeltaLobes> lobes(count);
  std::vector<SampledSpectrum> f(count);
  std::vector<float> pdf(count);
  const Vec2 u2s[] = {{0.5f, 0.5f}, {0.13f, 0.77f}, {0.91f, 0.04f}};
  for (const SurfaceInteraction& si : hits(textured))
    for (const SampledWavelengths& w : wavelength_sets())
      for (double theta : kAngles)
        for (bool below : {false, true})
          for (double phi : {30.0, 200.0}) {
            const Vec3 wi = direction_at(theta, phi, below);
            for (const Vec2 u2 : u2s) {
              for (float u1 : {0.0f, 0.2f, 0.55f, 0.8f, DeltaLobes::kTransmissionU}) {
                if (prepared) points->sample(si, wi, u1, u2, w, batch.data(), batch_w.data());
                else lead.sample_for_each(p.ptrs.data(), n, si, wi, u1, u2, w, batch.data(), batch_w.data());
                for (int k = 0; k < n; ++k) {
                  SampledWavelengths wk = w;
                  const auto own = p.ptrs[size_t(k)]->sample(si, wi, u1, u2, wk);
                  ++c.calls;
                  if (!same_bits(own, batch[size_t(k)]) || !same_bits(wk, batch_w[size_t(k)])) ++c.mismatches;
                }
              }
              if (prepared) points->sample_delta_lobes(si, wi, u2, w, lobes.data());
              else lead.sample_delta_lobes_for_each(p.ptrs.data(), n, si, wi, u2, w, lobes.data());
              for (int k = 0; k < n; ++k) {
                ++c.calls;
                if (!same_bits(p.ptrs[size_t(k)]->sample_delta_lobes(si, wi, u2, w), lobes[size_t(k)])) ++c.mismatches;
              }
              if (!eval_pdf) continue;
              for (double theta_o : {5.0, 40.0, 70.0, 88.0})
                for (bool below_o : {false, true}) {
                  const Vec3 wo = direction_at(theta_o, phi + 150.0, below_o);
                  SampledWavelengths wb = w, wo_own = w;
                  if (prepared) points->eval_pdf(si, wi, wo, wb, f.data(), pdf.data());
                  else lead.eval_pdf_for_each(p.ptrs.data(), n, si, wi, wo, wb, f.data(), pdf.data());
                  for (int k = 0; k < n; ++k) {
                    const SampledSpectrum own_f = p.ptrs[size_t(k)]->eval(si, wi, wo, wo_own);
                    const float own_pdf = p.ptrs[size_t(k)]->pdf(si, wi, wo, wo_own);
                    ++c.calls;
                    if (!same_bits(own_f, f[size_t(k)]) || !same_bits(own_pdf, pdf[size_t(k)])) ++c.mismatches;
                  }
                  if (!same_bits(wb, wo_own)) ++c.mismatches;
                }
            }
          }
  return c;
}

void expect_exact(const std::vector<std::string>& xml, bool eval_pdf = false, bool textured = false) {
  const Points p = points_from(xml);
  for (bool prepared : {false, true}) {
    const Counts c = compare_over_grid(p, eval_pdf, textured, prepared);
    EXPECT_GT(c.calls, 0);
    EXPECT_EQ(c.mismatches, 0) << "of " << c.calls << (prepared ? " prepared" : " batch") << " calls, first point "
                               << p.ptrs[0]->to_string();
  }
}

// ------------------------------------------------------------------------------------ points

// A film_ior starting with a digit is a number, else a name.
std::string thin_walled(double d, const std::string& extra = "", const std::string& film_ior = "water") {
  const char* kind = std::isdigit(static_cast<unsigned char>(film_ior[0])) ? "float" : "string";
  return R"(<bsdf type="thinfilm"><boolean name="thin_walled" value="true"/><float name="thickness" value=")" +
         num(d) + R"("/><)" + kind + R"( name="film_ior" value=")" + film_ior + R"("/>)" + extra + "</bsdf>";
}
std::vector<std::string> thickness_sweep(const std::function<std::string(double)>& point, double start = 0,
                                         double stop = 1550, double step = 50) {
  std::vector<std::string> xml;
  for (double d = start; d <= stop; d += step) xml.push_back(point(d));
  return xml;
}
std::string film_over(double d, const std::string& base, const std::string& extra = "") {
  return R"(<bsdf type="thinfilm"><float name="thickness" value=")" + num(d) +
         R"("/><float name="film_ior" value="1.38"/>)" + extra + base + "</bsdf>";
}
const char* kGlass = R"(<bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>)";
const char* kFlint = R"(<bsdf type="dielectric"><string name="int_ior" value="glass:sf11"/></bsdf>)";
const char* kGold = R"(<bsdf type="conductor"><string name="material" value="Au"/></bsdf>)";
const char* kMirror = R"(<bsdf type="conductor"><string name="material" value="none"/></bsdf>)";
const char* kRoughGlass =
    R"(<bsdf type="roughdielectric"><float name="int_ior" value="1.5"/><string name="distribution" value="ggx"/><float name="alpha" value="0.3"/></bsdf>)";
const char* kRoughGold =
    R"(<bsdf type="roughconductor"><string name="material" value="Au"/><string name="distribution" value="ggx"/><float name="alpha" value="0.2"/></bsdf>)";

// The bench's sweep: a soap film of water over 32 thicknesses, 0 to 1550 nm.
TEST(BsdfBatch, ThinWalledThicknessSweepIsExact) {
  expect_exact(thickness_sweep([](double d) { return thin_walled(d); }));
}

// An absorbing film (complex admittances: the lanes' general path).
TEST(BsdfBatch, AbsorbingThinWalledFilmIsExact) {
  expect_exact(thickness_sweep([](double d) { return thin_walled(d, R"(<float name="film_k" value="0.05"/>)"); }, 0,
                               1500, 100));
}

// Dispersive film and ambient indices (per-wavelength lanes), and thick films up to 20 µm.
TEST(BsdfBatch, DispersiveThinWalledFilmIsExact) {
  expect_exact(thickness_sweep([](double d) { return thin_walled(d, "", "glass:bk7"); }, 0, 1500, 100));
  expect_exact(thickness_sweep(
      [](double d) { return thin_walled(d, R"(<string name="ext_ior" value="glass:water"/>)", "glass:sf11"); }, 0,
      20000, 2500));
}

// The thickness from `bubble_thickness` at each hit (hits() covers the cap, the equator and the
// bottom), the sweep over its top thickness.
TEST(BsdfBatch, TexturedThicknessIsExact) {
  expect_exact(thickness_sweep(
      [](double top) {
        return R"(<bsdf type="thinfilm"><boolean name="thin_walled" value="true"/><string name="film_ior" value="water"/>
          <texture name="thickness" type="bubble_thickness"><float name="top_nm" value=")" +
               num(top) + R"("/><float name="swirl_nm" value="120"/><float name="max_nm" value="1500"/></texture></bsdf>)";
      },
      100, 900, 100),
               false, true);
}

// Points whose indices differ share nothing; a point of another class makes its own call.
TEST(BsdfBatch, MixedPointsFallBackExactly) {
  expect_exact({thin_walled(300), thin_walled(300, "", "1.45"), thin_walled(500, R"(<float name="film_k" value="0.1"/>)"),
                thin_walled(700), kGlass, thin_walled(900, "", "glass:bk7"), thin_walled(1100)});
  expect_exact({kGlass, thin_walled(200), thin_walled(400)});
}

TEST(BsdfBatch, FilmOverSmoothDielectricIsExact) {
  expect_exact(thickness_sweep([](double d) { return film_over(d, kGlass); }, 0, 1500, 100));
  expect_exact(thickness_sweep([](double d) { return film_over(d, kFlint); }, 0, 1500, 150));
}

TEST(BsdfBatch, FilmOverConductorIsExact) {
  expect_exact(thickness_sweep([](double d) { return film_over(d, kGold); }, 0, 1500, 100));
  expect_exact(thickness_sweep([](double d) { return film_over(d, kMirror); }, 0, 1500, 150));
}

TEST(BsdfBatch, FilmOverRoughBasesIsExact) {
  expect_exact(thickness_sweep([](double d) { return film_over(d, kRoughGlass); }, 0, 1500, 250), true);
  expect_exact(thickness_sweep([](double d) { return film_over(d, kRoughGold); }, 0, 1500, 250), true);
}

TEST(BsdfBatch, MultilayerIsExact) {
  expect_exact(thickness_sweep(
      [](double d) {
        return R"(<bsdf type="multilayer"><bsdf type="layer"><float name="ior" value="2.35"/><float name="thickness" value=")" +
               num(d) + R"("/></bsdf><bsdf type="layer"><float name="ior" value="1.46"/><float name="thickness" value="94"/></bsdf>)" +
               kGlass + "</bsdf>";
      },
      0, 600, 100));
}

// DeltaLobes' contract (bsdf.h): each slot is what sample() returns with the lobe number that
// picks that lobe, as Bsdf's default computes it; the films that evaluate both lobes at once
// (thin-walled, coated dielectric) must give the same bits.
TEST(BsdfBatch, DeltaLobesAreTwoSamples) {
  const Points p = points_from({thin_walled(0), thin_walled(640), thin_walled(1200, R"(<float name="film_k" value="0.05"/>)"),
                                film_over(0, kGlass), film_over(480, kGlass), film_over(950, kFlint)});
  long mismatches = 0, calls = 0;
  for (const Bsdf* b : p.ptrs)
    for (const SampledWavelengths& w : wavelength_sets())
      for (double theta : kAngles)
        for (bool below : {false, true}) {
          const SurfaceInteraction si{};
          const Vec3 wi = direction_at(theta, 75.0, below);
          const Vec2 u2(0.3f, 0.6f);
          const DeltaLobes both = b->sample_delta_lobes(si, wi, u2, w);
          DeltaLobes two;
          two.reflection_w = two.transmission_w = w;
          two.reflection = b->sample(si, wi, DeltaLobes::kReflectionU, u2, two.reflection_w);
          two.transmission = b->sample(si, wi, DeltaLobes::kTransmissionU, u2, two.transmission_w);
          ++calls;
          if (!same_bits(both, two)) ++mismatches;
        }
  EXPECT_EQ(mismatches, 0) << "of " << calls;
}

// The control: the same grid with the points' own calls taken in the other order sees the
// thickness differ, so a batch that mixed up its points could not pass.
TEST(BsdfBatch, ComparisonSeesSwappedPoints) {
  Points p = points_from({thin_walled(300), thin_walled(700)});
  const Points swapped = points_from({thin_walled(700), thin_walled(300)});
  const SurfaceInteraction si{};
  const SampledWavelengths w = SampledWavelengths::sample(0.4f);
  const Vec3 wi = direction_at(30.0);
  DeltaLobes lobes[2];
  p.ptrs[0]->sample_delta_lobes_for_each(p.ptrs.data(), 2, si, wi, Vec2(0.5f, 0.5f), w, lobes);
  EXPECT_TRUE(same_bits(lobes[0], p.ptrs[0]->sample_delta_lobes(si, wi, Vec2(0.5f, 0.5f), w)));
  EXPECT_FALSE(same_bits(lobes[0], swapped.ptrs[0]->sample_delta_lobes(si, wi, Vec2(0.5f, 0.5f), w)));
  EXPECT_FALSE(same_bits(lobes[1], swapped.ptrs[1]->sample_delta_lobes(si, wi, Vec2(0.5f, 0.5f), w)));
}

// The optics' own batch against airy_film_lanes, one thickness at a time, on random inputs over
// the hard cases (critical angles, grazing, absorbing films and substrates, thick films).
TEST(BsdfBatch, AiryFilmLanesThicknessesMatchOneAtATime) {
  using lanes::D4;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  long mismatches = 0, total = 0;
  constexpr int kThicknesses = 9;
  for (int trial = 0; trial < 20000; ++trial) {
    const auto pick = [&](std::initializer_list<double> v) { return *(v.begin() + size_t(U(rng) * v.size())); };
    const double cos_i = pick({0.0, 1.0, 1e-6, U(rng), U(rng), std::cos(41.81 * 3.14159265358979 / 180)});
    const double eta0 = pick({1.0, 1.0, 1.33, 1.5});
    D4 film_n, film_k, sub_n, sub_k, lambda;
    for (int i = 0; i < 4; ++i) {
      film_n[i] = pick({1.33, 1.0, 1.5, 2.4, 1.0 + 2 * U(rng)});
      film_k[i] = pick({0.0, 0.0, 0.0, 0.01, 2 * U(rng)});
      sub_n[i] = pick({1.0, 1.5, 0.2 + 3 * U(rng), eta0});
      sub_k[i] = pick({0.0, 0.0, 3.5, 5 * U(rng)});
      lambda[i] = 360 + 470 * U(rng);
    }
    double d[kThicknesses];
    for (double& t : d) t = pick({0.0, 20000.0, 20000 * U(rng), 1000 * U(rng), 50 * U(rng)});
    PolarizedRTLanes batch[kThicknesses];
    airy_film_lanes_thicknesses(lanes::broadcast(cos_i), lanes::broadcast(eta0), film_n, film_k, sub_n, sub_k, lambda,
                                d, kThicknesses, batch);
    for (int j = 0; j < kThicknesses; ++j) {
      const PolarizedRTLanes one = airy_film_lanes(lanes::broadcast(cos_i), lanes::broadcast(eta0), film_n, film_k,
                                                   lanes::broadcast(d[j]), sub_n, sub_k, lambda);
      ++total;
      if (!same_bits(one, batch[j])) ++mismatches;
    }
  }
  EXPECT_EQ(mismatches, 0) << "of " << total;
}

}  // namespace
}  // namespace spectra
