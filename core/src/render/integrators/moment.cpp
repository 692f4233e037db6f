// `moment`: Mitsuba 3's wrapper that renders its nested integrator and adds, as extra film
// channels, the second moment of each pixel's samples (for variance estimates). Mitsuba's own test
// scenes wrap their real integrator in it. We render the nested integrator's image, which is the
// wrapper's main output in Mitsuba too, and write no moment channels (they would need a second
// accumulator per pixel in the film). Mitsuba accepts several nested integrators and writes the
// channels of each; one image cannot hold several renders, so more than one is refused.
#include "spectra/render/integrator.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

Plugin<IntegratorFactory> moment_integrator_plugin() {
  return {"moment",
          [](const SceneNode& node) {
            const auto nested = node.children_of("integrator");
            if (nested.size() != 1)
              node.fail("", "needs exactly one nested integrator (it renders that one's image; got " +
                                std::to_string(nested.size()) + ")");
            return integrator_plugins().build(*nested[0]);
          },
          "Mitsuba 3's moment wrapper: renders its nested integrator (the second-moment channels are not written).",
          {{"(child)", "integrator", "required", "the integrator whose image is rendered"}}};
}

}  // namespace spectra
