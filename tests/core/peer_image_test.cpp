// Small scenes against Mitsuba 3.9.1 reference images (tests/data/peer/, written by
// bench/peer_references.py; see tests/data/README.md). Each scene's XML is Mitsuba 3 syntax and
// loads unchanged in both renderers, so the comparison checks the plugins' conventions (material
// tables, envmap orientation and its rgb→illuminant upsampling, Fresnel terms) against an
// independent implementation, not against a copy of ours.
//
// Two measures per scene:
//   - the per-channel image means, within a relative tolerance: a global bias (a wrong conductor
//     table, a missing D65 factor) moves them, noise barely does (thousands of pixels);
//   - relMSE = mean((x − ref)² / (ref² + 0.01)) (the measure of tests/data/README.md). Its bound
//     is derived from our own noise, measured in the test: two renders with different seeds give
//     relMSE(r0, r1) ≈ 2σ², and their average has σ²/2 = relMSE(r0, r1)/4 against the converged
//     image. Against the reference the average should then read that floor plus the reference's
//     own (much smaller) noise; a local bias (a mirrored map, a misplaced highlight) adds to it.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "render_helpers.h"

namespace spectra {
namespace {

using test::rel_mse;

RgbImage average(const RgbImage& a, const RgbImage& b) {
  RgbImage m = a;
  for (size_t i = 0; i < m.pixels.size(); ++i) m.pixels[i] = 0.5f * (a.pixels[i] + b.pixels[i]);
  return m;
}

struct PeerCheck {
  const char* name;  // tests/data/peer/<name>.xml and <name>_ref.exr
  int spp;           // per render; two renders are taken
  double mean_tolerance;
  // relMSE(ours, ref) must stay below floor_multiple × the measured noise floor.
  double floor_multiple;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kPeerDir = std::string(SPECTRA_TEST_DATA_DIR) + "/peer/";

// Our image vs the reference: returns relMSE / noise floor. `edit` (a substring and its
// replacement) changes the scene text, for the controls that show a test can fail.
double compare_with_peer(const PeerCheck& c, std::pair<std::string, std::string> edit = {}) {
  const std::string xml_path = kPeerDir + c.name + ".xml";
  std::string xml = read_text(xml_path);
  if (!edit.first.empty()) {
    const size_t at = xml.find(edit.first);
    if (at == std::string::npos) ADD_FAILURE() << "control edit '" << edit.first << "' not found";
    else xml.replace(at, edit.first.size(), edit.second);
  }
  const RgbImage ref = read_exr(kPeerDir + c.name + "_ref.exr");
  const auto scene = build_scene(parse_scene_description(xml, xml_path, {{"spp", std::to_string(c.spp)}}));
  RenderSettings settings;
  settings.seed = 1;
  const RenderResult r0 = render(*scene, settings);
  settings.seed = 2;
  const RenderResult r1 = render(*scene, settings);
  if (r0.image.width != ref.width || r0.image.height != ref.height) {
    ADD_FAILURE() << c.name << ": image size differs from the reference";
    return 1e30;
  }
  EXPECT_EQ(r0.stats.invalid_samples + r1.stats.invalid_samples, 0);

  const RgbImage ours = average(r0.image, r1.image);
  // To look at a failure: SPECTRA_PEER_OUT=dir writes our average as dir/<name>_ours.exr.
  if (const char* out = std::getenv("SPECTRA_PEER_OUT")) write_exr(std::string(out) + "/" + c.name + "_ours.exr", ours);
  const Vec3 mean = ours.mean(), ref_mean = ref.mean();
  std::printf("%s: 2 x %d spp, %.1f s each\n  mean ours (%.5f, %.5f, %.5f) Mitsuba (%.5f, %.5f, %.5f)"
              " ratio (%.4f, %.4f, %.4f)\n",
              c.name, c.spp, r0.stats.seconds, mean.x, mean.y, mean.z, ref_mean.x, ref_mean.y, ref_mean.z,
              mean.x / ref_mean.x, mean.y / ref_mean.y, mean.z / ref_mean.z);
  for (int ch = 0; ch < 3; ++ch)
    if (edit.first.empty()) EXPECT_NEAR(mean[ch], ref_mean[ch], c.mean_tolerance * ref_mean[ch]) << c.name << " channel " << ch;

  const double seed_to_seed = rel_mse(r0.image, r1.image);
  const double floor = seed_to_seed / 4;  // of the average of the two renders
  const double vs_ref = rel_mse(ours, ref);
  std::printf("  relMSE vs Mitsuba %.3e; our noise floor %.3e (seed-to-seed %.3e); ratio %.2f (bound %.1f)\n",
              vs_ref, floor, seed_to_seed, vs_ref / floor, c.floor_multiple);
  if (edit.first.empty()) EXPECT_LT(vs_ref, c.floor_multiple * floor) << c.name;
  return vs_ref / floor;
}

// Smooth Au, Cu and Ag spheres under the synthetic sky.exr, which is also seen directly: checks
// the conductor tables and complex Fresnel term, the envmap's orientation, its rgb→illuminant
// upsampling ×D65, and its `scale`.
const PeerCheck kConductors{"conductors_envmap", 256, 0.01, 2.0};
TEST(PeerImage, ConductorsUnderEnvmap) { compare_with_peer(kConductors); }

// Controls: the relMSE bound alone catches a wrong metal on one of three spheres (Cu for Au) and
// the envmap's scale off by 3%.
TEST(PeerImage, ConductorsControlsFail) {
  EXPECT_GT(compare_with_peer(kConductors, {"value=\"Au\"", "value=\"Cu\""}), kConductors.floor_multiple);
  EXPECT_GT(compare_with_peer(kConductors, {"value=\"1.5\"", "value=\"1.545\""}), kConductors.floor_multiple);
}

// A diffuse checkerboard plane and sphere lit by a 3000 K blackbody point light (raw Planck
// radiance as intensity, Mitsuba's convention) and a dim rgb sky: checks Planck's law and its
// units, the point light's inverse-square falloff, the checkerboard's uv orientation on a
// rectangle and the rgb reflectance upsampling.
const PeerCheck kBlackbody{"blackbody_plane", 256, 0.01, 2.0};
TEST(PeerImage, BlackbodyPointLight) { compare_with_peer(kBlackbody); }

// Control: 3050 K for 3000 K (~10% brighter in the visible, slightly bluer) must fail.
TEST(PeerImage, BlackbodyControlFails) {
  EXPECT_GT(compare_with_peer(kBlackbody, {"value=\"3000\"", "value=\"3050\""}), kBlackbody.floor_multiple);
}

// A GGX roughconductor (Al, alpha 0.2) and a GGX roughdielectric (1.5, alpha 0.15) sphere under
// sky.exr: checks the microfacet models (D, G, visible-normal sampling and its pdf, the
// dielectric's transmission) and the Al table against Mitsuba's.
const PeerCheck kRough{"rough_envmap", 256, 0.01, 2.0};
TEST(PeerImage, RoughSpheresUnderEnvmap) { compare_with_peer(kRough); }

// Control: alpha 0.3 for 0.2 on the Al sphere must fail.
TEST(PeerImage, RoughControlFails) {
  EXPECT_GT(compare_with_peer(kRough, {"value=\"0.2\"", "value=\"0.3\""}), kRough.floor_multiple);
}

// A smooth dielectric sphere and a thindielectric pane in front of checkerboards, under a grey
// sky and an rgb point light: checks refraction through the sphere (the checkerboard inverted
// in it), the thin slab's 2R/(1+R) reflection and straight-through transmission, the point
// light's rgb→illuminant convention and the shadows of delta surfaces.
const PeerCheck kGlass{"glass_checker", 128, 0.01, 2.0};
TEST(PeerImage, GlassInFrontOfCheckerboard) { compare_with_peer(kGlass); }

// Control: index 1.6 for 1.5 on the sphere must fail.
TEST(PeerImage, GlassControlFails) {
  EXPECT_GT(compare_with_peer(kGlass, {"value=\"1.5\"", "value=\"1.6\""}), kGlass.floor_multiple);
}

// Two roughplastic spheres under sky.exr: the left one names no `distribution` (both renderers'
// default, Beckmann), alpha 0.15, index 1.5; the right one GGX, alpha 0.35, index 1.9, nonlinear,
// with a specular factor. Checks the coating's glossy lobe and its precomputed transmittance and
// internal reflectance tables (T(μ), R_int) against Mitsuba's, and the default distribution.
const PeerCheck kRoughPlastic{"roughplastic_envmap", 256, 0.01, 2.0};
TEST(PeerImage, RoughPlasticUnderEnvmap) { compare_with_peer(kRoughPlastic); }

// Control: GGX instead of the default on the left sphere must fail.
TEST(PeerImage, RoughPlasticControlFails) {
  EXPECT_GT(compare_with_peer(kRoughPlastic, {"<float name=\"alpha\" value=\"0.15\"/>",
                                              "<string name=\"distribution\" value=\"ggx\"/><float name=\"alpha\" value=\"0.15\"/>"}),
            kRoughPlastic.floor_multiple);
}

// Three spheres of Mitsuba's Disney BSDFs under sky.exr: an opaque principled with its metallic
// blend, tinted specular, sheen and clearcoat; a principled glass (spec_trans 0.9, eta 1.45);
// and a principledthin sheet with diffuse and specular transmission. Checks the lobes, their
// Fresnel blends and their sampling weights against Mitsuba's, including the clearcoat's form
// (principled.h) and the sheet's straight-through transmission.
const PeerCheck kPrincipled{"principled_envmap", 256, 0.01, 2.0};
TEST(PeerImage, PrincipledUnderEnvmap) { compare_with_peer(kPrincipled); }

// Controls: diff_trans 0.4 for 0.8 on the sheet (Mitsuba halves diff_trans, whose range is
// [0, 2]: a weight read as it is would be off by this factor) and metallic 0.6 for 0.4 must fail.
// The clearcoat's share of this image is too small for the bound to see its form;
// principled_bsdf_test compares it with Mitsuba's values directly.
TEST(PeerImage, PrincipledControlsFail) {
  EXPECT_GT(compare_with_peer(kPrincipled, {"name=\"diff_trans\" value=\"0.8\"", "name=\"diff_trans\" value=\"0.4\""}),
            kPrincipled.floor_multiple);
  EXPECT_GT(compare_with_peer(kPrincipled, {"name=\"metallic\" value=\"0.4\"", "name=\"metallic\" value=\"0.6\""}),
            kPrincipled.floor_multiple);
}

// An orthographic view of a checkerboard floor and two spheres: checks the view's extent
// ([-1, 1] × [-1/a, 1/a] scaled by to_world), its aspect and orientation, and its parallel rays.
const PeerCheck kOrthographic{"orthographic_checker", 128, 0.01, 2.0};
TEST(PeerImage, OrthographicView) { compare_with_peer(kOrthographic); }

// Control: a view 6% wider (scale 1.7 for 1.6) must fail.
TEST(PeerImage, OrthographicControlFails) {
  EXPECT_GT(compare_with_peer(kOrthographic, {"<scale x=\"1.6\" y=\"1.6\"/>", "<scale x=\"1.7\" y=\"1.7\"/>"}),
            kOrthographic.floor_multiple);
}

// Three spheres at different depths through a thin lens focused on the middle one, with the
// default 50 mm field of view: checks the lens sampling, the focal plane and the blur around it.
const PeerCheck kThinLens{"thinlens_spheres", 128, 0.01, 2.0};
TEST(PeerImage, ThinLensDepthOfField) { compare_with_peer(kThinLens); }

// Controls: the focus on the near sphere (2.6 for 4.2) and a pinhole (aperture 0) must fail.
TEST(PeerImage, ThinLensControlsFail) {
  EXPECT_GT(compare_with_peer(kThinLens, {"value=\"4.2\"", "value=\"2.6\""}), kThinLens.floor_multiple);
  EXPECT_GT(compare_with_peer(kThinLens, {"value=\"0.12\"", "value=\"0\""}), kThinLens.floor_multiple);
}

// A tilted checkerboard cylinder and an emitting one over a floor, seen with a principal point
// offset: checks the cylinder's hits, normals, uv (u around, v along) and area sampling as a
// light, and principal_point_offset_x/y.
const PeerCheck kCylinder{"cylinder_light", 256, 0.01, 2.0};
TEST(PeerImage, CylindersAndPrincipalPoint) { compare_with_peer(kCylinder); }

// Controls: the checkerboard's u and v swapped (scale 3 × 8 for 8 × 3), the light 10% thicker,
// and the principal point offset mirrored must fail.
TEST(PeerImage, CylinderControlsFail) {
  EXPECT_GT(compare_with_peer(kCylinder, {"<scale x=\"8\" y=\"3\"/>", "<scale x=\"3\" y=\"8\"/>"}),
            kCylinder.floor_multiple);
  EXPECT_GT(compare_with_peer(kCylinder, {"value=\"0.15\"", "value=\"0.165\""}), kCylinder.floor_multiple);
  EXPECT_GT(compare_with_peer(kCylinder, {"value=\"0.08\"", "value=\"-0.08\""}), kCylinder.floor_multiple);
}

// A projector aimed down at an angle onto a floor, casting the four coloured quadrants of a
// texture (nearest): checks its image mapping (orientation, extent and aspect), the
// π·scale·t(uv)/(z² cos θ) it delivers, and the texture read as an emitted spectrum without
// D65 (projector.cpp).
const PeerCheck kProjector{"projector_floor", 256, 0.01, 2.0};
TEST(PeerImage, ProjectorOnAFloor) { compare_with_peer(kProjector); }

// Controls: the image mirrored left to right (the bitmap's u flipped) and a field of view 4%
// wider must fail.
TEST(PeerImage, ProjectorControlsFail) {
  EXPECT_GT(compare_with_peer(kProjector, {"<string name=\"filter_type\" value=\"nearest\"/>",
                                           "<string name=\"filter_type\" value=\"nearest\"/>"
                                           "<transform name=\"to_uv\"><scale x=\"-1\"/></transform>"}),
            kProjector.floor_multiple);
  EXPECT_GT(compare_with_peer(kProjector, {"<float name=\"fov\" value=\"50\"/>", "<float name=\"fov\" value=\"52\"/>"}),
            kProjector.floor_multiple);
}

// Two blendbsdf spheres under sky.exr: diffuse and rough gold by a checkerboard weight, rough
// silver and diffuse by 0.4. Checks the blend's value and sampling against Mitsuba's, and the
// squares of a checkerboard read as a float (Mitsuba's eval_1, checkerboard.h). A delta
// component is left to blendbsdf_test's closed form: Mitsuba 3.9.1 loses energy there.
const PeerCheck kBlend{"blendbsdf_spheres", 256, 0.01, 2.0};
TEST(PeerImage, BlendedSpheresUnderEnvmap) { compare_with_peer(kBlend); }

// Controls: the constant weight read the other way round (0.6 for 0.4) and the checkerboard's
// squares swapped (the spectral lookup's order) must fail.
TEST(PeerImage, BlendControlsFail) {
  EXPECT_GT(compare_with_peer(kBlend, {"<float name=\"weight\" value=\"0.4\"/>", "<float name=\"weight\" value=\"0.6\"/>"}),
            kBlend.floor_multiple);
  EXPECT_GT(compare_with_peer(kBlend, {"<float name=\"color0\" value=\"0.15\"/><float name=\"color1\" value=\"0.85\"/>",
                                       "<float name=\"color0\" value=\"0.85\"/><float name=\"color1\" value=\"0.15\"/>"}),
            kBlend.floor_multiple);
}

// A bump-mapped floor (diffuse) and sphere (rough plastic) under a low point light: checks the
// tilted normal, from the height's uv gradient (its scale and sign) and each surface's ∂p/∂u,
// ∂p/∂v.
const PeerCheck kBump{"bumpmap_plane", 256, 0.01, 2.0};
TEST(PeerImage, BumpMappedFloorAndSphere) { compare_with_peer(kBump); }

// Controls: the floor's bumps inverted (scale −0.05) and twice as high must fail.
TEST(PeerImage, BumpControlsFail) {
  const std::string scale = "<float name=\"scale\" value=\"0.05\"/>";
  EXPECT_GT(compare_with_peer(kBump, {scale, "<float name=\"scale\" value=\"-0.05\"/>"}), kBump.floor_multiple);
  EXPECT_GT(compare_with_peer(kBump, {scale, "<float name=\"scale\" value=\"0.1\"/>"}), kBump.floor_multiple);
}

// A masked two-sided diffuse plane (checkerboard opacity 1 and 0.25) in front of a wall: checks
// the pass-through, the opacity's lookup (a float checkerboard's squares) and the shadow it casts.
const PeerCheck kMask{"mask_plane", 256, 0.01, 2.0};
TEST(PeerImage, MaskedPlane) { compare_with_peer(kMask); }

// Controls: the open squares opaque (1 for 0.25) and the opacity read as one minus itself must
// fail.
TEST(PeerImage, MaskControlsFail) {
  const std::string squares = "<float name=\"color0\" value=\"1\"/><float name=\"color1\" value=\"0.25\"/>";
  EXPECT_GT(compare_with_peer(kMask, {squares, "<float name=\"color0\" value=\"1\"/><float name=\"color1\" value=\"1\"/>"}),
            kMask.floor_multiple);
  EXPECT_GT(compare_with_peer(kMask, {squares, "<float name=\"color0\" value=\"0\"/><float name=\"color1\" value=\"0.75\"/>"}),
            kMask.floor_multiple);
}

}  // namespace
}  // namespace spectra
