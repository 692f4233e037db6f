// The BMP and Radiance HDR decoders behind load_bitmap_file (stb_image, compiled into the core:
// 1 to 32-bit BMP, palettes, RLE; flat and run-length RGBE). Its contract
// (textures/bitmap_file.h) is an image within the limits or a std::runtime_error naming the
// file, with nothing allocated for an image over the limit; anything else is a finding.
#include <cstddef>
#include <cstdint>

#include "bitmap_checks.h"
#include "fuzz_folder.h"
#include "temp_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const spectra::test::TempFolder folder("spectra_fuzz_bmp_hdr");
  static const uint8_t kBmp[] = {'B', 'M'}, kHdr[] = {'#', '?'};
  using namespace spectra::fuzz;
  const bool bmp = starts_with(data, size, kBmp, sizeof kBmp);
  if (!bmp && !starts_with(data, size, kHdr, sizeof kHdr)) return -1;
  const std::string path = write_input_file(folder.path(), bmp ? "input.bmp" : "input.hdr", data, size);
  try {
    // The default limits, as `spectra render` and `spectra serve` use them.
    const spectra::InputLimits limits;
    check_bitmap(spectra::load_bitmap_file(path, limits), limits.max_image_texels);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
