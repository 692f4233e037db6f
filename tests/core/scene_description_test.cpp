// Tests for the Mitsuba 3 XML loader (spectra/scene/scene_description.h). Expected values come from
// the scene text itself and from hand-derived matrices (rotation matrices written out from the
// axis-angle formula), never from the loader.
#include "spectra/scene/scene_description.h"
#include "scene/scene_paths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "error_of.h"
#include "shared_data.h"
#include "temp_folder.h"

namespace spectra {
namespace {

const std::string kData = SPECTRA_TEST_DATA_DIR "/scenes";
const std::string kVirtual = kData + "/virtual.xml";  // in-memory scenes "live" next to the data

std::string error_of(const std::function<void()>& f) { return test::error_of<SceneError>(f); }

std::string parse_error(const std::string& xml, const std::map<std::string, std::string>& ov = {}) {
  return error_of([&] { parse_scene_description(xml, kVirtual, ov); });
}

SceneDescription parse(const std::string& body, const std::map<std::string, std::string>& ov = {}) {
  return parse_scene_description("<scene version=\"3.0.0\">\n" + body + "\n</scene>\n", kVirtual,
                                 ov);
}

#define EXPECT_ERROR_HAS(message, needle)                                     \
  do {                                                                        \
    const std::string m_ = (message);                                         \
    EXPECT_NE(m_.find(needle), std::string::npos) << "message: '" << m_ << "'"; \
  } while (0)

void expect_matrix(const Transform& t, const double (&expected)[4][4], double tol = 1e-6) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(t.matrix()[i][j], expected[i][j], tol) << "entry (" << i << "," << j << ") of "
                                                         << t.to_string();
}

// ---- the anchor Cornell box ---------------------------------------------------------------

class CboxTest : public ::testing::Test {
 protected:
  void SetUp() override { desc = load_scene_description(SPECTRA_SCENES_DIR "/cbox.xml"); }
  std::shared_ptr<SceneNode> shape_with_id(const std::string& id) {
    for (const auto& s : desc.root->children_of("shape"))
      if (s->id == id) return s;
    return nullptr;
  }
  SceneDescription desc;
};

TEST_F(CboxTest, PropertyValues) {
  const auto integrators = desc.root->children_of("integrator");
  ASSERT_EQ(integrators.size(), 1u);
  EXPECT_EQ(integrators[0]->type, "path");
  EXPECT_EQ(integrators[0]->get_int("max_depth", -1), 8);

  const auto sensors = desc.root->children_of("sensor");
  ASSERT_EQ(sensors.size(), 1u);
  const SceneNode& sensor = *sensors[0];
  EXPECT_EQ(sensor.type, "perspective");
  EXPECT_DOUBLE_EQ(sensor.get_float("fov"), 40.0);
  EXPECT_EQ(sensor.get_string("fov_axis", ""), "x");
  EXPECT_DOUBLE_EQ(sensor.get_float("near_clip", 0), 0.01);
  // lookat origin (0,0,3.9) → target 0, up +y: forward (0,0,-1), left = up × forward = (-1,0,0).
  const double camera[4][4] = {{-1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, -1, 3.9}, {0, 0, 0, 1}};
  expect_matrix(sensor.get_transform("to_world"), camera);

  const auto sampler = sensor.children_of("sampler");
  ASSERT_EQ(sampler.size(), 1u);
  EXPECT_EQ(sampler[0]->get_int("sample_count", 0), 16);  // <default name="spp" value="16"/>
  const auto film = sensor.children_of("film");
  ASSERT_EQ(film.size(), 1u);
  EXPECT_EQ(film[0]->get_int("width", 0), 256);
  EXPECT_EQ(film[0]->children_of("rfilter").at(0)->type, "box");
  ASSERT_EQ(desc.parameters.size(), 1u);
  EXPECT_EQ(desc.parameters[0], (std::pair<std::string, std::string>("spp", "16")));
  EXPECT_TRUE(desc.warnings.empty());

  const auto light = shape_with_id("light");
  ASSERT_TRUE(light);
  const auto emitters = light->children_of("emitter");
  ASSERT_EQ(emitters.size(), 1u);
  const Property* radiance = emitters[0]->find("radiance");
  ASSERT_TRUE(radiance);
  EXPECT_EQ(radiance->type, PropertyType::Rgb);
  EXPECT_FLOAT_EQ(radiance->vec.x, 17.0f);
  EXPECT_FLOAT_EQ(radiance->vec.y, 12.0f);
  EXPECT_FLOAT_EQ(radiance->vec.z, 4.0f);
  EXPECT_EQ(light->describe(), "shape 'rectangle' (id 'light')");
  EXPECT_EQ(light->loc.line, 110);  // <shape type="rectangle" id="light"> in cbox.xml
  EXPECT_NE(light->loc.file.find("cbox.xml"), std::string::npos);
}

TEST_F(CboxTest, TransformsComposeInWrittenOrder) {
  // Floor: rotate x by -90°, then translate y -1. R_x(θ) = [[1,0,0],[0,c,-s],[0,s,c]] with
  // c = 0, s = -1; the translation is added after: M = T · R.
  const double floor[4][4] = {{1, 0, 0, 0}, {0, 0, 1, -1}, {0, -1, 0, 0}, {0, 0, 0, 1}};
  const auto fl = shape_with_id("floor");
  ASSERT_TRUE(fl);
  const Transform floor_t = fl->get_transform("to_world");
  expect_matrix(floor_t, floor);
  // The rectangle's normal +z must face into the room (+y).
  const Vec3 n = floor_t.apply_vector(Vec3(0, 0, 1));
  EXPECT_NEAR(n.y, 1.0f, 1e-6f);

  // Light: scale (0.235, 0.19, 1), rotate x by +90° (c = 0, s = 1), translate y 0.99:
  // M = T · R · S.
  const double light[4][4] = {
      {0.235, 0, 0, 0}, {0, 0, -1, 0.99}, {0, 0.19, 0, 0}, {0, 0, 0, 1}};
  expect_matrix(shape_with_id("light")->get_transform("to_world"), light);

  // Short box: scale 0.3, rotate y by -18°, translate (0.35, -0.7, 0.3).
  // R_y(θ) = [[c,0,s],[0,1,0],[-s,0,c]], c = cos 18°, s = sin(-18°).
  const double c = std::cos(18.0 * M_PI / 180.0), s = -std::sin(18.0 * M_PI / 180.0);
  const double box[4][4] = {{0.3 * c, 0, 0.3 * s, 0.35},
                            {0, 0.3, 0, -0.7},
                            {-0.3 * s, 0, 0.3 * c, 0.3},
                            {0, 0, 0, 1}};
  expect_matrix(shape_with_id("shortbox")->get_transform("to_world"), box);
}

TEST_F(CboxTest, RefsShareTheDeclaredNode) {
  std::map<std::string, std::shared_ptr<SceneNode>> bsdfs;
  for (const auto& b : desc.root->children_of("bsdf")) bsdfs[b->id] = b;
  ASSERT_EQ(bsdfs.size(), 4u);
  const std::pair<const char*, const char*> expected[] = {
      {"floor", "white"}, {"ceiling", "white"}, {"back", "white"},     {"left", "red"},
      {"right", "green"}, {"shortbox", "white"}, {"tallbox", "white"}, {"light", "black"}};
  for (const auto& [shape_id, bsdf_id] : expected) {
    const auto shape = shape_with_id(shape_id);
    ASSERT_TRUE(shape) << shape_id;
    const auto b = shape->children_of("bsdf");
    ASSERT_EQ(b.size(), 1u) << shape_id;
    EXPECT_EQ(b[0].get(), bsdfs[bsdf_id].get()) << shape_id;  // the same node, not a copy
  }
  const Property* red = bsdfs["red"]->find("reflectance");
  ASSERT_TRUE(red);
  EXPECT_FLOAT_EQ(red->vec.y, 0.065f);
}

TEST_F(CboxTest, OverrideReplacesDefault) {
  const auto d = load_scene_description(SPECTRA_SCENES_DIR "/cbox.xml", {{"spp", "4"}});
  const auto sampler = d.root->children_of("sensor").at(0)->children_of("sampler").at(0);
  EXPECT_EQ(sampler->get_int("sample_count", 0), 4);
  ASSERT_EQ(d.parameters.size(), 1u);
  EXPECT_EQ(d.parameters[0].second, "4");
}

TEST_F(CboxTest, CheckAllUsedNamesTheFirstUnreadThing) {
  // Nothing read: the first child of the scene (the integrator, line 9) is reported.
  EXPECT_ERROR_HAS(error_of([&] { desc.root->check_all_used(); }),
                   "cbox.xml:9: unused integrator 'path' in scene");
  // Read the integrator but not its max_depth (line 10).
  desc.root->children_of("integrator");
  EXPECT_ERROR_HAS(error_of([&] { desc.root->check_all_used(); }),
                   "cbox.xml:10: unused parameter 'max_depth' in integrator 'path'");
}

// ---- good in-memory scenes ----------------------------------------------------------------

TEST(SceneDescription, PropertyKinds) {
  const auto d = parse(R"(
    <shape type="sphere">
        <float name="radius" value="+2.5e-1"/>
        <integer name="count" value="-7"/>
        <boolean name="flip" value="TRUE"/>
        <string name="label" value=" a b "/>
        <point name="center" x="1" y="2" z="3"/>
        <point name="p2" value="4, 5 6"/>
        <vector name="v" value="0.5"/>
        <rgb name="c1" value="0.25"/>
        <color name="c2" value="0.1 0.2 0.3"/>
        <spectrum name="s_uniform" value="0.5"/>
        <spectrum name="s_pairs" value="400:0.1, 500:0.2,600:0.4"/>
    </shape>)");
  const SceneNode& s = *d.root->children.at(0);
  EXPECT_DOUBLE_EQ(s.get_float("radius"), 0.25);
  EXPECT_EQ(s.get_int("count", 0), -7);
  EXPECT_DOUBLE_EQ(s.get_float("count", 0), -7.0);  // an integer reads as a float too
  EXPECT_TRUE(s.get_bool("flip", false));
  EXPECT_EQ(s.get_string("label"), " a b ");
  const Vec3 c = s.get_point("center", Vec3());
  EXPECT_EQ(c.x, 1.0f);
  EXPECT_EQ(c.y, 2.0f);
  EXPECT_EQ(c.z, 3.0f);
  EXPECT_EQ(s.get_point("p2", Vec3()).z, 6.0f);
  const Vec3 v = s.get_point("v", Vec3());
  EXPECT_EQ(v.x, 0.5f);
  EXPECT_EQ(v.z, 0.5f);
  EXPECT_EQ(s.find("c1")->vec.y, 0.25f);
  EXPECT_EQ(s.find("c2")->type, PropertyType::Rgb);
  EXPECT_FLOAT_EQ(s.find("c2")->vec.z, 0.3f);
  const Property* u = s.find("s_uniform");
  EXPECT_TRUE(u->wavelengths_nm.empty());
  ASSERT_EQ(u->values.size(), 1u);
  EXPECT_EQ(u->values[0], 0.5);
  const Property* pairs = s.find("s_pairs");
  EXPECT_EQ(pairs->wavelengths_nm, (std::vector<double>{400, 500, 600}));
  EXPECT_EQ(pairs->values, (std::vector<double>{0.1, 0.2, 0.4}));
  d.root->children.at(0)->used = true;
  EXPECT_NO_THROW(d.root->check_all_used());
  EXPECT_EQ(s.loc.line, 3);  // line 1 is <scene>, line 2 is blank
}

TEST(SceneDescription, TransformOperations) {
  const auto d = parse(R"(
    <shape type="rectangle">
        <transform name="a"><scale value="2"/><translate value="1, 2, 3"/></transform>
        <transform name="b"><rotate value="0, 0, 1" angle="90"/></transform>
        <transform name="c"><matrix value="0 -1 0  1 0 0  0 0 1"/></transform>
        <transform name="d"><matrix value="1 0 0 5  0 1 0 6  0 0 1 7  0 0 0 1"/>
                            <scale x="2"/></transform>
    </shape>)");
  const SceneNode& s = *d.root->children.at(0);
  const double a[4][4] = {{2, 0, 0, 1}, {0, 2, 0, 2}, {0, 0, 2, 3}, {0, 0, 0, 1}};
  expect_matrix(s.get_transform("a"), a);
  // 90° about +z: x → y, y → -x.
  const double b[4][4] = {{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  expect_matrix(s.get_transform("b"), b);
  expect_matrix(s.get_transform("c"), b);  // the same rotation as a 3x3 row-major matrix
  // scale written after the matrix applies after it: S · M scales the translation too.
  const double dd[4][4] = {{2, 0, 0, 10}, {0, 1, 0, 6}, {0, 0, 1, 7}, {0, 0, 0, 1}};
  expect_matrix(s.get_transform("d"), dd);
  EXPECT_TRUE(s.get_transform("missing").is_identity());
}

TEST(SceneDescription, DefaultsSubstituteEverywhere) {
  const auto d = parse(R"(
    <default name="integrator" value="direct"/>
    <default name="x" value="1"/>
    <default name="y" value="2"/>
    <default name="spp" value="8"/>
    <default name="spp_scale" value="3"/>
    <integrator type="$integrator">
        <string name="pair" value="$x,$y"/>
        <integer name="n" value="$spp_scale"/>
        <string name="suffix" value="$spp_"/>
        <point name="p" value="$x, $y, $x"/>
    </integrator>)",
                       {{"y", "5"}});
  const SceneNode& i = *d.root->children.at(0);
  EXPECT_EQ(i.type, "direct");
  EXPECT_EQ(i.get_string("pair"), "1,5");
  EXPECT_EQ(i.get_int("n", 0), 3);  // the longest matching name wins ("spp_scale", not "spp")
  EXPECT_EQ(i.get_string("suffix"), "8_");
  EXPECT_EQ(i.get_point("p", Vec3()).y, 5.0f);
  const std::vector<std::pair<std::string, std::string>> params = {
      {"integrator", "direct"}, {"x", "1"}, {"y", "5"}, {"spp", "8"}, {"spp_scale", "3"}};
  EXPECT_EQ(d.parameters, params);
}

TEST(SceneDescription, OverrideUsedWithoutDefault) {
  const auto d = parse(R"(<integrator type="$kind"/>)", {{"kind", "path"}});
  EXPECT_EQ(d.root->children.at(0)->type, "path");
  ASSERT_EQ(d.parameters.size(), 1u);
  EXPECT_EQ(d.parameters[0].first, "kind");
}

TEST(SceneDescription, ForwardAndBackwardRefsWithNames) {
  const auto d = parse(R"(
    <texture type="checkerboard" id="checks"/>
    <bsdf type="diffuse" id="plane"><ref name="reflectance" id="checks"/></bsdf>
    <shape type="rectangle"><ref name="bsdf" id="plane"/><ref id="later"/></shape>
    <bsdf type="conductor" id="later"/>
    <alias id="plane" as="plane2"/>
    <shape type="disk"><ref id="plane2"/></shape>)");
  const auto shapes = d.root->children_of("shape");
  ASSERT_EQ(shapes.size(), 2u);
  const auto b = shapes[0]->child_named("bsdf");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->id, "plane");
  EXPECT_EQ(b->child_named("reflectance")->type, "checkerboard");
  EXPECT_EQ(shapes[0]->children.at(1)->id, "later");
  EXPECT_EQ(shapes[1]->children.at(0).get(), b.get());
  EXPECT_EQ(shapes[0]->child_named("nope"), nullptr);
}

TEST(SceneDescription, IncludesSpliceAndResolveAgainstTheMainFolder) {
  const auto d = load_scene_description(kData + "/include_main.xml");
  const auto shapes = d.root->children_of("shape");
  ASSERT_EQ(shapes.size(), 1u);
  const SceneNode& mesh = *shapes[0];
  EXPECT_EQ(mesh.id, "mesh");
  EXPECT_NE(mesh.loc.file.find("fragments/shape.xml"), std::string::npos) << mesh.loc.file;
  EXPECT_EQ(mesh.loc.line, 1);
  EXPECT_DOUBLE_EQ(mesh.get_float("radius"), 0.5);
  EXPECT_EQ(mesh.child_named("bsdf")->id, "late_red");
  const std::string path = mesh.get_path("filename");
  EXPECT_EQ(std::filesystem::path(path),
            std::filesystem::path(kData + "/meshes/dummy.obj").lexically_normal());
  // Spectrum file from the included fragment, also relative to the main scene's folder.
  std::shared_ptr<SceneNode> grey;
  for (const auto& b : d.root->children_of("bsdf"))
    if (b->id == "grey") grey = b;
  ASSERT_TRUE(grey);
  const Property* r = grey->find("reflectance");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->wavelengths_nm, (std::vector<double>{400, 550, 700}));
  EXPECT_EQ(r->values, (std::vector<double>{0.25, 0.5, 0.75}));
}

TEST(SceneDescription, LegacyCamelCaseIsUpgraded) {
  const auto d = parse_scene_description(R"(<?xml version="1.0"?>
<scene version="0.5.0">
    <integrator type="path"><integer name="maxDepth" value="5"/></integrator>
    <sensor type="perspective">
        <string name="fovAxis" value="smaller"/>
        <transform name="toWorld"><lookAt origin="0,0,5" target="0,0,0" up="0,1,0"/></transform>
        <sampler type="independent"><integer name="sampleCount" value="4"/></sampler>
    </sensor>
    <bsdf type="dielectric" id="glass"><float name="intIOR" value="1.5"/></bsdf>
    <bsdf type="diffuse" id="d"><rgb name="diffuseReflectance" value="0.5"/></bsdf>
    <texture type="bitmap" id="t"><float name="uoffset" value="0.5"/></texture>
</scene>)",
                                         kVirtual);
  const auto& root = *d.root;
  EXPECT_EQ(root.children_of("integrator")[0]->get_int("max_depth", 0), 5);
  const auto sensor = root.children_of("sensor")[0];
  EXPECT_EQ(sensor->get_string("fov_axis", ""), "smaller");
  const double camera[4][4] = {{-1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, -1, 5}, {0, 0, 0, 1}};
  expect_matrix(sensor->get_transform("to_world"), camera);
  EXPECT_EQ(sensor->children_of("sampler")[0]->get_int("sample_count", 0), 4);
  std::map<std::string, std::shared_ptr<SceneNode>> by_id;
  for (const auto& c : root.children) by_id[c->id] = c;
  EXPECT_TRUE(by_id["glass"]->has("int_ior"));
  EXPECT_TRUE(by_id["d"]->has("reflectance"));  // Mitsuba 3's rename for diffuse
  EXPECT_TRUE(by_id["t"]->has("uoffset"));      // no camelCase: passes through
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_ERROR_HAS(d.warnings[0], "virtual.xml:2: scene version 0.5.0");
  // Version 2 scenes are not touched.
  const auto v2 = parse_scene_description(
      "<scene version=\"2.0.0\"><integrator type=\"path\"><integer name=\"maxDepth\" "
      "value=\"1\"/></integrator></scene>",
      kVirtual);
  EXPECT_TRUE(v2.root->children[0]->has("maxDepth"));
}

TEST(SceneDescription, CheckAllUsed) {
  auto d = parse(R"(
    <sensor type="perspective">
        <float name="fov" value="30"/>
        <string name="fov_axsi" value="x"/>
        <film type="hdrfilm"/>
    </sensor>)");
  const auto sensor = d.root->children_of("sensor").at(0);
  sensor->get_float("fov");
  EXPECT_ERROR_HAS(error_of([&] { d.root->check_all_used(); }),
                   "virtual.xml:5: unused parameter 'fov_axsi' in sensor 'perspective'");
  sensor->get_string("fov_axis", "x");  // the right name does not consume the misspelt one
  EXPECT_ERROR_HAS(error_of([&] { d.root->check_all_used(); }), "fov_axsi");
  sensor->find("fov_axsi");
  EXPECT_ERROR_HAS(error_of([&] { d.root->check_all_used(); }),
                   "virtual.xml:6: unused film 'hdrfilm' in sensor 'perspective'");
  sensor->children_of("film");
  EXPECT_EQ(error_of([&] { d.root->check_all_used(); }), "");
  // has() alone does not count as a read.
  auto e = parse(R"(<shape type="sphere"><float name="radius" value="1"/></shape>)");
  e.root->children_of("shape")[0]->has("radius");
  EXPECT_ERROR_HAS(error_of([&] { e.root->check_all_used(); }), "unused parameter 'radius'");
}

TEST(SceneDescription, PathsInsideAResourceFolder) {
  // mitsuba-data's hello.xml layout: <path value="../common"/> from scenes/ adds a sibling
  // folder, and the mesh is found there when the allowed folder (the sandbox) contains it.
  const std::string dir = SPECTRA_SHARED_DIR "/thirdparty-scenes/mi_hello";
  if (test::shared_data_missing(dir)) GTEST_SKIP() << "no " << dir << " (the project's ../shared)";
  const std::string teapot =
      std::filesystem::path(dir + "/common/meshes/teapot.ply").lexically_normal().string();
  const auto d = load_scene_description(dir + "/scenes/hello.xml", {}, dir);
  EXPECT_EQ(d.root->children_of("shape").at(0)->get_path("filename"), scene::resolved(teapot));
  // Without a sandbox the allowed folder is the scene's own: the scene parses (so that
  // referenced_files() can name the file) but the mesh outside it is refused.
  const auto own = load_scene_description(dir + "/scenes/hello.xml");
  EXPECT_ERROR_HAS(error_of([&] { own.root->children_of("shape").at(0)->get_path("filename"); }),
                   "hello.xml:31: parameter 'filename' of shape 'ply': 'meshes/teapot.ply' resolves to '" +
                       scene::resolved(teapot) + "', which lies outside the allowed folder '" +
                       scene::resolved(dir + "/scenes") + "'");
  // Sandboxed to the scene's own folder, the <path> climbing out of it is refused at once.
  EXPECT_ERROR_HAS(error_of([&] { load_scene_description(dir + "/scenes/hello.xml", {},
                                                         dir + "/scenes"); }),
                   "hello.xml:2: element 'path': '../common' resolves to");
}

TEST(SceneDescription, SandboxMustContainTheScene) {
  EXPECT_ERROR_HAS(error_of([&] {
                     load_scene_description(kData + "/include_main.xml", {},
                                            kData + "/fragments");
                   }),
                   "lies outside the allowed folder");
  EXPECT_NO_THROW(load_scene_description(kData + "/include_main.xml", {}, kData));
}

// ---- bad input ----------------------------------------------------------------------------

TEST(SceneDescriptionErrors, MalformedXmlNamesTheLine) {
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\">\n<shape type=\"sphere\">\n"
                               "<float name=\"r\" value=\"1\">\n</shape>\n</scene>\n"),
                   "virtual.xml:4: malformed XML: Start-end tags mismatch");
  // Line numbers survive CRLF line ends.
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\">\r\n\r\n<shape type=\"a\" x=\"1\"/>\r\n"
                               "</scene>"),
                   "virtual.xml:3: element 'shape': unexpected attribute 'x'");
  const std::string inc = error_of([] { load_scene_description(kData + "/include_broken.xml"); });
  EXPECT_ERROR_HAS(inc, "fragments/broken.xml:5: malformed XML");
  EXPECT_ERROR_HAS(inc, "included from");
  EXPECT_ERROR_HAS(parse_error(""), "virtual.xml:1: malformed XML: No document element found");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"/><scene version=\"3.0.0\"/>"),
                   "second root element");
  EXPECT_ERROR_HAS(parse_error("<shape type=\"sphere\"/>"), "must start with <scene>");
  EXPECT_ERROR_HAS(parse_error("<scene/>"), "missing attribute 'version'");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"three\"/>"), "'three' is not a version");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\">hello</scene>"),
                   "virtual.xml:1: element 'scene': unexpected text 'hello'");
}

TEST(SceneDescriptionErrors, UnknownElementsAndAttributes) {
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\">\n<shape type=\"sphere\">\n"
                               "<floot name=\"radius\" value=\"1\"/></shape></scene>"),
                   "virtual.xml:3: element 'floot': unknown element");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><shape id=\"x\"/></scene>"),
                   "element 'shape': missing attribute 'type'");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><shape type=\"a\"><float "
                               "name=\"r\"/></shape></scene>"),
                   "float 'r': missing attribute 'value'");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><shape type=\"a\"><float "
                               "value=\"1\"/></shape></scene>"),
                   "element 'float': missing attribute 'name'");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><shape type=\"a\"><rotate "
                               "x=\"1\" angle=\"1\"/></shape></scene>"),
                   "element 'rotate': transform operations belong inside a <transform>");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><shape type=\"a\"><transform "
                               "name=\"t\"><float name=\"x\" value=\"1\"/></transform></shape>"
                               "</scene>"),
                   "element 'float' in transform 't'");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><shape type=\"a\"><float name=\"r\" "
                               "value=\"1\"><rgb name=\"c\" value=\"1\"/></float></shape></scene>"),
                   "float 'r' cannot contain elements");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><shape type=\"a\"><float name=\"r\" "
                               "value=\"1\"/><float name=\"r\" value=\"2\"/></shape></scene>"),
                   "parameter 'r' of shape 'a': given twice");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><ref id=\"a\"/></scene>"),
                   "a <ref> belongs inside the object");
}

TEST(SceneDescriptionErrors, StrictNumbers) {
  const auto bad = [](const std::string& tag, const std::string& value) {
    return parse_error("<scene version=\"3.0.0\">\n<shape type=\"sphere\">\n<" + tag +
                       " name=\"radius\" value=\"" + value + "\"/>\n</shape></scene>");
  };
  EXPECT_ERROR_HAS(bad("float", "1.5abc"),
                   "virtual.xml:3: float 'radius': value '1.5abc' is not a number");
  EXPECT_ERROR_HAS(bad("float", ""), "float 'radius': value '' is empty");
  EXPECT_ERROR_HAS(bad("float", "nan"), "value 'nan' is NaN");
  EXPECT_ERROR_HAS(bad("float", "NaN"), "is NaN");
  EXPECT_ERROR_HAS(bad("float", "inf"), "is infinite");
  EXPECT_ERROR_HAS(bad("float", "-infinity"), "is infinite");
  EXPECT_ERROR_HAS(bad("float", "1e999"), "out of the range");
  // Finite in double but infinite in the float the renderer keeps it in.
  EXPECT_ERROR_HAS(bad("float", "1e308"), "value '1e308' is beyond single precision");
  EXPECT_ERROR_HAS(bad("float", "-3.5e38"), "is beyond single precision");
  EXPECT_ERROR_HAS(bad("rgb", "0.5, 1e39, 0.5"), "is beyond single precision");
  EXPECT_ERROR_HAS(bad("float", "0x10"), "is not a number");
  EXPECT_ERROR_HAS(bad("float", "1,5"), "is not a number");
  EXPECT_ERROR_HAS(bad("integer", "1.5"), "integer 'radius': value '1.5' is not an integer");
  EXPECT_ERROR_HAS(bad("integer", "99999999999999999999"), "out of range");
  EXPECT_ERROR_HAS(bad("boolean", "yes"), "boolean 'radius': value 'yes' must be true or false");
  EXPECT_ERROR_HAS(bad("rgb", "1, 2"), "rgb 'radius': '1, 2' must have 1 or 3 values");
  EXPECT_ERROR_HAS(bad("rgb", "1, nan, 2"), "is NaN");
  EXPECT_ERROR_HAS(bad("point", "1 2 3 4"), "must have 1 or 3 values");
  EXPECT_ERROR_HAS(bad("spectrum", "400:0.1, 500"), "'500' is not a wavelength:value pair");
  EXPECT_ERROR_HAS(bad("spectrum", "500:0.1, 400:0.2"), "wavelengths must increase");
  EXPECT_ERROR_HAS(bad("spectrum", "500:abc, 600:0.2"), "value 'abc' is not a number");
  EXPECT_NO_THROW(parse(R"(<shape type="a"><float name="r" value=" 1.5 "/></shape>)"));
  EXPECT_ERROR_HAS(parse_error(R"(<scene version="3.0.0"><shape type="a"><transform name="t">
      <matrix value="1 0 0 0 1 0 0 0"/></transform></shape></scene>)"),
                   "expected 16 or 9 values");
  EXPECT_ERROR_HAS(parse_error(R"(<scene version="3.0.0"><shape type="a"><transform name="t">
      <matrix value="1 0 0 0 1 0 0 0 0"/></transform></shape></scene>)"),
                   "singular");
  EXPECT_ERROR_HAS(parse_error(R"(<scene version="3.0.0"><shape type="a"><transform name="t">
      <rotate angle="10"/></transform></shape></scene>)"),
                   "missing attribute 'value' or 'x'/'y'/'z'");
  EXPECT_ERROR_HAS(parse_error(R"(<scene version="3.0.0"><shape type="a"><transform name="t">
      <lookat origin="0,0,0" target="0,1,0" up="0,1,0"/></transform></shape></scene>)"),
                   "parallel to the view direction");
}

TEST(SceneDescriptionErrors, Parameters) {
  const std::string body = "<scene version=\"3.0.0\">\n<default name=\"spp\" value=\"4\"/>\n"
                           "<sampler type=\"independent\">\n"
                           "<integer name=\"sample_count\" value=\"$spp\"/></sampler></scene>";
  EXPECT_ERROR_HAS(parse_error(body, {{"sp", "8"}}), "virtual.xml: unknown parameter 'sp'");
  EXPECT_ERROR_HAS(parse_error(body, {{"sp", "8"}}), "its parameters: 'spp'");
  EXPECT_EQ(parse_error(body, {{"spp", "8"}}), "");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\">\n<sampler type=\"independent\">\n"
                               "<integer name=\"sample_count\" value=\"$nope\"/></sampler>"
                               "</scene>"),
                   "virtual.xml:3: parameter '$nope' (in attribute 'value'): undefined");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><string name=\"s\" value=\"a$\"/>"
                               "</scene>"),
                   "'$' not followed by a parameter name");
  // A substitution that doubles at each step must stop at the size cap, not exhaust memory.
  std::string chain = "<scene version=\"3.0.0\"><default name=\"a0\" value=\"xxxxxxxx\"/>";
  for (int i = 1; i < 40; ++i)
    chain += "<default name=\"a" + std::to_string(i) + "\" value=\"$a" + std::to_string(i - 1) +
             "$a" + std::to_string(i - 1) + "\"/>";
  EXPECT_ERROR_HAS(parse_error(chain + "</scene>"), "longer than 1 MiB after $ substitution");
}

TEST(SceneDescriptionErrors, References) {
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\">\n<shape type=\"sphere\">\n"
                               "<ref id=\"ghost\"/></shape>\n<bsdf type=\"diffuse\" "
                               "id=\"white\"/></scene>"),
                   "virtual.xml:3: ref 'ghost': no object declares this id (declared ids: "
                   "'white')");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\">\n<bsdf type=\"diffuse\" id=\"a\"/>\n"
                               "<bsdf type=\"diffuse\" id=\"a\"/></scene>"),
                   "virtual.xml:3: id 'a': declared twice (first at ");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\">\n<bsdf type=\"diffuse\" id=\"a\"/>\n"
                               "<bsdf type=\"diffuse\" id=\"a\"/></scene>"),
                   "virtual.xml:2)");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\">\n<bsdf type=\"twosided\" id=\"a\">\n"
                               "<ref id=\"a\"/></bsdf></scene>"),
                   "virtual.xml:3: ref 'a': reference cycle");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\">\n<bsdf type=\"twosided\" id=\"a\">"
                               "<ref id=\"b\"/></bsdf>\n<bsdf type=\"twosided\" id=\"b\">\n"
                               "<ref id=\"a\"/></bsdf></scene>"),
                   "reference cycle");
  // A long chain of references is bounded like nesting is.
  std::string chain = "<scene version=\"3.0.0\">";
  for (int i = 0; i < 400; ++i)
    chain += "<bsdf type=\"twosided\" id=\"b" + std::to_string(i) + "\"><ref id=\"b" +
             std::to_string(i + 1) + "\"/></bsdf>";
  chain += "<bsdf type=\"diffuse\" id=\"b400\"/></scene>";
  EXPECT_ERROR_HAS(parse_error(chain), "nest deeper than 256 levels");
}

TEST(SceneDescriptionErrors, DeepNestingDoesNotCrash) {
  std::string deep = "<scene version=\"3.0.0\">";
  const int n = 100000;
  for (int i = 0; i < n; ++i) deep += "<shape type=\"a\">";
  for (int i = 0; i < n; ++i) deep += "</shape>";
  deep += "</scene>";
  EXPECT_ERROR_HAS(parse_error(deep), "nested deeper than 256 levels");
  // Unclosed deep nesting is malformed XML, reported by pugixml without recursion.
  EXPECT_ERROR_HAS(parse_error(deep.substr(0, deep.size() / 2)), "malformed XML");
}

TEST(SceneDescriptionErrors, Includes) {
  EXPECT_ERROR_HAS(error_of([] { load_scene_description(kData + "/cycle_a.xml"); }),
                   "include cycle (cycle_a.xml -> cycle_b.xml -> cycle_a.xml)");
  EXPECT_ERROR_HAS(error_of([] { load_scene_description(kData + "/include_escape.xml"); }),
                   "include_escape.xml:2: include '../outside.xml': leaves the scene folder");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\">\n<include filename=\"nope.xml\"/>"
                               "</scene>"),
                   "virtual.xml:2: include 'nope.xml': file not found");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><include filename=\"/etc/hosts\"/>"
                               "</scene>"),
                   "include '/etc/hosts': must be a path relative");
  EXPECT_ERROR_HAS(error_of([] { load_scene_description(kData + "/no_such_scene.xml"); }),
                   "no_such_scene.xml' does not exist");
}

TEST(SceneDescriptionErrors, FilePaths) {
  auto d = parse(R"(
    <shape type="obj"><string name="filename" value="/etc/passwd"/></shape>
    <shape type="obj"><string name="filename" value="meshes/../../secret.obj"/></shape>
    <shape type="obj"><string name="filename" value="meshes/missing.obj"/></shape>
    <shape type="obj"><string name="filename" value="meshes"/></shape>
    <shape type="obj"><float name="filename" value="1"/></shape>
    <shape type="obj"><string name="filename" value="./meshes//dummy.obj"/></shape>)");
  const auto s = d.root->children_of("shape");
  ASSERT_EQ(s.size(), 6u);
  EXPECT_ERROR_HAS(error_of([&] { s[0]->get_path("filename"); }),
                   "virtual.xml:3: parameter 'filename' of shape 'obj': '/etc/passwd' is an "
                   "absolute path");
  EXPECT_ERROR_HAS(error_of([&] { s[1]->get_path("filename"); }),
                   "virtual.xml:4: parameter 'filename' of shape 'obj': 'meshes/../../secret.obj' "
                   "leads to '");
  EXPECT_ERROR_HAS(error_of([&] { s[1]->get_path("filename"); }), "which lies outside the allowed folder");
  EXPECT_ERROR_HAS(error_of([&] { s[2]->get_path("filename"); }),
                   "virtual.xml:5: parameter 'filename' of shape 'obj': file "
                   "'meshes/missing.obj' not found");
  EXPECT_ERROR_HAS(error_of([&] { s[3]->get_path("filename"); }), "is a folder");
  EXPECT_ERROR_HAS(error_of([&] { s[4]->get_path("filename"); }),
                   "virtual.xml:7: parameter 'filename' of shape 'obj': expected a string");
  EXPECT_EQ(std::filesystem::path(s[5]->get_path("filename")),
            std::filesystem::path(kData + "/meshes/dummy.obj").lexically_normal());
  EXPECT_ERROR_HAS(error_of([&] { s[5]->get_path("other"); }),
                   "shape 'obj': missing required file parameter 'other'");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><bsdf type=\"diffuse\"><spectrum "
                               "name=\"reflectance\" filename=\"spectra/decreasing.spd\"/></bsdf>"
                               "</scene>"),
                   "wavelengths must increase");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><bsdf type=\"diffuse\"><spectrum "
                               "name=\"reflectance\" filename=\"../x.spd\"/></bsdf></scene>"),
                   "'../x.spd' leads to '");
  EXPECT_ERROR_HAS(parse_error("<scene version=\"3.0.0\"><path value=\"no_such_folder\"/>"
                               "</scene>"),
                   "path 'no_such_folder': folder");
}

TEST(SceneDescriptionErrors, WrongPropertyTypeThroughAccessors) {
  const auto d = parse("<shape type=\"sphere\">\n<string name=\"radius\" value=\"big\"/>\n"
                       "<float name=\"n\" value=\"2\"/>\n<rgb name=\"c\" value=\"1\"/></shape>");
  const SceneNode& s = *d.root->children.at(0);
  EXPECT_ERROR_HAS(error_of([&] { s.get_float("radius", 1.0); }),
                   "virtual.xml:3: parameter 'radius' of shape 'sphere': expected a float, got "
                   "string");
  EXPECT_ERROR_HAS(error_of([&] { s.get_int("n", 1); }), "expected an integer, got float");
  EXPECT_ERROR_HAS(error_of([&] { s.get_bool("n", true); }), "expected a boolean, got float");
  EXPECT_ERROR_HAS(error_of([&] { s.get_point("c", Vec3()); }), "expected a point or vector");
  EXPECT_ERROR_HAS(error_of([&] { s.get_transform("c"); }), "expected a transform, got rgb");
  EXPECT_ERROR_HAS(error_of([&] { s.get_string("n", ""); }), "expected a string, got float");
  EXPECT_ERROR_HAS(error_of([&] { s.get_float("missing"); }),
                   "virtual.xml:2: shape 'sphere': missing required float parameter 'missing'");
  EXPECT_DOUBLE_EQ(s.get_float("missing", 3.5), 3.5);
}

// ---- third-party scenes -------------------------------------------------------------------

TEST(SceneDescriptionThirdParty, AllNineScenesParse) {
  const std::string root = SPECTRA_SHARED_DIR "/thirdparty-scenes";
  if (test::shared_data_missing(root)) GTEST_SKIP() << "no " << root << " (the project's ../shared)";
  struct RenderScene {
    const char* file;
    bool needs_integrator;
  };
  const RenderScene scenes[] = {
      {"mi_cbox_spectral/scenes/cbox/cbox-spectral.xml", false},
      {"mi_matpreview/scenes/matpreview/matpreview.xml", false},
      {"mi_hello/scenes/hello.xml", false},
      {"tut_cbox/scenes/cbox.xml", false},
      {"bb_cornell_box/scenes/cornell-box/scene.xml", true},
      {"bb_veach_mis/scenes/veach-mis/scene.xml", true},
      {"bb_veach_bidir/scenes/veach-bidir/scene.xml", true},
      {"bb_staircase2/staircase2/scene.xml", false},
      {"m2_cbox_spheres/cbox-spheres/scene.xml", false},
  };
  for (const RenderScene& s : scenes) {
    const std::string path = root + "/" + s.file;
    std::map<std::string, std::string> overrides;
    if (s.needs_integrator) overrides["integrator"] = "path";
    SceneDescription d;
    ASSERT_NO_THROW(d = load_scene_description(path, overrides)) << path << ": " << [&] {
      return error_of([&] { load_scene_description(path, overrides); });
    }();
    // Count every distinct node reachable from the root.
    std::map<std::string, int> counts;
    std::set<const SceneNode*> seen;
    std::function<void(const SceneNode&)> walk = [&](const SceneNode& n) {
      if (!seen.insert(&n).second) return;
      ++counts[n.category];
      for (const auto& c : n.children) walk(*c);
    };
    walk(*d.root);
    EXPECT_EQ(counts["sensor"], 1) << path;
    EXPECT_EQ(counts["integrator"], 1) << path;
    EXPECT_GE(counts["shape"], 1) << path;
    if (s.needs_integrator) {
      EXPECT_EQ(d.root->children_of("integrator").at(0)->type, "path") << path;
    }
    std::string summary;
    for (const auto& [category, n] : counts)
      if (category != "scene") summary += " " + category + "=" + std::to_string(n);
    std::printf("  %-50s%s%s\n", s.file, summary.c_str(),
                d.warnings.empty() ? "" : " (legacy format upgraded)");
  }
}

TEST(SceneDescriptionThirdParty, LegacyStaircaseNamesAreSnakeCase) {
  const std::string path =
      SPECTRA_SHARED_DIR "/thirdparty-scenes/bb_staircase2/staircase2/scene.xml";
  if (test::shared_data_missing(path)) GTEST_SKIP() << "no " << path << " (the project's ../shared)";
  const auto d = load_scene_description(path);
  EXPECT_EQ(d.root->children_of("integrator").at(0)->get_int("max_depth", 0), 65);
  const auto sensor = d.root->children_of("sensor").at(0);
  EXPECT_TRUE(sensor->has("to_world"));
  const auto film = sensor->children_of("film").at(0);
  EXPECT_TRUE(film->has("pixel_format"));
  EXPECT_TRUE(film->has("high_quality_edges"));  // already snake case: unchanged
  EXPECT_EQ(film->child_named("rfilter")->type, "tent");
  EXPECT_EQ(sensor->children_of("sampler").at(0)->get_int("sample_count", 0), 256);
}

}  // namespace

// A `<default>` declared again keeps its first value, in the same file or in an included one,
// whichever comes first in reading order: Mitsuba 3.9.1 does so (its parser adds a default only
// when no earlier one has the name, checked with mitsuba.load_file on such scenes), with no
// error. We also say so in a warning, with both places.
TEST(SceneDescriptionDefaults, DeclaredAgainKeepsTheFirstValueAsMitsuba) {
  const std::string body = "<scene version=\"3.0.0\">\n<default name=\"spp\" value=\"4\"/>\n"
                           "<default name=\"spp\" value=\"16\"/>\n<sampler type=\"independent\">"
                           "<integer name=\"sample_count\" value=\"$spp\"/></sampler></scene>";
  const SceneDescription d = parse_scene_description(body, "virtual.xml");
  ASSERT_EQ(d.parameters.size(), 1u);
  EXPECT_EQ(d.parameters[0], (std::pair<std::string, std::string>("spp", "4")));
  EXPECT_EQ(d.root->children.at(0)->find("sample_count")->number, 4);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("virtual.xml:3: default 'spp' declared again (first at virtual.xml:2)"), std::string::npos)
      << d.warnings[0];
  // An override replaces the value of the one parameter.
  const SceneDescription o = parse_scene_description(body, "virtual.xml", {{"spp", "32"}});
  EXPECT_EQ(o.root->children.at(0)->find("sample_count")->number, 32);

  test::TempFolder dir("defaults_again");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir.path() / name) << text;
  };
  write("fragment.xml", "<scene version=\"3.0.0\"><default name=\"spp\" value=\"16\"/>"
                        "<sampler type=\"independent\"><integer name=\"sample_count\" value=\"$spp\"/></sampler></scene>");
  // The main file's default comes first (the issue's mi_cbox_spectral case) ...
  write("main_first.xml", "<scene version=\"3.0.0\"><default name=\"spp\" value=\"4\"/>"
                          "<include filename=\"fragment.xml\"/></scene>");
  const SceneDescription a = load_scene_description((dir.path() / "main_first.xml").string());
  EXPECT_EQ(a.root->children.at(0)->find("sample_count")->number, 4);
  // ... or the included one does.
  write("include_first.xml", "<scene version=\"3.0.0\"><include filename=\"fragment.xml\"/>"
                             "<default name=\"spp\" value=\"4\"/></scene>");
  const SceneDescription b = load_scene_description((dir.path() / "include_first.xml").string());
  EXPECT_EQ(b.root->children.at(0)->find("sample_count")->number, 16);
  ASSERT_EQ(b.parameters.size(), 1u);
  EXPECT_EQ(b.parameters[0].second, "16");
}
}  // namespace spectra
