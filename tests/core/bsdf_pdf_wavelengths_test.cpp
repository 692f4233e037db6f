// Bsdf::pdf with the path's wavelengths: for every BSDF whose sampling depends on them (a
// dispersive roughdielectric refracts about the hero wavelength's index; under a coating the
// lobe choice is reflect_probability of the wavelengths carried, fresnel_term.h), a sample's pdf
// must equal pdf() of the same direction at the same wavelengths, or the direct integrator's MIS
// weights of a light sample and a BSDF sample do not sum to 1 (Veach 1997 §9.2). Checked over
// many wi, u and wavelength sets, with the wavelengths the sample saw (after it terminated the
// secondary ones) and with a fresh copy of them (pdf must terminate as sample does); and at the
// render level: `direct` against `path` at max_depth 2 on a dispersive rough glass sphere and a
// coated rough sphere under an area light.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bsdf_test_helpers.h"
#include "film_bsdf_helpers.h"
#include "render_helpers.h"
#include "spectra/bsdfs/roughconductor.h"
#include "spectra/bsdfs/roughdielectric.h"
#include "spectra/bsdfs/thinfilm.h"
#include "spectra/bsdfs/twosided.h"
#include "spectra/render/render.h"

namespace spectra {
namespace {

const SurfaceInteraction kSi{};
using test::direction_at;

using test::bsdf_from;

const std::string kGgx03 = R"(<string name="distribution" value="ggx"/><float name="alpha" value="0.3"/>)";
const std::string kSf11Glass =
    R"(<bsdf type="roughdielectric"><string name="int_ior" value="glass:sf11"/>)" + kGgx03 + "</bsdf>";
const std::string kPlainGlass = R"(<bsdf type="roughdielectric"><float name="int_ior" value="1.5"/>)" + kGgx03 + "</bsdf>";
const std::string kGold = R"(<bsdf type="roughconductor"><string name="material" value="Au"/>)" + kGgx03 + "</bsdf>";
std::string film_over(const std::string& base) {
  return R"(<bsdf type="thinfilm"><float name="thickness" value="380"/><float name="film_ior" value="1.38"/>)" +
         base + "</bsdf>";
}

struct Mismatch {
  int checked = 0, mismatched = 0;
  double max_rel = 0;
};

// Samples at `n` random (wi, u, wavelengths) and compares each sample's pdf with pdf() there.
Mismatch compare(const Bsdf& b, bool inside, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  Mismatch m;
  for (int j = 0; j < n; ++j) {
    const Vec3 wi = direction_at(85.0 * U(rng), 360.0 * U(rng), inside);
    const float u_lambda = U(rng);
    SampledWavelengths w = SampledWavelengths::sample(u_lambda);
    const SampledWavelengths fresh = w;
    const auto s = b.sample(kSi, wi, U(rng), Vec2(U(rng), U(rng)), w);
    if (!s) continue;
    EXPECT_TRUE(std::isfinite(s->pdf) && s->pdf > 0);
    for (const SampledWavelengths& wp : {w, fresh}) {
      const float p = b.pdf(kSi, wi, s->wo, wp);
      const double rel = std::fabs(double(p) - s->pdf) / s->pdf;
      m.max_rel = std::max(m.max_rel, rel);
      m.mismatched += !(rel <= 1e-4);
    }
    ++m.checked;
  }
  return m;
}

TEST(BsdfPdfWavelengths, SamplePdfEqualsPdfAtTheSampleWavelengths) {
  struct Case {
    std::string name, xml;
    bool inside, twosided = false;  // twosided: the same BSDF on both faces, seen from the back
  };
  const Case cases[] = {
      {"dispersive roughdielectric sf11", kSf11Glass, false},
      {"dispersive roughdielectric sf11 (inside)", kSf11Glass, true},
      {"film over roughdielectric 1.5", film_over(kPlainGlass), false},
      {"film over roughdielectric 1.5 (inside)", film_over(kPlainGlass), true},
      {"film over dispersive roughdielectric sf11", film_over(kSf11Glass), false},
      {"film over roughconductor Au", film_over(kGold), false},
      {"twosided film over roughconductor Au (back)", film_over(kGold), true, true},
  };
  unsigned seed = 11;
  for (const Case& c : cases) {
    std::shared_ptr<const Bsdf> b = bsdf_from(c.xml);
    if (c.twosided) b = make_twosided_bsdf(b, b);
    const Mismatch m = compare(*b, c.inside, 4000, seed++);
    std::printf("%s: %d samples, %d pdf() mismatches > 1e-4 (of %d), max relative error %.3g\n", c.name.c_str(),
                m.checked, m.mismatched, 2 * m.checked, m.max_rel);
    EXPECT_GT(m.checked, 2000) << c.name;
    EXPECT_EQ(m.mismatched, 0) << c.name << ": max relative error " << m.max_rel;
  }
}

// ---------------------------------------------------------------------------------- render level

// A 2 × 2 rough square facing the camera with `bsdf_xml`, lit by a sphere light in front (its
// glossy reflection) and one hidden behind it (its glossy transmission). `direct` and `path` at
// max_depth 2 estimate the same emission plus one bounce; direct combines a light sample and a
// BSDF sample with MIS, path takes both pdfs of a vertex from eval_and_sample.
std::string lit_square(const std::string& integrator, const std::string& bsdf_xml) {
  return R"(<scene version="3.0.0">)" + integrator + test::sensor_16px("40", "0, 0, 3", "0, 0, 0") +
         R"(<shape type="rectangle">)" + bsdf_xml + R"(</shape>
    <shape type="sphere"><point name="center" x="0.8" y="0.6" z="2.4"/><float name="radius" value="0.4"/>
      <emitter type="area"><spectrum name="radiance" value="4"/></emitter></shape>
    <shape type="sphere"><point name="center" x="-0.2" y="0.1" z="-1.2"/><float name="radius" value="0.5"/>
      <emitter type="area"><spectrum name="radiance" value="4"/></emitter></shape>
  </scene>)";
}

// The image mean of one render per seed.
std::vector<Vec3> means_per_seed(const std::string& xml, int seeds) {
  std::vector<Vec3> out;
  for (int k = 0; k < seeds; ++k) {
    RenderSettings settings;
    settings.seed = 1000 + k;
    const RenderResult r = test::render_xml(xml, settings);
    EXPECT_EQ(r.stats.invalid_samples, 0);
    out.emplace_back(test::mean_channel(r.image, 0), test::mean_channel(r.image, 1), test::mean_channel(r.image, 2));
  }
  return out;
}

// Both integrators render each seed: a paired comparison, whose difference has a far smaller
// noise than either image when they draw the same random numbers (they do today: one light
// sample and one BSDF sample per vertex). The per-seed differences give the mean difference and
// its standard error whatever the correlation; a mismatch between pdf() and the pdf of a sample
// shows as a difference of the MIS-weighted light and BSDF estimates.
TEST(BsdfPdfWavelengths, DirectMatchesPathAtDepthTwo) {
  const std::string direct = R"(<integrator type="direct"/>)";
  const std::string path = R"(<integrator type="path"><integer name="max_depth" value="2"/></integrator>)";
  const std::pair<const char*, std::string> cases[] = {
      {"dispersive roughdielectric sf11", kSf11Glass},
      {"film over roughdielectric 1.5", film_over(kPlainGlass)},
      {"film over dispersive roughdielectric sf11", film_over(kSf11Glass)},
  };
  constexpr int kSeeds = 12;
  for (const auto& [name, xml] : cases) {
    const std::vector<Vec3> d = means_per_seed(lit_square(direct, xml), kSeeds),
                            p = means_per_seed(lit_square(path, xml), kSeeds);
    for (int c = 0; c < 3; ++c) {
      double sum_d = 0, sum_p = 0, sum_diff = 0, sum_diff2 = 0;
      for (int k = 0; k < kSeeds; ++k) {
        const double diff = double(d[k][c]) - p[k][c];
        sum_d += d[k][c], sum_p += p[k][c], sum_diff += diff, sum_diff2 += diff * diff;
      }
      const double mean_diff = sum_diff / kSeeds,
                   var = std::max(0.0, (sum_diff2 / kSeeds - mean_diff * mean_diff) * kSeeds / (kSeeds - 1)),
                   se = std::sqrt(var / kSeeds);
      std::printf("%s channel %d: direct %.6f, path(max_depth 2) %.6f, difference %.3g +- %.3g (relative %.3g)\n", name,
                  c, sum_d / kSeeds, sum_p / kSeeds, mean_diff, se, mean_diff / (sum_p / kSeeds));
      EXPECT_GT(sum_d, 0.0) << name;
      // 4 standard errors, and at least float round-off of the means.
      EXPECT_LE(std::fabs(mean_diff), 4.0 * se + 1e-5 * sum_p / kSeeds) << name << " channel " << c;
    }
  }
}

}  // namespace
}  // namespace spectra
