// The Wavefront OBJ mesh reader (through tinyobjloader). Its contract (mesh.h) is a mesh whose
// indices all address its vertices, or a std::runtime_error naming the file; anything else is a
// finding.
#include <cstddef>
#include <cstdint>

#include "fuzz_folder.h"
#include "mesh_checks.h"
#include "spectra/shapes/mesh.h"
#include "temp_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const spectra::test::TempFolder folder("spectra_fuzz_obj");
  const std::string path = spectra::fuzz::write_input_file(folder.path(), "input.obj", data, size);
  try {
    const spectra::TriangleMesh mesh = spectra::load_obj(path);
    spectra::fuzz::check_mesh(mesh);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
