// The film plugins: `hdrfilm` (and Mitsuba's spectral film names), which fix the image size, the
// spectral output bins and the reconstruction filter (rfilter_plugins.cpp).
#include <cstdint>
#include <string>

#include "spectra/render/film.h"
#include "spectra/scene/input_limits.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

// Limits that keep a hostile or mistyped scene from exhausting memory.
constexpr int64_t kMaxFilmSide = 16384;
constexpr int64_t kMaxFilmPixels = int64_t(1) << 28;
constexpr int64_t kMaxSpectralBins = 470;

// Mitsuba's output options, accepted where they name what spectra writes (a float32 OpenEXR),
// refused otherwise: a scene asking for a PNG or half floats must not silently get an EXR.
void check_output_options(const SceneNode& node, BuildContext& context) {
  const std::string pixel_format = node.get_string("pixel_format", "rgb");
  if (pixel_format == "rgba") {
    context.warn(node.find("pixel_format")->loc.to_string() + ": " + node.describe() +
                 ": parameter 'pixel_format': 'rgba' is written as rgb (spectra writes no alpha channel)");
  } else if (pixel_format != "rgb") {
    node.fail("pixel_format", "'" + pixel_format + "' is not supported (use rgb or rgba)");
  }
  const std::string component_format = node.get_string("component_format", "float32");
  if (component_format != "float32")
    node.fail("component_format", "'" + component_format + "' is not supported: spectra writes float32 only");
  const std::string file_format = node.get_string("file_format", "openexr");
  if (file_format != "openexr" && file_format != "exr")
    node.fail("file_format", "'" + file_format + "' is not supported: spectra writes OpenEXR (and, from the " +
                                 "command line, a PNG preview beside it)");
  if (node.get_bool("banner", false)) node.fail("banner", "true is not supported: spectra draws no banner");
  if (const Property* p = node.find("high_quality_edges")) {
    // A Mitsuba 2 property that Mitsuba 3 rejects; accepted so older scenes load.
    context.warn(p->loc.to_string() + ": hdrfilm parameter 'high_quality_edges' (Mitsuba 2) is ignored");
  }
}

PixelFilter filter_of(const SceneNode& node) {
  std::shared_ptr<SceneNode> rfilter;
  for (const auto& child : node.children)
    if (child->category == "rfilter") rfilter = child, child->used = true;
  // Mitsuba 3's default reconstruction filter is a gaussian.
  return rfilter ? rfilter_plugins().build(*rfilter) : PixelFilter::gaussian(0.5f);
}

FilmSettings build_hdrfilm(const SceneNode& node, BuildContext& context) {
  const int64_t width = node.get_int("width", 768), height = node.get_int("height", 576);
  if (width <= 0 || height <= 0) node.fail("", "width and height must be positive");
  if (width > kMaxFilmSide || height > kMaxFilmSide || width * height > kMaxFilmPixels)
    node.fail("", "resolution " + std::to_string(width) + "x" + std::to_string(height) + " exceeds the limit of " +
                      std::to_string(kMaxFilmSide) + " pixels per side and " + std::to_string(kMaxFilmPixels) +
                      " pixels in all");
  FilmSettings film;
  film.width = int(width);
  film.height = int(height);
  check_output_options(node, context);
  const int64_t bins = node.get_int("spectral_bins", 0);
  if (bins < 0 || bins > kMaxSpectralBins) node.fail("spectral_bins", "must lie in [0, 470]");
  film.spectral_bins = int(bins);
  // Film::xyzw_ accumulates X, Y, Z and weight as doubles, the developed image is float RGB,
  // and each spectral bin is a float accumulated and a float developed (film.h).
  const uint64_t film_bytes = uint64_t(width) * uint64_t(height) *
                              (4 * sizeof(double) + 3 * sizeof(float) + 2 * sizeof(float) * film.spectral_bins);
  if (const std::string excess = claim_scene_bytes(node.limits, film_bytes, "the film's pixel buffers"); !excess.empty())
    node.fail("", excess);
  film.filter = filter_of(node);
  return film;
}

}  // namespace

Plugin<FilmFactory> hdrfilm_plugin() {
  return {"hdrfilm",
          build_hdrfilm,
          "The image: linear Rec.709 RGB as float32 OpenEXR, optionally with spectral bins (Fichet et al. 2021 "
          "layout); a nested rfilter (default gaussian, stddev 0.5) reconstructs the pixels.",
          {{"width", "integer", "768", "pixels across, in [1, 16384]"},
           {"height", "integer", "576", "pixels down, in [1, 16384]; at most 2^28 pixels in all"},
           {"spectral_bins", "integer", "0", "equal bins over 360–830 nm written to a spectral EXR; 0: none"},
           {"pixel_format", "string", "rgb", "rgb; rgba is written as rgb, with a warning"},
           {"component_format", "string", "float32", "float32 only (anything else is an error)"},
           {"file_format", "string", "openexr", "openexr (or exr) only (anything else is an error)"},
           {"banner", "boolean", "false", "false only: spectra draws no banner"},
           {"high_quality_edges", "boolean", "—", "Mitsuba 2's option: ignored, with a warning"}},
          {"specfilm", "spectralfilm"}};
}

}  // namespace spectra
