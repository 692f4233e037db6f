// Every showcase scene in scenes/ builds and renders with no NaN/Inf sample and a finite,
// non-black image: the gallery's "renders without NaN" as a test. The scenes are rendered at
// their own resolution with 2 spp, enough to reach every material, light and texture they use.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "render_helpers.h"
#include "spectra/render/render.h"
#include "spectra/render/render_scene.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"

namespace fs = std::filesystem;
using namespace spectra;

TEST(ShowcaseScenes, EveryOneRendersFiniteAndNonBlack) {
  const std::vector<std::string> scenes = test::showcase_scene_paths();
  // The gallery scenes at the least; a missing one is a failure, not a skip.
  for (const char* required : {"cbox.xml", "dispersion_sphere.xml", "bandpass_glass.xml", "blackbody_pair.xml",
                               "metals.xml", "morpho.xml", "soap_bubble.xml"})
    EXPECT_TRUE(fs::exists(fs::path(SPECTRA_SCENES_DIR) / required)) << required;

  for (const std::string& path : scenes) {
    SCOPED_TRACE(path);
    const auto scene = build_scene(load_scene_description(path));
    RenderSettings settings;
    settings.spp = 2;
    settings.seed = 7;
    const RenderResult r = render(*scene, settings);
    EXPECT_EQ(r.stats.invalid_samples, 0);
    bool finite = true;
    for (float v : r.image.pixels) finite = finite && std::isfinite(v);  // negative is legal: out-of-gamut colours in linear sRGB
    EXPECT_TRUE(finite);
    const double luminance = 0.2126 * test::mean_channel(r.image, 0) + 0.7152 * test::mean_channel(r.image, 1) +
                             0.0722 * test::mean_channel(r.image, 2);
    EXPECT_GT(luminance, 1e-3) << "mean luminance " << luminance;
    std::printf("%-28s %dx%d  mean Y %.4f  %.2f s\n", fs::path(path).filename().c_str(), r.image.width,
                r.image.height, luminance, r.stats.seconds);
  }
}
