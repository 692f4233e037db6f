#pragma once
// What `spectra submit` and `spectra sweep gather` write beside the images of a sweep, the same
// way: contact_sheet.png from the points' previews (when there are any) and manifest.json.
#include <string>
#include <vector>

#include "contact_sheet.h"
#include "manifest.h"

namespace spectra::cli {

// Sets manifest.contact_sheet when the sheet is written. Warnings (no font) go to stderr after
// `program` ("spectra submit"). std::runtime_error when a file cannot be written.
void write_sweep_summary(const std::string& out_dir, Manifest& manifest, const std::vector<ContactTile>& tiles,
                         const std::string& program);

}  // namespace spectra::cli
