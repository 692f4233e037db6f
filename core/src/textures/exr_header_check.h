#pragma once
// A check of an OpenEXR file's header before OpenEXR reads it. OpenEXR 3.1 allocates each
// header attribute from the size the file declares, unchecked against the file's length, so a
// 397-byte file declaring a 1.9 GB string attribute made it allocate 1.9 GB (fuzz/crashes-found).
#include <string>

namespace spectra {

// Walks the attribute list of every header in `path` (one, or several for multi-part files;
// OpenEXR 2.0 file layout §"Header") without reading the values, and throws std::runtime_error
// with the reason when an attribute declares more bytes than the file has after it, or the
// header is cut short. Does not check anything OpenEXR checks itself.
void check_exr_header_sizes(const std::string& path);

}  // namespace spectra
