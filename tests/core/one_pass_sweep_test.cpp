// One-pass sweeps (one_pass_sweep.h) against rendering each point on its own: a one-point sweep
// gives the standalone image bit for bit, and every point of a sweep converges to its own
// standalone render (channel means over independent seeds agree within their statistical
// error) for coatings over rough glass and rough gold, a multilayer, a thin-walled film that
// splits paths, and a blackbody among other lights. Sweeps that change more than material
// values, or whose varying materials send light elsewhere at each point, fall back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render_helpers.h"
#include "spectra/render/one_pass_sweep.h"

namespace spectra::test {
namespace {

std::vector<SceneDescription> points_of(const std::string& xml, const std::string& name,
                                        const std::vector<std::string>& values) {
  std::vector<SceneDescription> points;
  for (const std::string& v : values) points.push_back(parse_scene_description(xml, "inline.xml", {{name, v}}));
  return points;
}

// A sphere with `bsdf` on a grey floor under a white sky and a small warm area light, 20×16.
std::string sphere_scene(const std::string& bsdf, const std::string& light_radiance = "") {
  return R"(<scene version="3.0.0">
    <default name="t" value="300"/>
    <integrator type="path"><integer name="max_depth" value="8"/></integrator>
    <sensor type="perspective"><float name="fov" value="30"/>
      <transform name="to_world"><lookat origin="0, 0.6, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
      <sampler type="independent"><integer name="sample_count" value="16"/></sampler>
      <film type="hdrfilm"><integer name="width" value="20"/><integer name="height" value="16"/>
        <rfilter type="box"/></film></sensor>
    <emitter type="constant"><spectrum name="radiance" type="d65"><float name="scale" value="0.5"/></spectrum></emitter>
    <shape type="rectangle">
      <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="90"/><translate x="0.6" y="2" z="0.5"/></transform>
      <emitter type="area">)" +
         (light_radiance.empty() ? std::string(R"(<rgb name="radiance" value="6, 5, 4"/>)") : light_radiance) + R"(</emitter>
    </shape>
    <shape type="sphere"><float name="radius" value="0.7"/>)" +
         bsdf + R"(</shape>
    <shape type="rectangle">
      <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/><translate y="-0.7"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.5"/></bsdf>
    </shape>
  </scene>)";
}

const std::string kFilmOverRoughGlass = R"(<bsdf type="thinfilm"><float name="thickness" value="$t"/>
    <float name="film_ior" value="1.8"/>
    <bsdf type="roughdielectric"><float name="int_ior" value="1.5"/><float name="alpha" value="0.3"/></bsdf></bsdf>)";
const std::string kFilmOverRoughGold = R"(<bsdf type="thinfilm"><float name="thickness" value="$t"/>
    <float name="film_ior" value="1.5"/>
    <bsdf type="roughconductor"><string name="material" value="Au"/><float name="alpha" value="0.2"/></bsdf></bsdf>)";
const std::string kMultilayer = R"(<bsdf type="multilayer"><integer name="repeat" value="2"/>
    <bsdf type="layer"><float name="ior" value="2.35"/><float name="thickness" value="$t"/></bsdf>
    <bsdf type="layer"><float name="ior" value="1.46"/><float name="thickness" value="94"/></bsdf>
    <bsdf type="roughdielectric"><float name="int_ior" value="1.5"/><float name="alpha" value="0.25"/></bsdf></bsdf>)";
const std::string kThinWalledFilm = R"(<bsdf type="thinfilm"><boolean name="thin_walled" value="true"/>
    <float name="thickness" value="$t"/><string name="film_ior" value="water"/></bsdf>)";

// Mean and standard error over seeds of each channel's image mean.
struct ChannelStats {
  double mean[3] = {}, standard_error[3] = {};
};

ChannelStats stats_of(const std::vector<RgbImage>& images) {
  ChannelStats s;
  const double n = double(images.size());
  for (int c = 0; c < 3; ++c) {
    double sum = 0, sum2 = 0;
    for (const RgbImage& img : images) {
      const double m = mean_channel(img, c);
      sum += m, sum2 += m * m;
    }
    s.mean[c] = sum / n;
    s.standard_error[c] = std::sqrt(std::max(0.0, (sum2 / n - s.mean[c] * s.mean[c]) / (n - 1)));
  }
  return s;
}

// Independent renders per point and method. Points of one sweep share paths, so their errors
// are correlated; each point is still tested against its own standalone renders.
constexpr int kSeeds = 24;

// Every point of the one-pass sweep against its own standalone renders, on other seeds.
void expect_points_converge_to_their_own_renders(const std::string& case_name, const std::string& xml,
                                                 const std::vector<std::string>& values) {
  const OnePassSweep sweep(points_of(xml, "t", values));
  ASSERT_TRUE(sweep.decision().one_pass) << case_name << ": " << sweep.decision().reason;
  std::vector<std::vector<RgbImage>> one_pass(values.size()), standalone(values.size());
  for (int seed = 0; seed < kSeeds; ++seed) {
    RenderSettings settings;
    settings.seed = uint64_t(seed);
    const std::vector<RenderResult> results = sweep.render(settings);
    ASSERT_EQ(results.size(), values.size());
    for (size_t k = 0; k < values.size(); ++k) {
      EXPECT_EQ(results[k].stats.invalid_samples, 0) << case_name;
      one_pass[k].push_back(results[k].image);
    }
    settings.seed = uint64_t(1000 + seed);
    for (size_t k = 0; k < values.size(); ++k)
      standalone[k].push_back(render_xml(xml, settings, {{"t", values[k]}}).image);
  }
  for (size_t k = 0; k < values.size(); ++k) {
    const ChannelStats a = stats_of(one_pass[k]), b = stats_of(standalone[k]);
    for (int c = 0; c < 3; ++c) {
      const double sigma = std::hypot(a.standard_error[c], b.standard_error[c]);
      std::printf("%s t=%s channel %d: one pass %.5f ± %.5f, standalone %.5f ± %.5f (%.1f sigma)\n",
                  case_name.c_str(), values[k].c_str(), c, a.mean[c], a.standard_error[c], b.mean[c],
                  b.standard_error[c], std::fabs(a.mean[c] - b.mean[c]) / sigma);
      EXPECT_LE(std::fabs(a.mean[c] - b.mean[c]), 4.5 * sigma + 1e-6 * b.mean[c])
          << case_name << " point " << values[k] << " channel " << c;
    }
  }
}

TEST(OnePassSweep, AOnePointSweepIsBitIdenticalToTheStandaloneRender) {
  for (const std::string& path : {std::string(SPECTRA_SCENES_DIR) + "/soap_bubble.xml",
                                  std::string(SPECTRA_SCENES_DIR) + "/cbox_blackbody.xml"}) {
    const std::map<std::string, std::string> small = {{"spp", "4"}};
    SceneDescription desc = load_scene_description(path, small);
    std::vector<SceneDescription> one;
    one.push_back(load_scene_description(path, small));
    RenderSettings settings;
    settings.seed = 7;
    const RenderResult alone = render(*build_scene(desc), settings);
    const OnePassSweep sweep(std::move(one));
    ASSERT_TRUE(sweep.decision().one_pass) << sweep.decision().reason;
    const std::vector<RenderResult> swept = sweep.render(settings);
    ASSERT_EQ(swept.size(), 1u);
    ASSERT_EQ(swept[0].image.pixels.size(), alone.image.pixels.size());
    size_t differing = 0;
    for (size_t i = 0; i < alone.image.pixels.size(); ++i) differing += swept[0].image.pixels[i] != alone.image.pixels[i];
    EXPECT_EQ(differing, 0u) << path;
  }
}

TEST(OnePassSweep, AFilmOverRoughGlassConvergesAtEveryPoint) {
  expect_points_converge_to_their_own_renders("film over rough glass", sphere_scene(kFilmOverRoughGlass),
                                              {"150", "420", "900"});
}

TEST(OnePassSweep, AFilmOverRoughGoldConvergesAtEveryPoint) {
  expect_points_converge_to_their_own_renders("film over rough gold", sphere_scene(kFilmOverRoughGold),
                                              {"100", "300", "650"});
}

TEST(OnePassSweep, AMultilayerConvergesAtEveryPoint) {
  expect_points_converge_to_their_own_renders("multilayer", sphere_scene(kMultilayer), {"30", "58", "120"});
}

TEST(OnePassSweep, AThinWalledFilmConvergesAtEveryPoint) {
  expect_points_converge_to_their_own_renders("thin-walled film", sphere_scene(kThinWalledFilm),
                                              {"0", "350", "1200"});
}

TEST(OnePassSweep, ABlackbodyAmongOtherLightsConvergesAtEveryPoint) {
  const std::string blackbody = R"(<spectrum name="radiance" type="blackbody"><float name="temperature" value="$t"/>
      <float name="scale" value="1e-3"/></spectrum>)";
  expect_points_converge_to_their_own_renders(
      "blackbody", sphere_scene(R"(<bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.6, 0.5"/></bsdf>)", blackbody),
      {"2500", "5000", "9000"});
}

TEST(OnePassSweep, AGeometryParameterFallsBack) {
  const std::string xml = sphere_scene(R"(<bsdf type="diffuse"/>)");
  std::string radius_swept = xml;
  radius_swept.replace(radius_swept.find(R"(value="0.7")"), 11, R"(value="$t")");
  const OnePassDecision d = decide_one_pass(points_of(radius_swept, "t", {"0.5", "0.7"}));
  EXPECT_FALSE(d.one_pass);
  EXPECT_NE(d.reason.find("geometry"), std::string::npos) << d.reason;
  const OnePassSweep sweep(points_of(radius_swept, "t", {"0.5", "0.7"}));
  EXPECT_FALSE(sweep.decision().one_pass);
}

TEST(OnePassSweep, ASweptIndexOfASmoothBaseFallsBack) {
  // Refraction into a smooth base bends by its index, so each point's delta lobe goes elsewhere.
  const std::string xml = sphere_scene(R"(<bsdf type="thinfilm"><float name="thickness" value="300"/>
      <bsdf type="dielectric"><float name="int_ior" value="$t"/></bsdf></bsdf>)");
  const OnePassSweep sweep(points_of(xml, "t", {"1.4", "1.6"}));
  EXPECT_FALSE(sweep.decision().one_pass);
  EXPECT_NE(sweep.decision().reason.find("delta lobes"), std::string::npos) << sweep.decision().reason;
}

TEST(OnePassSweep, AMovedPointLightFallsBack) {
  std::string xml = sphere_scene(R"(<bsdf type="diffuse"/>)");
  xml.replace(xml.find("<shape type=\"sphere\">"), 0,
              R"(<emitter type="point"><point name="position" x="$t" y="2" z="1"/></emitter>)");
  const OnePassSweep sweep(points_of(xml, "t", {"-1", "1"}));
  EXPECT_FALSE(sweep.decision().one_pass);
  EXPECT_NE(sweep.decision().reason.find("where it sends light"), std::string::npos) << sweep.decision().reason;
}

TEST(OnePassSweep, OnlyTheMaterialsThatChangeAreEvaluatedPerPoint) {
  // Same values at every point: nothing varies, and each point is the same image.
  const OnePassSweep sweep(points_of(sphere_scene(kFilmOverRoughGold), "t", {"300", "300"}));
  ASSERT_TRUE(sweep.decision().one_pass);
  RenderSettings settings;
  settings.seed = 3;
  const std::vector<RenderResult> r = sweep.render(settings);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].image.pixels, r[1].image.pixels);
}

}  // namespace
}  // namespace spectra::test
