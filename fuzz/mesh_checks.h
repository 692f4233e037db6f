#pragma once
// What every mesh a reader returns must satisfy (mesh.h), checked by the mesh fuzzers: a
// reader that accepts a file must hand the shape and Embree nothing they would read out of
// bounds. A violation aborts, which libFuzzer reports with the input.
#include "spectra/shapes/mesh.h"

namespace spectra::fuzz {

void check_mesh(const TriangleMesh& mesh);

}  // namespace spectra::fuzz
