// The scene builder: a scene bundle (scene_bundle.h) loaded as in xml_scene_fuzzer.cpp, then
// built into a RenderScene (plugins, meshes, textures, Embree BVH), without rendering. Its contract
// (scene_builder.h) is a RenderScene or a SceneError naming file:line; anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "scene_bundle.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"
#include "temp_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const spectra::test::TempFolder folder("spectra_fuzz_scene_builder");
  using namespace spectra::fuzz;
  const SceneBundle bundle = parse_scene_bundle(data, size);
  const std::string scene_path = write_scene_bundle(bundle, folder.path());
  try {
    const spectra::SceneDescription desc =
        spectra::load_scene_description(scene_path, bundle.overrides, folder.path().string());
    const std::unique_ptr<spectra::RenderScene> scene = spectra::build_scene(desc);
    // A sweep point that changes only materials takes this path instead (job_manager.cpp).
    spectra::rebuild_materials(*scene, desc);
  } catch (const spectra::SceneError&) {
  }
  return 0;
}
