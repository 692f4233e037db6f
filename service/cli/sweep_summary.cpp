#include "sweep_summary.h"

#include <cstdio>
#include <filesystem>

namespace spectra::cli {

void write_sweep_summary(const std::string& out_dir, Manifest& manifest, const std::vector<ContactTile>& tiles,
                         const std::string& program) {
  namespace fs = std::filesystem;
  if (!tiles.empty()) {
    const ContactSheet sheet = make_contact_sheet(tiles);
    for (const std::string& w : sheet.warnings) std::fprintf(stderr, "%s: warning: %s\n", program.c_str(), w.c_str());
    write_png_rgb8((fs::path(out_dir) / "contact_sheet.png").string(), sheet.image);
    manifest.contact_sheet = "contact_sheet.png";
  }
  write_manifest((fs::path(out_dir) / "manifest.json").string(), manifest);
}

}  // namespace spectra::cli
