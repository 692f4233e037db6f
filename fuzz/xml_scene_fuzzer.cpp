// The Mitsuba XML loader with includes: a scene bundle (scene_bundle.h) is written into the
// fuzzer's folder and loaded from there, sandboxed to it as the service loads a job's uploads.
// The loader's contract (scene_description.h) is a SceneDescription or a SceneError; any other
// exception, a crash, a leak or more memory than -rss_limit_mb is a finding.
#include <cstddef>
#include <cstdint>

#include "scene_bundle.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"
#include "spectra/scene/scene_files.h"
#include "temp_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const spectra::test::TempFolder folder("spectra_fuzz_xml_scene");
  using namespace spectra::fuzz;
  const SceneBundle bundle = parse_scene_bundle(data, size);
  const std::string scene_path = write_scene_bundle(bundle, folder.path());
  try {
    const spectra::SceneDescription desc =
        spectra::load_scene_description(scene_path, bundle.overrides, folder.path().string());
    // What `spectra submit` uploads: walks every node and resolves every `filename`.
    (void)spectra::referenced_files(desc);
    // Serialises every node and property, as a sweep does for each point.
    (void)spectra::geometry_key(desc);
  } catch (const spectra::SceneError&) {
  }
  return 0;
}
