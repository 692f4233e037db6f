#pragma once
// Internal: how libpng's errors reach our PNG reader (textures/bitmap_file.cpp) and writer
// (image.cpp). libpng reports an error by calling the handler given to png_create_*_struct, which
// must not return: ours copies the message into the PngStatus passed there as the error pointer
// and longjmps back to the caller's setjmp(png_jmpbuf(png)), which then reports the message with
// the file's path.
#include <png.h>

namespace spectra::detail {

struct PngStatus {
  char message[256] = "unknown libpng error";
};

// The error handler: stores `message` in the PngStatus of png_get_error_ptr(png), then
// png_longjmp. The caller's frame must own no C++ object whose destructor the jump could skip.
void png_error_handler(png_structp png, png_const_charp message);

// Warnings (an unknown chunk, a CRC fixed up by libpng, ...) do not stop a read or a write and
// are not reported.
void png_warning_handler(png_structp png, png_const_charp message);

}  // namespace spectra::detail
