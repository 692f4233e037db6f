#include "textures/texel_budget.h"

namespace spectra {

std::string texel_excess(int64_t w, int64_t h, const InputLimits& limits) {
  if (w * h > limits.max_image_texels)
    return "image of " + std::to_string(w) + " × " + std::to_string(h) +
           " texels exceeds the limit max_image_texels = " + std::to_string(limits.max_image_texels);
  return claim_scene_bytes(limits, uint64_t(w * h) * kBytesPerTexel,
                           "the " + std::to_string(w) + " × " + std::to_string(h) + " image's texels");
}

}  // namespace spectra
