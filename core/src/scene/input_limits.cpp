#include "spectra/scene/input_limits.h"

namespace spectra {

std::string claim_scene_bytes(const InputLimits& limits, uint64_t bytes, const std::string& what) {
  uint64_t before = 0;
  if (limits.scene_bytes_claimed) {
    before = limits.scene_bytes_claimed->load();
    // A compare-exchange loop, so that concurrent claims (plugins built in parallel) never
    // together pass a limit that each alone would not.
    while (bytes <= limits.max_scene_bytes && before <= limits.max_scene_bytes - bytes &&
           !limits.scene_bytes_claimed->compare_exchange_weak(before, before + bytes)) {
    }
  }
  if (bytes <= limits.max_scene_bytes && before <= limits.max_scene_bytes - bytes) return "";
  return what + " take " + std::to_string(bytes) + " bytes, which with the " + std::to_string(before) +
         " bytes the scene's meshes, images and film already take exceeds max_scene_bytes = " +
         std::to_string(limits.max_scene_bytes);
}

}  // namespace spectra
