#pragma once
// The numbers of an OBJ file that tinyobjloader reads leniently, checked before it reads them:
// it turns a token that is not a number ("nan", "x") into 0, so `v nan 0 0` loaded as the origin
// while the PLY reader refuses NaN, and it parses face indices into an int without an overflow
// check, so index 2147483648 came back as −2147483644.
#include <istream>
#include <string>

namespace spectra {

// Reads `in` to its end. Each `v` and `vn` line needs three finite numbers and each `vt` line
// one or two (further values, e.g. vertex colours, are not used and not checked); every index
// of an `f` line must be a nonzero integer within ±2147483647. Throws std::runtime_error
// "OBJ file \"<path>\": line <n>: <reason>" quoting the token.
void check_obj_numbers(const std::string& path, std::istream& in);

}  // namespace spectra
