// Spectral EXR writer: the layout of Fichet, Pacanowski and Wilkie, "An OpenEXR Layout for
// Spectral Images", JCGT 10(3), 2021. Emissive, unpolarised data lives in the Stokes layer
// "S0"; each channel is named by its wavelength with a comma as the decimal separator (a dot is
// OpenEXR's layer separator), matching the paper's channel regular expression
//   ^S([0-3])\.(\d*,?\d*([Ee][+-]?\d+)?)(Y|Z|E|P|T|G|M|k|h|da|d|c|m|u|n|p)?(m|Hz)$
#include <stdexcept>
#include <string>

#include "render/exr_io.h"
#include "spectra/render/film.h"

namespace spectra {

namespace {
constexpr const char* kLayoutVersionAttribute = "spectralLayoutVersion";
constexpr const char* kEmissiveUnitsAttribute = "emissiveUnits";
}  // namespace

std::string spectral_channel_name(double wavelength_nm) {
  // Six decimals, as the authors' reference implementation (std::to_string) writes them. The
  // decimal point is whatever the C locale uses, so normalise both spellings to a comma.
  std::string number = std::to_string(wavelength_nm);
  for (char& c : number)
    if (c == '.') c = ',';
  return "S0." + number + "nm";
}

void write_spectral_exr(const std::string& path, const RgbImage& rgb,
                        const std::vector<float>& spectral, int bins,
                        const std::map<std::string, std::string>& attributes) {
  const std::string what = "write_spectral_exr";
  if (bins < 1 || bins > kMaxSpectralBins)
    throw std::invalid_argument(what + " '" + path + "': bins " + std::to_string(bins) +
                                " must be in [1, " + std::to_string(kMaxSpectralBins) + "]");
  detail::check_image_size(what, path, rgb.width, rgb.height, rgb.pixels.size(), 3);
  detail::check_image_size(what, path, rgb.width, rgb.height, spectral.size(), size_t(bins));

  std::map<std::string, std::string> all = attributes;
  for (const char* reserved : {kLayoutVersionAttribute, kEmissiveUnitsAttribute})
    if (all.count(reserved))
      throw std::invalid_argument(what + " '" + path + "': attribute '" + reserved +
                                  "' is set by the spectral layout itself");
  all[kLayoutVersionAttribute] = "1.0";
  // The layout's unit string for emissive data, as pbrt-v4's SpectralFilm writes it too. The
  // channels hold spectral radiance, i.e. these units per nm of wavelength: the mean over each
  // bin (see FilmTile::add_sample).
  all[kEmissiveUnitsAttribute] = "W.m^-2.sr^-1";

  std::vector<detail::ExrSliceView> slices;
  const char* rgb_names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) slices.push_back({rgb_names[c], rgb.pixels.data() + c, 3});
  const double bin_width_nm = double(kLambdaMaxNm - kLambdaMinNm) / bins;
  for (int b = 0; b < bins; ++b) {
    const double centre_nm = double(kLambdaMinNm) + (b + 0.5) * bin_width_nm;
    slices.push_back({spectral_channel_name(centre_nm), spectral.data() + b, size_t(bins)});
  }
  detail::write_float_exr(what, path, rgb.width, rgb.height, slices, all);
}

}  // namespace spectra
