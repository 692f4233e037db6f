#include "render/integrators/depth_parameters.h"

#include <limits>
#include <string>

namespace spectra {

DepthParameters read_depth_parameters(const SceneNode& node) {
  const int64_t max_depth = node.get_int("max_depth", -1);
  const int64_t rr_depth = node.get_int("rr_depth", 5);
  constexpr int64_t kMax = std::numeric_limits<int>::max();
  if (max_depth < -1 || max_depth == 0 || max_depth > kMax)
    node.fail("max_depth",
              "must be -1 (unlimited) or lie in [1, " + std::to_string(kMax) + "], got " + std::to_string(max_depth));
  if (rr_depth < 1 || rr_depth > kMax)
    node.fail("rr_depth", "must lie in [1, " + std::to_string(kMax) + "], got " + std::to_string(rr_depth));
  return {int(max_depth), int(rr_depth)};
}

}  // namespace spectra
