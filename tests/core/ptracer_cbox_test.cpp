// The particle tracer against the path integrator on the Cornell box (scenes/cbox.xml), two
// independent estimators of the same image: the channel means within 1%, and each of the 4 × 4
// regions of the image within 4%, so that light landing in the wrong place is caught too. The
// controls show the checks can fail: the image mirrored left to right (the box's red and green
// walls swap) fails the regions, and means 2% off fail the 1% bound. Slow: it runs in Release only.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "render_helpers.h"

namespace spectra {
namespace {

RgbImage render_cbox(const std::string& integrator) {
  std::ifstream in(std::string(SPECTRA_SCENES_DIR) + "/cbox.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  // 64 × 64 pixels, 256 samples (light paths) per pixel: about 1M of each.
  const auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = xml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    xml.replace(at, from.size(), to);
  };
  replace(R"(<integrator type="path">)", "<integrator type=\"" + integrator + "\">");
  replace(R"(<integer name="width" value="256"/>)", R"(<integer name="width" value="64"/>)");
  replace(R"(<integer name="height" value="256"/>)", R"(<integer name="height" value="64"/>)");
  RenderSettings settings;
  settings.spp = 256;
  return test::render_xml(xml, settings).image;
}

Vec3 region_mean(const RgbImage& image, int rx, int ry, int regions) {
  const int w = image.width / regions, h = image.height / regions;
  Vec3 sum;
  for (int y = ry * h; y < (ry + 1) * h; ++y)
    for (int x = rx * w; x < (rx + 1) * w; ++x) sum += image.at(x, y);
  return sum * (1.0f / float(w * h));
}

// The regions whose channels differ by more than `tolerance` (relative, over regions bright
// enough to measure).
int regions_off(const RgbImage& a, const RgbImage& b, double tolerance, bool print = true) {
  int off = 0;
  for (int ry = 0; ry < 4; ++ry)
    for (int rx = 0; rx < 4; ++rx) {
      const Vec3 ma = region_mean(a, rx, ry, 4), mb = region_mean(b, rx, ry, 4);
      for (int c = 0; c < 3; ++c) {
        if (mb[c] < 0.01f) continue;  // the dark channels of dark regions: noise only
        if (std::fabs(ma[c] / mb[c] - 1.0) > tolerance) {
          if (print) std::printf("region (%d, %d) channel %d: %.4f vs %.4f\n", rx, ry, c, ma[c], mb[c]);
          ++off;
        }
      }
    }
  return off;
}

RgbImage mirrored(const RgbImage& image) {
  RgbImage m = image;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) m.set(x, y, image.at(image.width - 1 - x, y));
  return m;
}

TEST(PtracerCbox, AgreesWithPathInMeansAndRegions) {
  const RgbImage path = render_cbox("path"), particles = render_cbox("ptracer");
  const Vec3 mp = path.mean(), mt = particles.mean();
  std::printf("channel means: path (%.5f, %.5f, %.5f), ptracer (%.5f, %.5f, %.5f)\n", mp.x, mp.y, mp.z, mt.x, mt.y,
              mt.z);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(mt[c] / mp[c], 1.0, 0.01) << "channel " << c;
    EXPECT_GT(std::fabs(mt[c] * 0.98 / mp[c] - 1.0), 0.01) << "control, channel " << c;
  }
  EXPECT_EQ(regions_off(particles, path, 0.04), 0);
  EXPECT_GT(regions_off(mirrored(particles), path, 0.04, false), 0) << "control: the mirrored image";
}

}  // namespace
}  // namespace spectra
