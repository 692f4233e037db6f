#pragma once
// A check of a PNG file's chunk lengths before libpng reads it. libpng 1.6 as Debian builds it
// allocates an ancillary chunk (iTXt, zTXt, iCCP, ...) from the length the file declares, so a
// 51-byte PNG declaring a 2 GB iTXt made it allocate 2 GB (fuzz/crashes-found);
// png_set_chunk_malloc_max did not stop it there.
#include <string>

namespace spectra {

// Walks the chunks of the PNG file `path` (ISO/IEC 15948 §5.3: length, type, data, CRC) up to
// IEND without reading their data, and throws std::runtime_error with the reason when a chunk
// declares more bytes than the file has after its header. Everything else is libpng's to check.
void check_png_chunk_lengths(const std::string& path);

}  // namespace spectra
