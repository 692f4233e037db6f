// The Mitsuba .serialized mesh reader (zlib-compressed, several shapes). Its contract (mesh.h) is
// a mesh whose indices all address its vertices, or a std::runtime_error naming the file;
// anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_folder.h"
#include "mesh_checks.h"
#include "spectra/shapes/mesh.h"
#include "temp_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const spectra::test::TempFolder folder("spectra_fuzz_serialized");
  // The first byte picks the shape of a multi-shape file, as `shape_index` does in a scene.
  const int shape_index = size > 0 ? data[0] % 4 : 0;
  if (size > 0) ++data, --size;
  const std::string path =
      spectra::fuzz::write_input_file(folder.path(), "input.serialized", data, size);
  try {
    const spectra::TriangleMesh mesh = spectra::load_serialized(path, shape_index);
    spectra::fuzz::check_mesh(mesh);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
