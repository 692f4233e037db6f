// Stochastic progressive photon mapping (core/src/render/integrators/sppm.cpp) against closed
// forms: a white furnace (an emitting diffuse enclosure, L = Le/(1 − ρ), with max_depth cutting
// the photons' share off where Mitsuba's definition says, and unchanged by a dispersive glass
// ball whose paths keep their hero wavelength alone), and a small light seen in a mirror
// by a diffuse plane it does not light directly, so that the whole image is the photon density
// estimate (L = ρ/π·E from the light's mirror image); bit-identical images for any thread
// count; cancellation, which returns the finished iterations; and the parameters' errors.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>

#include "render_helpers.h"
#include "spectra/color/cie.h"
#include "spectra/render/integrator.h"
#include "spectra/render/render_scene.h"
#include "spectra/scene/scene_error.h"

namespace spectra {
namespace {

using test::luminance_of;
using test::mean_luminance;

std::string camera(const std::string& fov, const std::string& origin, const std::string& target,
                   const std::string& up, int spp, int side = 16) {
  return R"(<sensor type="perspective"><float name="fov" value=")" + fov + R"("/>
      <transform name="to_world"><lookat origin=")" + origin + R"(" target=")" + target + R"(" up=")" + up +
         R"("/></transform>
      <sampler type="independent"><integer name="sample_count" value=")" + std::to_string(spp) + R"("/></sampler>
      <film type="hdrfilm"><integer name="width" value=")" + std::to_string(side) +
         R"("/><integer name="height" value=")" + std::to_string(side) + R"("/>
        <rfilter type="box"/></film></sensor>)";
}

std::string sppm(const std::string& params) { return R"(<integrator type="sppm">)" + params + "</integrator>"; }
std::string integer(const std::string& name, int64_t v) {
  return R"(<integer name=")" + name + R"(" value=")" + std::to_string(v) + R"("/>)";
}

// A camera at the centre of a sphere of radius 1 whose inside is diffuse (ρ = 0.5) and emits
// Le = 1: every direction sees Le/(1 − ρ) = 2 with all path lengths, 1 + ρ = 1.5 with two
// segments at most (the emission and the light sample: no photon counts) and 1.75 with three.
std::string enclosure(const std::string& integrator, int spp) {
  return R"(<scene version="3.0.0">)" + integrator + camera("60", "0, 0, 0", "0, 0, 1", "0, 1, 0", spp) +
         R"(<shape type="sphere"><float name="radius" value="1"/><boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf>
        <emitter type="area"><spectrum name="radiance" value="1"/></emitter></shape></scene>)";
}

TEST(SppmFurnace, EmittingEnclosureSeesLeOverOneMinusRho) {
  // The photons carry 0.5 of the 2; 64 iterations of 4096 photons put ~0.5% noise on the mean.
  const RenderResult r = test::render_xml(enclosure(sppm(integer("photons_per_iteration", 4096)), 64));
  EXPECT_EQ(r.stats.invalid_samples, 0);
  EXPECT_NEAR(mean_luminance(r.image), 2.0, 0.02 * 2.0);
}

TEST(SppmFurnace, MaxDepthCountsSegmentsFromLightToCamera) {
  const double expected[] = {1.0, 1.5, 1.75, 1.875};
  for (int depth = 1; depth <= 4; ++depth) {
    const RenderResult r = test::render_xml(
        enclosure(sppm(integer("photons_per_iteration", 4096) + integer("max_depth", depth)), 32));
    EXPECT_NEAR(mean_luminance(r.image), expected[depth - 1], 0.02 * expected[depth - 1]) << "max_depth " << depth;
  }
}

TEST(SppmFurnace, DispersiveGlassInTheEnclosureLeavesItUniform) {
  // Lossless glass changes nothing in a furnace, at every wavelength: the enclosure still reads
  // Le/(1 − ρ) through and around an SF11 ball that fills a third of the view, although every
  // path through it keeps only its hero wavelength (its pdf over N). Were the dropped wavelengths'
  // weight not given to the hero, the ball would read a quarter of the light it passes.
  std::string xml = enclosure(sppm(integer("photons_per_iteration", 4096)), 64);
  const std::string end = "</shape></scene>";
  xml.replace(xml.find(end), end.size(), R"(</shape><shape type="sphere"><point name="center" x="0" y="0" z="0.5"/>
      <float name="radius" value="0.3"/><bsdf type="dielectric"><string name="int_ior" value="glass:sf11"/></bsdf>
      </shape></scene>)");
  const RenderResult glass = test::render_xml(xml);
  const RenderResult plain = test::render_xml(enclosure(sppm(integer("photons_per_iteration", 4096)), 64));
  EXPECT_GT(glass.stats.secondary_terminated, glass.stats.samples / 10);
  EXPECT_EQ(glass.stats.invalid_samples, 0);
  const Vec3 g = glass.image.mean(), p = plain.image.mean();
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(g[c] / p[c], 1.0, 0.03) << "channel " << c;
  // The ball's own pixels (the centre of the view) too.
  double centre = 0;
  for (int y = 6; y < 10; ++y)
    for (int x = 6; x < 10; ++x) centre += luminance_of(glass.image.at(x, y)) / 16;
  EXPECT_NEAR(centre, 2.0, 0.05 * 2.0);
}

// A small disk light (radius 0.1, Le = 1) at height 1 facing up, under an ideal mirror at height 2
// facing down, over a diffuse plane (ρ = 0.5). The plane sees no emitter directly (the disk emits
// upwards only), so what the camera (at height 0.5, looking down) sees is the density estimate
// of the photons from the disk's mirror image at height 3, facing down: for a source this small
// E = Le·A·cos θ_e cos θ_r / d² = Le·A·9/d⁴ (to 0.1%), and L = ρ/π·E. max_depth 3 keeps out the
// longer paths (plane → mirror → plane).
std::string mirrored_disk_light(const std::string& integrator, int spp) {
  return R"(<scene version="3.0.0">)" + integrator + camera("90", "0.6, 0.5, 0", "0.6, 0, 0", "0, 0, 1", spp) +
         R"(<shape type="rectangle"><transform name="to_world"><scale value="50"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf></shape>
      <shape type="rectangle"><transform name="to_world"><scale value="50"/><rotate x="1" angle="90"/>
        <translate y="2"/></transform><bsdf type="conductor"/></shape>
      <shape type="disk"><transform name="to_world"><scale value="0.1"/><rotate x="1" angle="-90"/>
        <translate y="1"/></transform><bsdf type="diffuse"><spectrum name="reflectance" value="0"/></bsdf>
        <emitter type="area"><spectrum name="radiance" value="1"/></emitter></shape></scene>)";
}

TEST(SppmClosedForm, MirroredDiskLightOnADiffusePlaneIsTheDensityEstimate) {
  const std::string xml = mirrored_disk_light(
      sppm(integer("photons_per_iteration", 10000) + integer("max_depth", 3) +
           R"(<float name="initial_radius" value="0.05"/>)"),
      128);
  const auto scene = build_scene(parse_scene_description(xml, "inline.xml"));
  const double area = M_PI * 0.1 * 0.1;
  double expected = 0;
  const int n = 128;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Ray ray = scene->camera->generate_ray(Vec2(16.0f * (i + 0.5f) / n, 16.0f * (j + 0.5f) / n));
      const Vec3 p = ray.o + ray.d * (-ray.o.y / ray.d.y);
      const double d2 = double(p.x) * p.x + double(p.z) * p.z + 9.0;
      expected += 0.5 / M_PI * area * 9.0 / (d2 * d2) / (double(n) * n);
    }
  const RenderResult r = render(*scene, {});
  const double mean = mean_luminance(r.image);
  std::printf("mirrored disk light: sppm %.7f, closed form %.7f\n", mean, expected);
  EXPECT_EQ(r.stats.invalid_samples, 0);
  // Over six seeds the image means spread by 0.9% (one standard deviation).
  EXPECT_NEAR(mean, expected, 0.03 * expected);
  // The control: without photons (max_depth 2) the image is black, the light sample included.
  const RenderResult no_photons = test::render_xml(mirrored_disk_light(sppm(integer("max_depth", 2)), 4));
  EXPECT_EQ(mean_luminance(no_photons.image), 0.0);
}

TEST(SppmDeterminism, SameImageForAnyThreadCount) {
  const std::string xml = mirrored_disk_light(sppm(integer("photons_per_iteration", 3000)), 4);
  const auto scene = build_scene(parse_scene_description(xml, "inline.xml"));
  RenderSettings one, two;
  one.threads = 1;
  two.threads = 2;
  const RenderResult a = render(*scene, one), b = render(*scene, two);
  ASSERT_EQ(a.image.pixels.size(), b.image.pixels.size());
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_GT(mean_luminance(a.image), 0.0);
  // A seed of its own gives another image.
  RenderSettings seeded = two;
  seeded.seed = 7;
  EXPECT_NE(render(*scene, seeded).image.pixels, a.image.pixels);
}

TEST(SppmCancellation, StopsWithinAnIterationAndKeepsTheFinishedOnes) {
  const std::string xml = enclosure(sppm(integer("photons_per_iteration", 4096)), 1000);
  const auto scene = build_scene(parse_scene_description(xml, "inline.xml"));
  CancelToken cancel;
  std::atomic<int> calls{0};
  // Each iteration is 1 camera tile and 4 photon blocks: cancelled in the third iteration.
  const RenderResult r = render(*scene, {}, [&](int, int) {
    if (++calls == 12) cancel.cancel();
  }, &cancel);
  EXPECT_TRUE(r.stats.cancelled);
  EXPECT_EQ(r.stats.samples, 2u * 16 * 16);  // two whole iterations
  EXPECT_LE(calls.load(), 15);
  // What it returns is the image of those iterations.
  EXPECT_NEAR(mean_luminance(r.image), 2.0, 0.15 * 2.0);
}

TEST(SppmScene, IntegratorIsAPluginTypeParameter) {
  const std::string xml = R"(<scene version="3.0.0"><default name="integrator" value="path"/>
      <integrator type="$integrator"/>)" + camera("60", "0, 0, 0", "0, 0, 1", "0, 1, 0", 2) +
                          R"(<shape type="sphere"><boolean name="flip_normals" value="true"/>
        <emitter type="area"><spectrum name="radiance" value="1"/></emitter></shape></scene>)";
  const auto scene = build_scene(parse_scene_description(xml, "inline.xml", {{"integrator", "sppm"}}));
  EXPECT_EQ(scene->integrator->to_string().rfind("sppm(", 0), 0u) << scene->integrator->to_string();
}

TEST(SppmScene, BadParametersNameThemselves) {
  const auto error = [](const std::string& params) {
    return test::build_error(enclosure(sppm(params), 1));
  };
  const struct {
    std::string params, name;
  } cases[] = {
      {R"(<float name="initial_radius" value="-0.1"/>)", "initial_radius"},
      {R"(<float name="initial_radius" value="inf"/>)", "initial_radius"},
      {R"(<float name="alpha" value="0"/>)", "alpha"},
      {R"(<float name="alpha" value="1.5"/>)", "alpha"},
      {R"(<float name="alpha" value="nan"/>)", "alpha"},
      {integer("photons_per_iteration", 0), "photons_per_iteration"},
      {integer("photons_per_iteration", -5), "photons_per_iteration"},
      {integer("iterations", 0), "iterations"},
      {integer("max_depth", 0), "max_depth"},
      {integer("rr_depth", 0), "rr_depth"},
      {R"(<float name="radius" value="1"/>)", "radius"},
  };
  for (const auto& c : cases) {
    const std::string message = error(c.params);
    EXPECT_NE(message.find("bad.xml:"), std::string::npos) << message;
    EXPECT_NE(message.find(c.name), std::string::npos) << c.params << ": " << message;
  }
  // alpha = 1 (no shrinking) is allowed, as is a radius of 0 (derived).
  EXPECT_EQ(error(R"(<float name="alpha" value="1"/><float name="initial_radius" value="0"/>)"), "(no error)");
}

TEST(SppmScene, SpectralBinsAndEmittersWithoutParticlesAreRefusedNamingThem) {
  std::string xml = enclosure(sppm(""), 1);
  const std::string filter = R"(<rfilter type="box"/>)";
  xml.replace(xml.find(filter), filter.size(), filter + R"(<integer name="spectral_bins" value="4"/>)");
  try {
    render(*build_scene(parse_scene_description(xml, "inline.xml")), {});
    ADD_FAILURE() << "spectral bins were accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("spectral bins"), std::string::npos) << e.what();
  }
}

TEST(SppmScene, AFilmTooLargeForTheMemoryLimitIsRefusedBeforeRendering) {
  std::string xml = enclosure(sppm(""), 1);
  for (const std::string side : {"width", "height"}) {
    const std::string from = R"(<integer name=")" + side + R"(" value="16"/>)";
    xml.replace(xml.find(from), from.size(), R"(<integer name=")" + side + R"(" value="16384"/>)");
  }
  const auto scene = build_scene(parse_scene_description(xml, "inline.xml"));
  try {
    render(*scene, {});
    ADD_FAILURE() << "a 16384x16384 film was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("16384x16384"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("MiB"), std::string::npos) << e.what();
  }
}

TEST(SppmScene, PhotonPathsTooLongForTheMemoryLimitAreRefusedNamingTheDepths) {
  // Russian roulette from path length 100000 on: the photon grid's estimate is 2^17 photons of
  // up to 100020 records each.
  const auto scene = build_scene(parse_scene_description(enclosure(sppm(integer("rr_depth", 100000) + integer("photons_per_iteration", 200000)), 1), "inline.xml"));
  try {
    render(*scene, {});
    ADD_FAILURE() << "rr_depth 100000 was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("rr_depth"), std::string::npos) << e.what();
  }
  // max_depth bounds the records as well, and makes the same rr_depth renderable.
  EXPECT_NO_THROW(render(*build_scene(parse_scene_description(
                             enclosure(sppm(integer("rr_depth", 100000) + integer("max_depth", 3) +
                                            integer("photons_per_iteration", 200000)),
                                       1),
                             "inline.xml")),
                         {}));
}

}  // namespace
}  // namespace spectra
