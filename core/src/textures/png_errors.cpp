#include "textures/png_errors.h"

#include <cstdio>

namespace spectra::detail {

void png_error_handler(png_structp png, png_const_charp message) {
  auto* status = static_cast<PngStatus*>(png_get_error_ptr(png));
  std::snprintf(status->message, sizeof status->message, "%s", message ? message : "?");
  png_longjmp(png, 1);
}

void png_warning_handler(png_structp, png_const_charp) {}

}  // namespace spectra::detail
