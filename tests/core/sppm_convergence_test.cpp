// `sppm` on caustics, against references of two kinds:
//  - consistency on a caustic seen through a pane of glass (tests/data/scenes/glass_pane_caustic.xml,
//    L S D S S E, which neither the particle tracer nor, in any reasonable time, the path tracer
//    renders): its relMSE against a long sppm render of another seed falls with the iterations,
//    with a log-log slope well below zero;
//  - agreement with the particle tracer on scenes/glass_sphere_caustic.xml (L S D E): the channel
//    means over the pixels that see the floor directly, each estimated from several seeds, agree
//    within their statistical error.
// A statistics suite, slow under the sanitizers: it runs in the Release pass (the `slow` label).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <map>
#include <string>
#include <vector>

#include "../bench/rel_mse.h"
#include "render_helpers.h"
#include "spectra/render/render_scene.h"

namespace spectra {
namespace {

const std::string kPaneScene = std::string(SPECTRA_TEST_DATA_DIR) + "/scenes/glass_pane_caustic.xml";
const std::string kSphereScene = std::string(SPECTRA_SCENES_DIR) + "/glass_sphere_caustic.xml";

RenderResult render_pane(int iterations, uint64_t seed) {
  const auto scene = build_scene(load_scene_description(
      kPaneScene, {{"width", "48"}, {"height", "36"}, {"photons", "10000"}, {"spp", std::to_string(iterations)}}));
  RenderSettings settings;
  settings.seed = seed;
  return render(*scene, settings);
}

TEST(SppmConsistency, CausticThroughAGlassPaneConvergesToTheLongRender) {
  const RenderResult reference = render_pane(256, 1);
  EXPECT_EQ(reference.stats.invalid_samples, 0);
  const int iterations[] = {2, 8, 32};
  double log_i[3], log_e[3];
  for (int k = 0; k < 3; ++k) {
    const RenderResult r = render_pane(iterations[k], 2);
    EXPECT_EQ(r.stats.invalid_samples, 0);
    const double e = rel_mse(r.image, reference.image);
    std::printf("%3d iterations: relMSE %.5f against 256 iterations of another seed\n", iterations[k], e);
    log_i[k] = std::log(double(iterations[k]));
    log_e[k] = std::log(e);
  }
  // Least-squares slope of log relMSE on log iterations. A consistent estimator's error falls;
  // an inconsistent one (a radius that stopped shrinking, a bias) flattens towards 0 as its
  // bias takes over, and the reference's own error (at 1/8 of the last point's) flattens it a
  // little too.
  const double mi = (log_i[0] + log_i[1] + log_i[2]) / 3, me = (log_e[0] + log_e[1] + log_e[2]) / 3;
  double num = 0, den = 0;
  for (int k = 0; k < 3; ++k) {
    num += (log_i[k] - mi) * (log_e[k] - me);
    den += (log_i[k] - mi) * (log_i[k] - mi);
  }
  const double slope = num / den;
  std::printf("slope of log relMSE against log iterations: %.3f\n", slope);
  EXPECT_LT(slope, -0.4);
  EXPECT_LT(std::exp(log_e[2]), std::exp(log_e[0]) / 4);
}

// The sphere scene at 80 × 60, with `integrator_xml` in place of its integrator.
std::unique_ptr<RenderScene> sphere_scene(const std::string& integrator_xml) {
  std::ifstream file(kSphereScene);
  std::stringstream text;
  text << file.rdbuf();
  std::string xml = text.str();
  const auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = xml.find(from);
    if (at == std::string::npos) throw std::runtime_error("glass_sphere_caustic.xml has no " + from);
    xml.replace(at, from.size(), to);
  };
  replace(R"(<integer name="width" value="320"/>)", R"(<integer name="width" value="80"/>)");
  replace(R"(<integer name="height" value="240"/>)", R"(<integer name="height" value="60"/>)");
  const size_t begin = xml.find("<integrator"), end = xml.find("</integrator>") + std::string("</integrator>").size();
  xml.replace(begin, end - begin, integrator_xml);
  return build_scene(parse_scene_description(xml, kSphereScene));
}

// Pixels where both integrators estimate the same image: those whose 8 × 8 samples all see the
// floor (y = 0) first, and whose neighbours do too. Through the ball the particle tracer sees
// black where sppm sees the caustic through glass, and a sliver of ball in a pixel, or a radius
// that reaches across the ball's silhouette into floor the camera cannot see, would count
// against sppm what the two estimate differently.
std::vector<size_t> floor_pixels(const RenderScene& scene) {
  const int width = scene.film.width, height = scene.film.height;
  std::vector<char> floor(size_t(width) * size_t(height), 1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) {
          const Vec2 at(float(x) + (float(i) + 0.5f) / 8, float(y) + (float(j) + 0.5f) / 8);
          const auto hit = scene.intersect(scene.camera->generate_ray(at));
          if (!hit || std::fabs(hit->p.y) > 1e-3f) floor[size_t(y) * size_t(width) + size_t(x)] = 0;
        }
  std::vector<size_t> out;
  for (int y = 1; y + 1 < height; ++y)
    for (int x = 1; x + 1 < width; ++x) {
      bool all = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) all = all && floor[size_t(y + dy) * size_t(width) + size_t(x + dx)];
      if (all) out.push_back(size_t(y) * size_t(width) + size_t(x));
    }
  return out;
}

struct ChannelMeans {
  double mean[3], standard_error[3];
};

// The floor's channel means over `seeds` renders, with the standard error of their mean.
ChannelMeans floor_means(const RenderScene& scene, const std::vector<size_t>& pixels, int seeds, uint32_t spp) {
  std::vector<std::array<double, 3>> per_seed;
  for (int s = 0; s < seeds; ++s) {
    RenderSettings settings;
    settings.seed = uint64_t(100 + s);
    settings.spp = spp;
    const RenderResult r = render(scene, settings);
    EXPECT_EQ(r.stats.invalid_samples, 0);
    std::array<double, 3> m{};
    for (size_t i : pixels)
      for (int c = 0; c < 3; ++c) m[c] += r.image.pixels[3 * i + c] / double(pixels.size());
    per_seed.push_back(m);
  }
  ChannelMeans out{};
  for (int c = 0; c < 3; ++c) {
    double sum = 0, sum2 = 0;
    for (const auto& m : per_seed) sum += m[c];
    const double mean = sum / seeds;
    for (const auto& m : per_seed) sum2 += (m[c] - mean) * (m[c] - mean);
    out.mean[c] = mean;
    out.standard_error[c] = std::sqrt(sum2 / (seeds - 1) / seeds);
  }
  return out;
}

// The particle tracer's floor means, from 6 seeds at 64 light paths per pixel, shared by the tests below.
const ChannelMeans& ptracer_floor_means(const std::vector<size_t>& pixels) {
  static const ChannelMeans means = [&] {
    const auto ptracer =
        sphere_scene(R"(<integrator type="ptracer"><integer name="max_depth" value="8"/></integrator>)");
    return floor_means(*ptracer, pixels, 6, 64);
  }();
  return means;
}

std::unique_ptr<RenderScene> sppm_sphere_scene(int photons, int iterations, const std::string& extra = "") {
  return sphere_scene(R"(<integrator type="sppm"><integer name="max_depth" value="8"/>
      <integer name="photons_per_iteration" value=")" + std::to_string(photons) + R"("/>
      <integer name="iterations" value=")" + std::to_string(iterations) + R"("/>)" + extra + "</integrator>");
}

TEST(SppmAgreement, GlassSphereCausticMeetsTheParticleTracerWithinItsErrorBars) {
  // With alpha = 1 every pixel keeps its radius: the density estimate blurs the caustic but keeps
  // its energy, so the floor's means are the particle tracer's. (With alpha < 1 the progressive
  // radius update carries a bias near a caustic this sharp that fades only slowly: the next test.)
  const auto sppm = sppm_sphere_scene(20000, 32, R"(<float name="alpha" value="1"/>)");
  const std::vector<size_t> pixels = floor_pixels(*sppm);
  ASSERT_GT(pixels.size(), size_t(80 * 60 / 2));
  const ChannelMeans& p = ptracer_floor_means(pixels);
  const ChannelMeans s = floor_means(*sppm, pixels, 6, 0);
  for (int c = 0; c < 3; ++c) {
    const double sigma = std::sqrt(p.standard_error[c] * p.standard_error[c] + s.standard_error[c] * s.standard_error[c]);
    std::printf("channel %d: ptracer %.5f ± %.5f, sppm %.5f ± %.5f (%+.2f sigma)\n", c, p.mean[c],
                p.standard_error[c], s.mean[c], s.standard_error[c], (s.mean[c] - p.mean[c]) / sigma);
    // Error bars narrow enough to mean something: under 1.5% of the mean.
    EXPECT_LT(sigma, 0.015 * p.mean[c]) << "channel " << c;
    EXPECT_NEAR(s.mean[c], p.mean[c], 4 * sigma) << "channel " << c;
  }
}

TEST(SppmAgreement, TheDefaultAlphasBiasOnTheCausticFadesWithIterations) {
  // alpha = 2/3 assumes, when it shrinks a radius, that the photons it drops were spread evenly
  // over the disk: a disk that only grazes the caustic drops fewer than it assumes and keeps too
  // much. alpha = 1 (which the test above finds unbiased) changes nothing else: with the same seed
  // the camera and photon paths are the same, so the difference of the two floor means is the
  // bias, nearly free of noise. The same photons in 8 times as many iterations:
  const std::vector<size_t> pixels = floor_pixels(*sppm_sphere_scene(1, 1));
  const auto bias = [&](int photons, int iterations) {
    const auto shrinking = sppm_sphere_scene(photons, iterations);
    const auto fixed = sppm_sphere_scene(photons, iterations, R"(<float name="alpha" value="1"/>)");
    return floor_means(*shrinking, pixels, 2, 0).mean[1] / floor_means(*fixed, pixels, 2, 0).mean[1] - 1;
  };
  const double few = bias(20000, 32), many = bias(2500, 256);
  std::printf("green floor mean, alpha 2/3 over alpha 1: %+.3f%% after 32 iterations, %+.3f%% after 256\n",
              100 * few, 100 * many);
  EXPECT_GT(few, 0.0);
  EXPECT_LT(many, 0.7 * few);
}

}  // namespace
}  // namespace spectra
