// Scene building: good scenes give the plugins they name; every kind of bad input gives a
// SceneError that names the file:line, the parameter and the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "spectra/render/integrator.h"
#include "spectra/render/render.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"

#include "render_helpers.h"

namespace spectra {
namespace {

std::string wrap(const std::string& body, const std::string& sensor_extra = "") {
  return R"(<scene version="3.0.0">
  <sensor type="perspective"><float name="fov" value="45"/>)" + sensor_extra + R"(
    <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film>
  </sensor>
)" + body + "\n</scene>";
}

using test::build_error;

TEST(SceneBuilder, CornellBoxBuilds) {
  const auto scene = build_scene(load_scene_description(std::string(SPECTRA_SCENES_DIR) + "/cbox.xml"));
  EXPECT_EQ(scene->shapes().size(), 8u);
  EXPECT_EQ(scene->emitters().size(), 1u);
  EXPECT_EQ(scene->triangle_count(), 6u * 2 + 2 * 12);
  EXPECT_EQ(scene->film.width, 256);
  EXPECT_EQ(scene->film.filter.type, FilterType::Box);
  EXPECT_EQ(scene->sampler.sample_count, 16u);
}

TEST(SceneBuilder, UnknownPluginNamesTypeAndLine) {
  const std::string e = build_error(wrap("<bsdf type=\"velvet\" id=\"x\"/>\n<shape type=\"sphere\"><ref id=\"x\"/></shape>"));
  EXPECT_NE(e.find("bad.xml:5"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown bsdf plugin 'velvet'"), std::string::npos) << e;
}

TEST(SceneBuilder, UnknownShapeAndEmitterAndIntegrator) {
  EXPECT_NE(build_error(wrap("<shape type=\"teapot\"/>")).find("unknown shape plugin 'teapot'"), std::string::npos);
  EXPECT_NE(build_error(wrap("<emitter type=\"laser\"/>")).find("unknown emitter plugin 'laser'"), std::string::npos);
  EXPECT_NE(build_error(wrap("<integrator type=\"bdpt\"/>")).find("unknown integrator plugin 'bdpt'"), std::string::npos);
}

// Mitsuba's `moment` wrapper renders its nested integrator: the same image, bit for bit, as that
// integrator named directly (a max_depth of 2 shows it is the nested one's parameters that count).
TEST(SceneBuilder, MomentRendersItsNestedIntegrator) {
  // A sphere before a wall, both diffuse, under a sky: light bounces between them, so the depth shows.
  const std::string body = R"(<emitter type="constant"/>
    <shape type="sphere"><transform name="to_world"><translate z="5"/></transform><bsdf type="diffuse"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="4"/><rotate y="1" angle="180"/><translate z="7"/></transform>
      <bsdf type="diffuse"/></shape>)";
  const auto image = [&](const std::string& integrator) {
    const auto scene = build_scene(parse_scene_description(wrap(integrator + body), "/tmp/moment.xml"));
    return render(*scene, {}).image.pixels;
  };
  const std::string path2 = R"(<integrator type="path"><integer name="max_depth" value="2"/></integrator>)";
  const auto wrapped = image("<integrator type=\"moment\">" + path2 + "</integrator>");
  EXPECT_EQ(wrapped, image(path2));
  EXPECT_NE(wrapped, image(R"(<integrator type="path"/>)"));  // the control: depth matters here
  EXPECT_NE(build_error(wrap(R"(<integrator type="moment"/>)")).find("exactly one nested integrator"), std::string::npos);
  const std::string two = build_error(wrap(R"(<integrator type="moment">
    <integrator type="path"/><integrator type="direct"/></integrator>)"));
  EXPECT_NE(two.find(":5"), std::string::npos) << two;
  EXPECT_NE(two.find("got 2"), std::string::npos) << two;
}

// A sampler and a film declared at scene level by id and referenced from the sensor, as Blender's
// exporter and Mitsuba's test scenes write them; without an id there is nothing to refer to.
TEST(SceneBuilder, SensorRefersToSceneLevelSamplerAndFilm) {
  const auto scene = build_scene(parse_scene_description(R"(<scene version="3.0.0">
  <sampler type="independent" id="s"><integer name="sample_count" value="7"/></sampler>
  <film type="hdrfilm" id="f"><integer name="width" value="12"/><integer name="height" value="6"/></film>
  <sensor type="perspective"><float name="fov" value="45"/><ref id="s"/><ref id="f"/></sensor>
</scene>)", "/tmp/declared.xml"));
  EXPECT_EQ(scene->sampler.sample_count, 7u);
  EXPECT_EQ(scene->film.width, 12);
  EXPECT_EQ(scene->film.height, 6);
  const std::string e = build_error(R"(<scene version="3.0.0">
  <sampler type="independent"/>
  <sensor type="perspective"/></scene>)");
  EXPECT_NE(e.find(":2"), std::string::npos) << e;
  EXPECT_NE(e.find("needs an id"), std::string::npos) << e;
}

TEST(SceneBuilder, UnusedParameterIsAnError) {
  const std::string e = build_error(wrap("<shape type=\"sphere\"><float name=\"radius\" value=\"1\"/><float name=\"radiuss\" value=\"2\"/></shape>"));
  EXPECT_NE(e.find("radiuss"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.xml:5"), std::string::npos) << e;
}

TEST(SceneBuilder, MissingMeshNamesFile) {
  const std::string e = build_error(wrap("<shape type=\"obj\"><string name=\"filename\" value=\"nope.obj\"/></shape>"));
  EXPECT_NE(e.find("nope.obj"), std::string::npos) << e;
}

TEST(SceneBuilder, HugeResolutionIsRefused) {
  const std::string xml = R"(<scene version="3.0.0"><sensor type="perspective">
    <film type="hdrfilm"><integer name="width" value="100000"/><integer name="height" value="100000"/></film>
    </sensor></scene>)";
  const std::string e = build_error(xml);
  EXPECT_NE(e.find("exceeds the limit"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.xml:2"), std::string::npos) << e;
}

TEST(SceneBuilder, NegativeAndZeroValuesAreRefused) {
  EXPECT_NE(build_error(wrap("<shape type=\"sphere\"><float name=\"radius\" value=\"-1\"/></shape>")).find("radius must be positive"),
            std::string::npos);
  EXPECT_NE(build_error(wrap("<integrator type=\"path\"><integer name=\"max_depth\" value=\"0\"/></integrator>")).find("max_depth"),
            std::string::npos);
  EXPECT_NE(build_error(wrap("", "<sampler type=\"independent\"><integer name=\"sample_count\" value=\"0\"/></sampler>")).find("sample_count"),
            std::string::npos);
  EXPECT_NE(build_error(wrap("", "<float name=\"fov\" value=\"190\"/>")).find("fov"), std::string::npos);
}

TEST(SceneBuilder, ReflectanceAboveOneIsRefused) {
  const std::string e = build_error(wrap("<shape type=\"sphere\"><bsdf type=\"diffuse\"><rgb name=\"reflectance\" value=\"1.5, 0.2, 0.2\"/></bsdf></shape>"));
  EXPECT_NE(e.find("reflectance"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 1]"), std::string::npos) << e;
}

TEST(SceneBuilder, NegativeEmissionIsRefused) {
  for (const std::string& emitter :
       {std::string("<emitter type=\"constant\">\n<float name=\"radiance\" value=\"-1\"/></emitter>"),
        std::string("<emitter type=\"point\">\n<spectrum name=\"intensity\" value=\"400:1, 600:-0.5, 800:1\"/></emitter>"),
        std::string("<shape type=\"sphere\"><emitter type=\"area\">\n<float name=\"radiance\" value=\"-2\"/></emitter></shape>")}) {
    const std::string e = build_error(wrap(emitter));
    EXPECT_NE(e.find("bad.xml:6"), std::string::npos) << e;
    EXPECT_NE(e.find("must be finite and non-negative over 360-830 nm"), std::string::npos) << e;
  }
}

TEST(SceneBuilder, AreaEmitterOutsideShapeIsRefused) {
  EXPECT_NE(build_error(wrap("<emitter type=\"area\"/>")).find("nested in a shape"), std::string::npos);
}

TEST(SceneBuilder, NoSensorIsRefused) {
  EXPECT_NE(build_error("<scene version=\"3.0.0\"><shape type=\"sphere\"/></scene>").find("no sensor"), std::string::npos);
}

TEST(SceneBuilder, SphereMustScaleUniformly) {
  const std::string e = build_error(wrap(R"(<shape type="sphere"><transform name="to_world"><scale x="1" y="2" z="1"/></transform></shape>)"));
  EXPECT_NE(e.find("uniformly"), std::string::npos) << e;
}

TEST(SceneBuilder, DefaultsMatchMitsuba) {
  // No integrator: path with unlimited depth; no rfilter: gaussian; no sampler: independent 4 spp.
  const auto scene = build_scene(parse_scene_description(wrap("<shape type=\"sphere\"/>"), "ok.xml"));
  EXPECT_EQ(scene->film.filter.type, FilterType::Gaussian);
  EXPECT_EQ(scene->sampler.sample_count, 4u);
  EXPECT_NE(scene->integrator->to_string().find("max_depth=-1"), std::string::npos);
}

}  // namespace
}  // namespace spectra

namespace spectra {
namespace {

// `regular` and `irregular` spectra parse their lists alike: every item must be a number.
// A film whose Mitsuba output options ask for something else than spectra writes (a float32
// OpenEXR) is refused at the option's line; options that match it load. Options that cannot
// change the image are accepted with a warning.
std::string film_with(const std::string& option) {
  return "<scene version=\"3.0.0\">\n<sensor type=\"perspective\"><film type=\"hdrfilm\">\n" + option +
         "\n<integer name=\"width\" value=\"4\"/><integer name=\"height\" value=\"4\"/></film></sensor>\n</scene>";
}

std::vector<std::string> warnings_of(const std::string& xml) {
  return build_scene(parse_scene_description(xml, "bad.xml"))->warnings;
}

TEST(SceneBuilder, FilmOutputOptionsOtherThanFloat32ExrAreRefused) {
  for (const auto& [option, parameter] : std::vector<std::pair<std::string, std::string>>{
           {R"(<string name="file_format" value="png"/>)", "file_format"},
           {R"(<string name="file_format" value="rgbe"/>)", "file_format"},
           {R"(<string name="component_format" value="float16"/>)", "component_format"},
           {R"(<string name="component_format" value="uint32"/>)", "component_format"},
           {R"(<boolean name="banner" value="true"/>)", "banner"},
           {R"(<string name="pixel_format" value="luminance"/>)", "pixel_format"}}) {
    const std::string e = build_error(film_with(option));
    EXPECT_NE(e.find("bad.xml:3: film 'hdrfilm': parameter '" + parameter + "'"), std::string::npos) << option << ": " << e;
  }
  for (const char* option : {R"(<string name="file_format" value="openexr"/>)", R"(<string name="file_format" value="exr"/>)",
                             R"(<string name="component_format" value="float32"/>)", R"(<boolean name="banner" value="false"/>)"})
    EXPECT_EQ(build_error(film_with(option)), "(no error)") << option;
  const auto rgba = warnings_of(film_with(R"(<string name="pixel_format" value="rgba"/>)"));
  ASSERT_EQ(rgba.size(), 1u);
  EXPECT_NE(rgba[0].find("bad.xml:3"), std::string::npos) << rgba[0];
  EXPECT_NE(rgba[0].find("no alpha"), std::string::npos) << rgba[0];
}

std::string sampler_with(const std::string& type, const std::string& option) {
  return "<scene version=\"3.0.0\">\n<sensor type=\"perspective\"><sampler type=\"" + type + "\">\n" + option +
         "\n</sampler><film type=\"hdrfilm\"><integer name=\"width\" value=\"4\"/><integer name=\"height\" "
         "value=\"4\"/></film></sensor>\n</scene>";
}

TEST(SceneBuilder, SamplerJitterFalseIsRefusedAndDimensionWarns) {
  for (const char* type : {"stratified", "multijitter", "orthogonal", "ldsampler", "sobol"}) {
    SCOPED_TRACE(type);
    const std::string e = build_error(sampler_with(type, R"(<boolean name="jitter" value="false"/>)"));
    EXPECT_NE(e.find("bad.xml:3:"), std::string::npos) << e;
    EXPECT_NE(e.find("parameter 'jitter'"), std::string::npos) << e;
    EXPECT_EQ(build_error(sampler_with(type, R"(<boolean name="jitter" value="true"/>)")), "(no error)");
    const auto w = warnings_of(sampler_with(type, R"(<integer name="dimension" value="8"/>)"));
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("bad.xml:3"), std::string::npos) << w[0];
    EXPECT_NE(w[0].find("'dimension' is ignored"), std::string::npos) << w[0];
  }
  // The independent sampler has neither option: both are unused parameters.
  EXPECT_NE(build_error(sampler_with("independent", R"(<boolean name="jitter" value="true"/>)")).find("unused parameter 'jitter'"),
            std::string::npos);
}

TEST(SceneBuilder, SpectrumListsRejectNonNumbers) {
  for (const std::string spectrum :
       {R"(<spectrum type="regular" name="reflectance"><string name="values" value="0.2, abc, 0.4"/></spectrum>)",
        R"(<spectrum type="irregular" name="reflectance"><string name="wavelengths" value="400, 500"/>
           <string name="values" value="0.2, 0.3x"/></spectrum>)"}) {
    const std::string e = build_error(wrap("<shape type=\"sphere\"><bsdf type=\"diffuse\">" + spectrum + "</bsdf></shape>"));
    EXPECT_NE(e.find("is not a number"), std::string::npos) << e;
    EXPECT_NE(e.find("'values'"), std::string::npos) << e;
  }
  // A well-formed regular spectrum builds.
  const std::string ok = R"(<spectrum type="regular" name="reflectance"><float name="wavelength_min" value="400"/>
      <float name="wavelength_max" value="700"/><string name="values" value="0.2, 0.5 ,0.4"/></spectrum>)";
  EXPECT_EQ(build_error(wrap("<shape type=\"sphere\"><bsdf type=\"diffuse\">" + ok + "</bsdf></shape>")), "(no error)");
}

// The horizontal field of view of a perspective sensor, read from the ray through the middle of
// the image's right edge (camera space looks down +z, identity to_world).
double horizontal_fov_degrees(const std::string& sensor_params, int width, int height) {
  const std::string xml = "<scene version=\"3.0.0\"><sensor type=\"perspective\">" + sensor_params +
                          "<film type=\"hdrfilm\"><integer name=\"width\" value=\"" + std::to_string(width) +
                          "\"/><integer name=\"height\" value=\"" + std::to_string(height) + "\"/></film></sensor></scene>";
  const auto scene = build_scene(parse_scene_description(xml, "fov.xml"));
  const Ray r = scene->camera->generate_ray(Vec2(float(width), 0.5f * height));
  return 2 * std::atan(std::fabs(r.d.x) / r.d.z) * 180 / 3.14159265358979323846;
}

// Mitsuba 3's rule (src/render/sensor.cpp, parse_fov): without fov, a focal length (default
// 50 mm) on the 36 × 24 mm frame, whose half-diagonal 21.633 mm is spread over the film's aspect
// a = width/height: fov_x = 2 atan(tan(fov_diag / 2) · a / √(1 + a²)), tan(fov_diag / 2) =
// 21.633 / f. Mitsuba 3.9.1 reports x_fov 38.1848° for 4:3 and 29.1055° for 3:4 at 50 mm, and
// 52.6225° for 4:3 at 35 mm.
double mitsuba_fov_x(double focal_mm, double aspect) {
  const double tan_half_diag = std::hypot(36.0, 24.0) / (2 * focal_mm);
  return 2 * std::atan(tan_half_diag * aspect / std::sqrt(1 + aspect * aspect)) * 180 / 3.14159265358979323846;
}

TEST(PerspectiveSensor, DefaultFieldOfViewIsMitsubas50mmLensOnTheFilmsAspect) {
  for (const auto& [w, h] : {std::pair{256, 192}, std::pair{192, 256}, std::pair{64, 64}, std::pair{300, 100}}) {
    const double expected = mitsuba_fov_x(50, double(w) / h);
    EXPECT_NEAR(horizontal_fov_degrees("", w, h), expected, 1e-3) << w << "x" << h;
    EXPECT_NEAR(horizontal_fov_degrees("<string name=\"focal_length\" value=\"50mm\"/>", w, h), expected, 1e-3);
  }
  EXPECT_NEAR(mitsuba_fov_x(50, 4.0 / 3), 38.1848, 1e-4);  // Mitsuba 3.9.1's x_fov
  EXPECT_NEAR(mitsuba_fov_x(50, 3.0 / 4), 29.1055, 1e-4);
  EXPECT_NEAR(horizontal_fov_degrees("<string name=\"focal_length\" value=\"35mm\"/>", 64, 48), 52.6225, 1e-3);
  EXPECT_NEAR(horizontal_fov_degrees("<string name=\"focal_length\" value=\" 35 mm\"/>", 64, 48), 52.6225, 1e-3);
  EXPECT_NEAR(horizontal_fov_degrees("<string name=\"focal_length\" value=\"35\"/>", 64, 48), 52.6225, 1e-3);
  // An explicit fov still wins, along its axis.
  EXPECT_NEAR(horizontal_fov_degrees("<float name=\"fov\" value=\"40\"/>", 64, 48), 40, 1e-3);
}

TEST(PerspectiveSensor, FocalLengthErrorsAsMitsuba) {
  const auto sensor = [](const std::string& params) {
    return build_error("<scene version=\"3.0.0\">\n<sensor type=\"perspective\">\n" + params +
                       "<film type=\"hdrfilm\"><integer name=\"width\" value=\"8\"/><integer name=\"height\" value=\"8\"/></film>"
                       "</sensor></scene>");
  };
  const std::string both = sensor("<float name=\"fov\" value=\"40\"/><string name=\"focal_length\" value=\"35mm\"/>");
  EXPECT_NE(both.find("bad.xml:3"), std::string::npos) << both;
  EXPECT_NE(both.find("focal_length"), std::string::npos) << both;
  for (const char* bad : {"35cm", "abc", "-20mm", "0mm"}) {
    const std::string e = sensor(std::string("<string name=\"focal_length\" value=\"") + bad + "\"/>");
    EXPECT_NE(e.find("focal_length"), std::string::npos) << e;
    EXPECT_NE(e.find("<x>mm"), std::string::npos) << e;
  }
  const std::string axis = sensor("<string name=\"fov_axis\" value=\"y\"/>");
  EXPECT_NE(axis.find("fov_axis"), std::string::npos) << axis;
  EXPECT_NE(axis.find("bad.xml:3"), std::string::npos) << axis;
}

}  // namespace
}  // namespace spectra
