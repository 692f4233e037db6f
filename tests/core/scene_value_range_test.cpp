// Values that parse as numbers but that the renderer cannot represent or would misread: a
// nonzero size that underflows single precision, a scene version newer than the loader knows,
// integers beyond the range of the parameter they set, emitter values whose products overflow.
// Each must be refused with file:line, the parameter and the reason.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>

#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"
#include "error_of.h"

namespace spectra {
namespace {

const std::string kVirtual = SPECTRA_TEST_DATA_DIR "/scenes/virtual.xml";

std::string error_of(const std::function<void()>& f) { return test::error_of<SceneError>(f); }

SceneDescription parse(const std::string& body, const std::string& version = "3.0.0") {
  return parse_scene_description("<scene version=\"" + version + "\">\n" + body + "\n</scene>\n",
                                 kVirtual);
}

std::string parse_error(const std::string& body, const std::string& version = "3.0.0") {
  return error_of([&] { parse(body, version); });
}

std::string build_error(const std::string& body) {
  return error_of([&] { build_scene(parse(body)); });
}

#define EXPECT_ERROR_HAS(message, needle)                                       \
  do {                                                                          \
    const std::string m_ = (message);                                           \
    EXPECT_NE(m_.find(needle), std::string::npos) << "message: '" << m_ << "'"; \
  } while (0)

TEST(SceneValueRange, NonzeroValuesThatUnderflowFloatAreRefused) {
  const std::string m =
      parse_error("<shape type=\"sphere\"><float name=\"radius\" value=\"4e-324\"/></shape>");
  EXPECT_ERROR_HAS(m, "virtual.xml:2: float 'radius': value '4e-324' underflows single precision");
  EXPECT_ERROR_HAS(parse_error("<shape type=\"sphere\"><float name=\"radius\" value=\"1e-39\"/>"
                               "</shape>"),
                   "underflows");
  // Zero itself and the smallest normal float still read.
  EXPECT_EQ(parse_error("<shape type=\"sphere\"><float name=\"radius\" value=\"0\"/></shape>"), "");
  EXPECT_EQ(parse_error("<shape type=\"sphere\"><float name=\"radius\" value=\"1.2e-38\"/></shape>"),
            "");
}

TEST(SceneValueRange, ScenesNewerThanVersion3AreRefused) {
  EXPECT_ERROR_HAS(parse_error("", "99.0.0"),
                   "virtual.xml:1: attribute 'version': scene version 99.0.0 is newer");
  EXPECT_ERROR_HAS(parse_error("", "4.0"), "is newer");
  // Every version the third-party scenes use (0.5.0, 1.0, 2.0.0, 2.1.0, 3.0.0) still loads.
  for (const char* v : {"0.5.0", "1.0", "2.0.0", "2.1.0", "3.0.0", "3.9.1"})
    EXPECT_EQ(parse_error("", v), "") << v;
}

// A camera and a sphere, so that the builder reaches the sampler, integrator and emitters.
std::string with_camera(const std::string& body) {
  return "<sensor type=\"perspective\"><film type=\"hdrfilm\"><integer name=\"width\" value=\"4\"/>"
         "<integer name=\"height\" value=\"4\"/></film>" + body + "</sensor>";
}

TEST(SceneValueRange, NegativeSeedIsRefused) {
  const auto sampler = [](const std::string& seed) {
    return with_camera("\n<sampler type=\"independent\"><integer name=\"seed\" value=\"" + seed +
                       "\"/></sampler>");
  };
  // It wrapped to 2^64 - 1.
  EXPECT_ERROR_HAS(build_error(sampler("-1")),
                   "virtual.xml:3: sampler 'independent': parameter 'seed': must be >= 0, got -1");
  EXPECT_EQ(build_error(sampler("0")), "");
  EXPECT_EQ(build_error(sampler("9007199254740992")), "");  // 2^53, the largest integer read
}

TEST(SceneValueRange, PathDepthsBeyondIntAreRefusedNotClamped) {
  const auto path = [](const std::string& name, const std::string& value) {
    return with_camera("") + "\n<integrator type=\"path\"><integer name=\"" + name + "\" value=\"" +
           value + "\"/></integrator>";
  };
  // 2^31 was silently clamped to 2^20.
  EXPECT_ERROR_HAS(build_error(path("max_depth", "2147483648")),
                   "virtual.xml:3: integrator 'path': parameter 'max_depth': must be -1 (unlimited) or "
                   "lie in [1, 2147483647], got 2147483648");
  EXPECT_ERROR_HAS(build_error(path("rr_depth", "2147483648")),
                   "parameter 'rr_depth': must lie in [1, 2147483647], got 2147483648");
  for (const char* ok : {"-1", "1", "2147483647"}) EXPECT_EQ(build_error(path("max_depth", ok)), "") << ok;
  EXPECT_EQ(build_error(path("rr_depth", "2147483647")), "");
}

TEST(SceneValueRange, EmitterValuesWhoseProductsOverflowAreRefused) {
  const auto area = [](const std::string& radiance) {
    return with_camera("") + "\n<shape type=\"sphere\"><emitter type=\"area\">" + radiance +
           "</emitter></shape>";
  };
  // Radiance 3e38 rendered 281 NaN/Inf samples with exit 0. A float radiance is D65 of that
  // luminance (as Mitsuba), 0.4716 of it at 360 nm.
  const std::string m = build_error(area("<float name=\"radiance\" value=\"3e38\"/>"));
  EXPECT_ERROR_HAS(m, "virtual.xml:3: emitter 'area'");
  EXPECT_ERROR_HAS(m, "parameter 'radiance': an emitted spectrum must be finite and non-negative "
                      "over 360-830 nm, and at most 1e+20 (its products would overflow single "
                      "precision), got 1.41485e+38 at 360 nm");
  EXPECT_ERROR_HAS(build_error(area("<spectrum name=\"radiance\" value=\"3e38\"/>")), "got 3e+38 at 360 nm");
  EXPECT_ERROR_HAS(build_error(area("<rgb name=\"radiance\" value=\"1e30, 1, 1\"/>")), "at most 1e+20");
  EXPECT_ERROR_HAS(build_error(with_camera("") + "\n<emitter type=\"point\"><spectrum name=\"intensity\" "
                                                 "value=\"500:1e25, 600:1\"/></emitter>"),
                   "parameter 'intensity'");
  EXPECT_ERROR_HAS(build_error(with_camera("") + "\n<emitter type=\"constant\"><spectrum name=\"radiance\" "
                                                 "type=\"d65\"><float name=\"scale\" value=\"1e30\"/>"
                                                 "</spectrum></emitter>"),
                   "at most 1e+20");
  // Bright but representable values still build: a 10^6 K blackbody is ~5e15.
  EXPECT_EQ(build_error(area("<float name=\"radiance\" value=\"1e19\"/>")), "");
  EXPECT_EQ(build_error(area("<spectrum name=\"radiance\" type=\"blackbody\"><float name=\"temperature\" "
                             "value=\"1000000\"/></spectrum>")),
            "");
}

}  // namespace
}  // namespace spectra
