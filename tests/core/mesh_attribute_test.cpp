// The `mesh_attribute` texture reads a PLY file's own data where a ray hits: a vertex attribute
// interpolated with the hit's barycentric coordinates (closed form over the two triangles of a
// unit square), a face attribute constant per triangle (as the weight of a blendbsdf), a colour
// through the reflectance upsampling; a shape without the attribute is refused when the scene
// is built, naming it. Mitsuba's own mesh_attributes test scene loads and builds.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "error_of.h"
#include "render_helpers.h"
#include "shared_data.h"
#include "spectra/color/rgb_to_spectrum.h"
#include "spectra/scene/scene_error.h"
#include "temp_folder.h"

namespace spectra {
namespace {

const std::string& folder() { return test::binary_temp_folder("spectra_mesh_attribute_test"); }

// The unit square z = 0 as triangles (0, 1, 2) and (0, 2, 3) of corners (0,0), (1,0), (1,1),
// (0,1), with a grey `q` and a colour per vertex and a weight per face.
const float kQ[4] = {0.1f, 0.5f, 0.9f, 0.3f};
const Vec3 kColour[4] = {{0.9f, 0.1f, 0.1f}, {0.1f, 0.9f, 0.1f}, {0.1f, 0.1f, 0.9f}, {0.5f, 0.5f, 0.5f}};
std::string square_ply() {
  std::ofstream out(folder() + "/square.ply");
  out << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
         "property float q\nproperty float color_0\nproperty float color_1\nproperty float color_2\n"
         "element face 2\nproperty list uchar int vertex_indices\nproperty float weight_0\nend_header\n";
  const float xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i)
    out << xy[i][0] << " " << xy[i][1] << " 0 " << kQ[i] << " " << kColour[i].x << " " << kColour[i].y << " "
        << kColour[i].z << "\n";
  out << "3 0 1 2 0.25\n3 0 2 3 0.75\n";
  return "square.ply";
}

std::shared_ptr<const RenderScene> scene_with(const std::string& bsdf, const std::string& shape = "") {
  const std::string xml = R"(<scene version="3.0.0"><sensor type="perspective"/>)" +
                          (shape.empty() ? R"(<shape type="ply"><string name="filename" value=")" + square_ply() + R"("/>)"
                                         : shape) +
                          bsdf + "</shape></scene>";
  return build_scene(parse_scene_description(xml, folder() + "/scene.xml"));
}

// The diffuse value f·cos at normal incidence where the ray down onto (x, y) hits, times π: the
// reflectance there.
double reflectance_at(const RenderScene& scene, float x, float y, const SampledWavelengths& w) {
  const auto hit = scene.intersect(Ray{Vec3(x, y, 1), Vec3(0, 0, -1)});
  EXPECT_TRUE(hit);
  if (!hit) return -1;
  SampledWavelengths lanes = w;
  return M_PI * hit->shape->bsdf->eval(*hit, Vec3(0, 0, 1), Vec3(0, 0, 1), lanes)[0];
}

TEST(MeshAttribute, AVertexAttributeIsInterpolatedOverEachTriangle) {
  const auto scene = scene_with(R"(<bsdf type="diffuse"><texture name="reflectance" type="mesh_attribute">
      <string name="name" value="vertex_q"/></texture></bsdf>)");
  const SampledWavelengths w = SampledWavelengths::sample(0.3f);
  for (const auto& [x, y] : std::vector<std::pair<float, float>>{{0.7f, 0.2f}, {0.9f, 0.85f}, {0.2f, 0.6f}, {0.05f, 0.9f}}) {
    // Below the diagonal (triangle 0, 1, 2): b = (1 − x, x − y, y); above (0, 2, 3): (1 − y, x, y − x).
    const double expected = y < x ? (1 - x) * kQ[0] + (x - y) * kQ[1] + y * kQ[2]
                                  : (1 - y) * kQ[0] + x * kQ[2] + (y - x) * kQ[3];
    EXPECT_NEAR(reflectance_at(*scene, x, y, w), expected, 1e-5) << x << ", " << y;
  }
}

TEST(MeshAttribute, AFaceAttributeWeighsABlendPerTriangle) {
  const auto scene = scene_with(R"(<bsdf type="blendbsdf"><texture name="weight" type="mesh_attribute">
      <string name="name" value="face_weight"/></texture>
      <bsdf type="diffuse"><spectrum name="reflectance" value="0.2"/></bsdf>
      <bsdf type="diffuse"><spectrum name="reflectance" value="0.8"/></bsdf></bsdf>)");
  const SampledWavelengths w = SampledWavelengths::sample(0.6f);
  EXPECT_NEAR(reflectance_at(*scene, 0.8f, 0.1f, w), 0.75 * 0.2 + 0.25 * 0.8, 1e-5);
  EXPECT_NEAR(reflectance_at(*scene, 0.1f, 0.8f, w), 0.25 * 0.2 + 0.75 * 0.8, 1e-5);
}

TEST(MeshAttribute, AColourIsUpsampledAfterInterpolation) {
  const auto scene = scene_with(R"(<bsdf type="diffuse"><texture name="reflectance" type="mesh_attribute">
      <string name="name" value="vertex_color"/></texture></bsdf>)");
  const float x = 0.6f, y = 0.3f;
  const Vec3 rgb = kColour[0] * (1 - x) + kColour[1] * (x - y) + kColour[2] * y;
  for (float u : {0.1f, 0.5f, 0.9f}) {
    const SampledWavelengths w = SampledWavelengths::sample(u);
    EXPECT_NEAR(reflectance_at(*scene, x, y, w), RgbReflectanceSpectrum(rgb).sample(w)[0], 1e-4) << u;
  }
}

TEST(MeshAttribute, AShapeWithoutTheAttributeIsRefusedByName) {
  const std::string bsdf = R"(<bsdf type="diffuse"><texture name="reflectance" type="mesh_attribute">
      <string name="name" value="vertex_nothing"/></texture></bsdf>)";
  const std::string m = test::error_of([&] { scene_with(bsdf); });
  EXPECT_NE(m.find("scene.xml:1: texture 'mesh_attribute' reads 'vertex_nothing'"), std::string::npos) << m;
  EXPECT_NE(m.find("it has: vertex_color, vertex_q, face_weight"), std::string::npos) << m;
  const std::string sphere = test::error_of([&] { scene_with(bsdf, R"(<shape type="sphere">)"); });
  EXPECT_NE(sphere.find("not a mesh"), std::string::npos) << sphere;
  const std::string bad_name = test::error_of([&] {
    scene_with(R"(<bsdf type="diffuse"><texture name="reflectance" type="mesh_attribute">
        <string name="name" value="color"/></texture></bsdf>)");
  });
  EXPECT_NE(bad_name.find("must name a vertex_… or face_… attribute"), std::string::npos) << bad_name;
}

TEST(MeshAttribute, MitsubasMeshAttributesSceneBuilds) {
  const std::string root = SPECTRA_SHARED_DIR "/thirdparty-scenes-2/md_mesh_attributes";
  if (test::shared_data_missing(root)) GTEST_SKIP() << "no " << root << " (the project's ../shared)";
  const std::string file = root + "/tests/scenes/mesh_attributes/test_mesh_attributes_1_face_direct.xml";
  const auto scene = build_scene(load_scene_description(file, {}, root));
  ASSERT_EQ(scene->shapes().size(), 1u);
  EXPECT_NE(scene->shapes()[0]->bsdf->to_string().find("blendbsdf(weight=mesh_attribute(face_weight"), std::string::npos);
}

}  // namespace
}  // namespace spectra
