// The particle tracer (core/src/render/integrators/ptracer.cpp) against closed forms and against
// the path integrator: white furnaces (an emitting diffuse enclosure, L = Le/(1 − ρ), and a convex
// diffuse sphere under a uniform sky), a point light over a diffuse plane (L = ρ I cos θ/(π r²)),
// importance crossing refraction (a camera and a floor inside glass, where radiance is η² times
// the outside's: without the adjoint's η² the image is 1/η² of `path`'s), max_depth and
// hide_emitters as Mitsuba defines them, spot and directional lights against their closed forms,
// bit-identical images for any thread count, and the errors.
#include <gtest/gtest.h>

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

std::string camera_16px(const std::string& fov, const std::string& origin, const std::string& target,
                        const std::string& up, int spp) {
  return R"(<sensor type="perspective"><float name="fov" value=")" + fov + R"("/>
      <transform name="to_world"><lookat origin=")" + origin + R"(" target=")" + target + R"(" up=")" + up +
         R"("/></transform>
      <sampler type="independent"><integer name="sample_count" value=")" + std::to_string(spp) + R"("/></sampler>
      <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="16"/>
        <rfilter type="box"/></film></sensor>)";
}

// A camera at the centre of a sphere of radius 1 whose inside is diffuse (reflectance ρ) and
// emits radiance Le = 1 at every wavelength: every direction sees L = Le/(1 − ρ) when all path
// lengths count, Σ_{k<d} ρ^k Le for paths of at most d segments, and ρ·Le/(1 − ρ) when emitters
// are hidden.
std::string enclosure(const std::string& integrator, double rho, int spp) {
  return R"(<scene version="3.0.0">)" + integrator + camera_16px("60", "0, 0, 0", "0, 0, 1", "0, 1, 0", spp) +
         R"(<shape type="sphere"><float name="radius" value="1"/><boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"><spectrum name="reflectance" value=")" +
         std::to_string(rho) + R"("/></bsdf>
        <emitter type="area"><spectrum name="radiance" value="1"/></emitter></shape></scene>)";
}

// Luminance of a radiance of 1 at every wavelength (illuminant E): ∫ȳ / ∫ȳ = 1.
constexpr double kUnitLuminance = 1.0;

TEST(PtracerFurnace, EmittingEnclosureSeesLeOverOneMinusRho) {
  // 131072 light paths, of which about one in twelve vertices lands in the 60° view: the mean's
  // noise is about 0.7%, and the bound 4σ.
  const RenderResult r = test::render_xml(enclosure(R"(<integrator type="ptracer"/>)", 0.5, 512));
  EXPECT_EQ(r.stats.invalid_samples, 0);
  EXPECT_NEAR(mean_luminance(r.image), 2.0 * kUnitLuminance, 0.03 * 2.0);
}

TEST(PtracerFurnace, MaxDepthCountsSegmentsFromLightToCamera) {
  // max_depth 1: the emitter alone; 2: one bounce; 3: two.
  const double expected[] = {1.0, 1.5, 1.75};
  for (int depth = 1; depth <= 3; ++depth) {
    const std::string integrator =
        R"(<integrator type="ptracer"><integer name="max_depth" value=")" + std::to_string(depth) + R"("/></integrator>)";
    const RenderResult r = test::render_xml(enclosure(integrator, 0.5, 512));
    EXPECT_NEAR(mean_luminance(r.image), expected[depth - 1], 0.03 * expected[depth - 1]) << "max_depth " << depth;
  }
}

TEST(PtracerFurnace, HiddenEmittersLeaveOnlyTheScatteredLight) {
  const RenderResult r = test::render_xml(
      enclosure(R"(<integrator type="ptracer"><boolean name="hide_emitters" value="true"/></integrator>)", 0.5, 512));
  EXPECT_NEAR(mean_luminance(r.image), 1.0, 0.03);
}

TEST(PtracerFurnace, SpectralBinsAndTheSobolSamplerSeeTheSameRadiance) {
  // The enclosure's radiance is 2 at every wavelength, so every spectral bin's mean over the
  // image is 2 too (each bin sees a quarter of the light paths' wavelengths, hence 5%); the Sobol
  // sampler, keyed by the light paths' numbers as camera samples are, gives the same luminance.
  std::string xml = enclosure(R"(<integrator type="ptracer"/>)", 0.5, 512);
  const auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = xml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    xml.replace(at, from.size(), to);
  };
  replace(R"(<sampler type="independent">)", R"(<sampler type="sobol">)");
  replace(R"(<rfilter type="box"/>)", R"(<rfilter type="box"/><integer name="spectral_bins" value="4"/>)");
  const RenderResult r = test::render_xml(xml);
  EXPECT_NEAR(mean_luminance(r.image), 2.0, 0.03 * 2.0);
  ASSERT_EQ(r.spectral.size(), size_t(16 * 16 * 4));
  for (int b = 0; b < 4; ++b) {
    double sum = 0;
    for (int i = 0; i < 16 * 16; ++i) sum += r.spectral[size_t(i) * 4 + b];
    std::printf("bin %d: %.4f\n", b, sum / 256);
    EXPECT_NEAR(sum / 256, 2.0, 0.05 * 2.0) << "bin " << b;
  }
}

TEST(PtracerFurnace, ConvexDiffuseSphereUnderUniformSkyShowsRhoTimesSky) {
  // A convex sphere sees only the sky, so it shows ρ·L_sky. At distance 8 a sphere of radius 0.3
  // spans 2.15°, more than the 3° view's corners: every pixel is sphere.
  const std::string xml = R"(<scene version="3.0.0"><integrator type="ptracer"/>)" +
                          camera_16px("3", "0, 0, 8", "0, 0, 0", "0, 1, 0", 512) +
                          R"(<emitter type="constant"><spectrum name="radiance" value="1"/></emitter>
      <shape type="sphere"><float name="radius" value="0.3"/>
        <bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf></shape></scene>)";
  const RenderResult r = test::render_xml(xml);
  EXPECT_NEAR(mean_luminance(r.image), 0.5, 0.03 * 0.5);
  EXPECT_EQ(r.stats.invalid_samples, 0);
}

TEST(PtracerFurnace, SkySeenDirectlyIsExactOnAverage) {
  // Each light path's sky connection is a camera ray that escapes, of value L_sky = 1 wherever it
  // lands: the image mean is the count of splats over the count of paths, exactly 1 (up to the
  // float conversions of colour).
  const auto sky = [](const std::string& integrator) {
    return test::render_xml(R"(<scene version="3.0.0">)" + integrator +
                            camera_16px("40", "0, 0, 8", "0, 0, 0", "0, 1, 0", 16) +
                            R"(<emitter type="constant"><spectrum name="radiance" value="1"/></emitter></scene>)");
  };
  EXPECT_NEAR(mean_luminance(sky(R"(<integrator type="ptracer"/>)").image), 1.0, 1e-3);
  const RgbImage hidden =
      sky(R"(<integrator type="ptracer"><boolean name="hide_emitters" value="true"/></integrator>)").image;
  EXPECT_EQ(mean_luminance(hidden), 0.0);
}

TEST(PtracerClosedForm, PointLightOverDiffusePlane) {
  // I = 1 at height h = 1 over a plane of reflectance ρ = 0.5, seen from straight above at
  // height 3: the plane shows L = ρ I cos θ / (π r²) = ρ I h / (π r³). The expected image mean is
  // that radiance averaged over the film, each film position's ray found by generate_ray.
  const std::string xml = R"(<scene version="3.0.0"><integrator type="ptracer"/>)" +
                          camera_16px("20", "0, 3, 0", "0, 0, 0", "0, 0, 1", 512) +
                          R"(<emitter type="point"><point name="position" value="0, 1, 0"/>
        <spectrum name="intensity" value="1"/></emitter>
      <shape type="rectangle"><transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf></shape></scene>)";
  const auto scene = build_scene(parse_scene_description(xml, "inline.xml"));
  double expected = 0;
  const int n = 256;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Ray ray = scene->camera->generate_ray(Vec2(16.0f * (i + 0.5f) / n, 16.0f * (j + 0.5f) / n));
      const float t = -ray.o.y / ray.d.y;
      const Vec3 p = ray.o + ray.d * t;
      const double r2 = double(p.x) * p.x + double(p.z) * p.z + 1.0;
      expected += 0.5 / (M_PI * r2 * std::sqrt(r2)) / (double(n) * n);
    }
  const RenderResult r = render(*scene, {});
  EXPECT_NEAR(mean_luminance(r.image), expected, 0.02 * expected);
}

// A spot light at height 1 shining straight down on a plane of reflectance 0.5, seen from above
// at height 3: the plane shows L = ρ I s(θ) cos θ / (π r²), with Mitsuba's falloff s = 1 within
// beam_width, linear in θ down to 0 at cutoff_angle. The view (fov 60) reaches θ ≈ 60°, so it
// holds the flat beam, the ramp and the dark outside. Both integrators must give that mean:
// ptracer by the spot's particles, path by next-event estimation.
TEST(PtracerClosedForm, SpotLightOverDiffusePlane) {
  constexpr double kCutoffDeg = 35, kBeamDeg = 20;
  const auto xml = [&](const std::string& integrator, int spp) {
    return R"(<scene version="3.0.0"><integrator type=")" + integrator + R"("/>)" +
           camera_16px("60", "0, 3, 0", "0, 0, 0", "0, 0, 1", spp) +
           R"(<emitter type="spot"><spectrum name="intensity" value="1"/>
          <float name="cutoff_angle" value=")" + std::to_string(kCutoffDeg) + R"("/>
          <float name="beam_width" value=")" + std::to_string(kBeamDeg) + R"("/>
          <transform name="to_world"><lookat origin="0, 1, 0" target="0, 0, 0" up="0, 0, 1"/></transform></emitter>
        <shape type="rectangle"><transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/></transform>
          <bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf></shape></scene>)";
  };
  const auto scene = build_scene(parse_scene_description(xml("ptracer", 1024), "inline.xml"));
  double expected = 0;
  const int n = 256;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Ray ray = scene->camera->generate_ray(Vec2(16.0f * (i + 0.5f) / n, 16.0f * (j + 0.5f) / n));
      const Vec3 p = ray.o + ray.d * (-ray.o.y / ray.d.y);
      const double r2 = double(p.x) * p.x + double(p.z) * p.z + 1.0;
      const double theta_deg = std::acos(1.0 / std::sqrt(r2)) * 180.0 / M_PI;
      const double s = theta_deg <= kBeamDeg     ? 1.0
                       : theta_deg >= kCutoffDeg ? 0.0
                                                 : (kCutoffDeg - theta_deg) / (kCutoffDeg - kBeamDeg);
      expected += 0.5 * s / (M_PI * r2 * std::sqrt(r2)) / (double(n) * n);
    }
  EXPECT_NEAR(mean_luminance(render(*scene, {}).image), expected, 0.02 * expected);
  EXPECT_NEAR(mean_luminance(test::render_xml(xml("path", 64)).image), expected, 0.02 * expected);
}

// A directional light of irradiance E = 1 arriving 30° off the vertical on a plane of reflectance
// 0.5 that fills the view: L = ρ E cos 30° / π everywhere. Its particles start on the disk of the
// scene's bounding radius (about 7), of which the view sees a few percent.
TEST(PtracerClosedForm, DirectionalLightOverDiffusePlane) {
  const std::string xml = R"(<scene version="3.0.0"><integrator type="ptracer"/>)" +
                          camera_16px("60", "0, 3, 0", "0, 0, 0", "0, 0, 1", 1024) +
                          R"(<emitter type="directional"><spectrum name="irradiance" value="1"/>
          <vector name="direction" x="0.5" y="-0.8660254" z="0"/></emitter>
        <shape type="rectangle"><transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/></transform>
          <bsdf type="diffuse"><spectrum name="reflectance" value="0.5"/></bsdf></shape></scene>)";
  const double expected = 0.5 * std::cos(M_PI / 6) / M_PI;
  EXPECT_NEAR(mean_luminance(test::render_xml(xml).image), expected, 0.02 * expected);
}

// ---------------------------------------------------------------------------------- refraction

// A camera and a diffuse floor inside a glass sphere (n = 1.5, not dispersive, radius 2.5) under
// a uniform sky. Radiance inside glass is η² times the outside's (less Fresnel), which the path integrator
// gets from the BSDF's 1/η² on leaving; the particle tracer gets it only with the adjoint's η².
std::string floor_in_glass(const std::string& integrator, int spp,
                           const std::string& ior_xml = R"(<float name="int_ior" value="1.5"/>)") {
  return R"(<scene version="3.0.0">)" + integrator + camera_16px("60", "0, 1, 0", "0, -1, 0", "0, 0, 1", spp) +
         R"(<emitter type="constant"><spectrum name="radiance" value="1"/></emitter>
      <shape type="sphere"><float name="radius" value="2.5"/>
        <bsdf type="dielectric">)" + ior_xml + R"(</bsdf></shape>
      <shape type="rectangle"><transform name="to_world"><scale value="1.5"/><rotate x="1" angle="-90"/>
        <translate y="-1"/></transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="0.8"/></bsdf></shape></scene>)";
}

TEST(PtracerRefraction, FloorInsideGlassAgreesWithPath) {
  // path's mean has ~0.3% noise at 256 spp, ptracer's ~0.6% at 1024: the bound is 4σ of the ratio.
  const double path = mean_luminance(test::render_xml(floor_in_glass(R"(<integrator type="path"/>)", 256)).image);
  const double particles =
      mean_luminance(test::render_xml(floor_in_glass(R"(<integrator type="ptracer"/>)", 1024)).image);
  std::printf("floor in glass: path %.4f, ptracer %.4f\n", path, particles);
  // Above the outside's ρ·L = 0.8 by about η² T: the check below tells the two apart.
  EXPECT_GT(path, 1.5);
  EXPECT_NEAR(particles / path, 1.0, 0.03);
  // The control: the particle tracer without the adjoint's η² (1/η² of the image) fails it.
  EXPECT_GT(std::fabs(particles / 2.25 / path - 1.0), 0.03);
}

TEST(PtracerRefraction, DispersiveGlassTerminatesTheSecondaryWavelengthsAndAgreesWithPath) {
  // SF11 flint: every light path that reaches the floor has crossed the dispersive surface, so
  // each keeps its hero wavelength alone (its pdf over N), as the path integrator's do.
  const std::string kSf11 = R"(<string name="int_ior" value="glass:sf11"/>)";
  const RenderResult path = test::render_xml(floor_in_glass(R"(<integrator type="path"/>)", 256, kSf11));
  const RenderResult particles = test::render_xml(floor_in_glass(R"(<integrator type="ptracer"/>)", 1024, kSf11));
  // The sphere's bounding box has a bounding sphere of radius 2.5·√3: (1/√3)² of the light paths
  // from its disk meet the glass.
  EXPECT_GT(particles.stats.secondary_terminated, particles.stats.samples / 4);
  EXPECT_EQ(path.stats.invalid_samples, 0);
  EXPECT_EQ(particles.stats.invalid_samples, 0);
  const Vec3 mp = path.image.mean(), mt = particles.image.mean();
  std::printf("floor in SF11: path (%.4f, %.4f, %.4f), ptracer (%.4f, %.4f, %.4f)\n", mp.x, mp.y, mp.z, mt.x, mt.y,
              mt.z);
  // One wavelength a path instead of four: the noise is about twice the non-dispersive case's.
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mt[c] / mp[c], 1.0, 0.05) << "channel " << c;
}

// ------------------------------------------------------------------------------ determinism

TEST(PtracerDeterminism, SameImageForAnyThreadCountAndPassSize) {
  const std::string one_pass = enclosure(R"(<integrator type="ptracer"/>)", 0.7, 16);
  const std::string passes =
      enclosure(R"(<integrator type="ptracer"><integer name="samples_per_pass" value="3"/></integrator>)", 0.7, 16);
  RenderSettings one, two;
  one.threads = 1;
  two.threads = 2;
  const RenderResult a = test::render_xml(one_pass, one), b = test::render_xml(one_pass, two),
                     c = test::render_xml(passes, two);
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  EXPECT_EQ(a.image.pixels, c.image.pixels);
  EXPECT_EQ(a.stats.samples, uint64_t(16 * 16 * 16));
}

// ----------------------------------------------------------------------------------- errors

TEST(PtracerScene, IntegratorIsAPluginTypeParameter) {
  const std::string xml = R"(<scene version="3.0.0"><default name="integrator" value="path"/>
      <integrator type="$integrator"><integer name="max_depth" value="4"/></integrator>)" +
                          camera_16px("60", "0, 0, 0", "0, 0, 1", "0, 1, 0", 4) + "</scene>";
  const auto with = [&](const std::string& name) {
    return build_scene(parse_scene_description(xml, "inline.xml", {{"integrator", name}}))->integrator->to_string();
  };
  EXPECT_EQ(with("ptracer").rfind("ptracer(max_depth=4", 0), 0u) << with("ptracer");
  EXPECT_EQ(with("path").rfind("path(max_depth=4", 0), 0u) << with("path");
}

TEST(PtracerScene, BadParametersNameThemselves) {
  const auto error = [](const std::string& param) {
    return test::build_error(R"(<scene version="3.0.0"><integrator type="ptracer">)" + param + "</integrator>" +
                             camera_16px("60", "0, 0, 0", "0, 0, 1", "0, 1, 0", 4) + "</scene>");
  };
  EXPECT_NE(error(R"(<integer name="max_depth" value="0"/>)").find("max_depth"), std::string::npos);
  EXPECT_NE(error(R"(<integer name="rr_depth" value="0"/>)").find("rr_depth"), std::string::npos);
  EXPECT_NE(error(R"(<integer name="samples_per_pass" value="0"/>)").find("samples_per_pass"), std::string::npos);
  EXPECT_NE(error(R"(<integer name="max_dept" value="3"/>)").find("max_dept"), std::string::npos);
}

// An emitter that cannot start light paths (a test double).
class SilentEmitter final : public Emitter {
 public:
  std::optional<EmitterSample> sample(Vec3, Vec2, const SampledWavelengths&) const override { return std::nullopt; }
  float pdf(Vec3, const SurfaceInteraction*, Vec3) const override { return 0; }
  std::string to_string() const override { return "silent()"; }
};

TEST(PtracerScene, EmitterWithoutParticlesIsASceneErrorNamingIt) {
  auto scene = build_scene(parse_scene_description(enclosure(R"(<integrator type="ptracer"/>)", 0.5, 4), "inline.xml"));
  scene->add_emitter(std::make_shared<SilentEmitter>());
  try {
    render(*scene, {});
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("silent()"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spectra
