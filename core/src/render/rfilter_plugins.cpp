// The reconstruction filters of a film (film.h: PixelFilter), as Mitsuba 3's `box`, `tent` and
// `gaussian` rfilters.
#include "spectra/render/film.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

Plugin<RfilterFactory> box_rfilter_plugin() {
  return {"box", [](const SceneNode&) { return PixelFilter::box(0.5f); },
          "Each sample counts for the one pixel it falls in.", {}};
}

Plugin<RfilterFactory> tent_rfilter_plugin() {
  return {"tent",
          [](const SceneNode& node) {
            const float radius = float(node.get_float("radius", 1.0));
            if (!(radius >= 0.5f && radius <= 16)) node.fail("radius", "must lie in [0.5, 16] pixels");
            return PixelFilter::tent(radius);
          },
          "A separable tent, max(0, 1 − |x|/radius).",
          {{"radius", "float", "1", "half-width in pixels, in [0.5, 16]"}}};
}

Plugin<RfilterFactory> gaussian_rfilter_plugin() {
  return {"gaussian",
          [](const SceneNode& node) {
            const float stddev = float(node.get_float("stddev", 0.5));
            if (!(stddev > 0 && stddev <= 4)) node.fail("stddev", "must lie in (0, 4]");
            return PixelFilter::gaussian(stddev);
          },
          "A separable gaussian minus its value at 4 stddev, over a radius of 4 stddev (Mitsuba 3's default filter).",
          {{"stddev", "float", "0.5", "standard deviation in pixels, in (0, 4]"}}};
}

}  // namespace spectra
