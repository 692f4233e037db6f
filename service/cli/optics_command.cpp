// `spectra optics`: reflectance and transmittance of a layer stack, as CSV, from the same
// functions the renderer uses (spectra/optics/airy_film.h, spectra/optics/transfer_matrix_stack.h), in double precision.
//
//   spectra optics --ambient N --layer N[,K]:THICKNESS_NM [--layer ...] --substrate N[,K]
//                  --angle DEG --lambda START:STOP:STEP
//
// | flag        | default | meaning                                                          |
// |-------------|---------|------------------------------------------------------------------|
// | --ambient   | 1       | real index of the medium the light comes from (lossless)         |
// | --layer     | none    | n[,k]:thickness_nm, repeatable, listed from the ambient side      |
// | --substrate | needed  | n[,k] of the last medium; without --layer this is a bare interface |
// | --angle     | 0       | incidence angle in the ambient, degrees in [0, 90]               |
// | --lambda    | needed  | vacuum wavelengths START:STOP:STEP in nm (STOP included)          |
//
// Output: `lambda_nm,R_s,R_p,R,T_s,T_p,T`, one row per wavelength. R and T are the unpolarised
// means; T is the power entering the substrate (for an absorbing substrate, what it absorbs).
// Bad input (non-numbers, NaN, n ≤ 0, k < 0, negative thickness, angle outside [0, 90],
// STEP ≤ 0, STOP < START, more than kMaxPoints wavelengths) is a UsageError: exit code 2.
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_args.h"
#include "commands.h"
#include "spectra/optics/transfer_matrix_stack.h"
#include "spectra/optics/airy_film.h"

namespace spectra::cli {
namespace {

constexpr long long kMaxPoints = 1000000;
constexpr long long kMaxLayers = 100000;
constexpr double kMaxIndex = 1e6;
// 1 cm: far beyond any coherent film, and small enough that the phase 2πnd/λ keeps ~1e-6 rad
// of absolute precision in double.
constexpr double kMaxThicknessNm = 1e7;
constexpr double kMaxWavelengthNm = 1e7;

// "n" or "n,k" → n + ik with n > 0 and k ≥ 0.
std::complex<double> parse_index(const std::string& flag, const std::string& text) {
  const size_t comma = text.find(',');
  const std::string what = flag + " '" + text + "'";
  const double n = parse_number(what + ": n", text.substr(0, comma), 0.0, kMaxIndex);
  if (!(n > 0)) throw UsageError(what + ": n must be > 0");
  double k = 0;
  if (comma != std::string::npos) {
    const std::string k_text = text.substr(comma + 1);
    char* end = nullptr;
    const double value = std::strtod(k_text.c_str(), &end);
    if (!k_text.empty() && *end == '\0' && std::isfinite(value) && value < 0)
      throw UsageError(what + ": k = " + k_text + " is negative (absorption needs k >= 0)");
    k = parse_number(what + ": k", k_text, 0.0, kMaxIndex);
  }
  return {n, k};
}

OpticalLayer<double> parse_layer(const std::string& text) {
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos)
    throw UsageError("--layer '" + text + "': expected N[,K]:THICKNESS_NM");
  const std::string thickness_text = text.substr(colon + 1);
  char* end = nullptr;
  const double value = std::strtod(thickness_text.c_str(), &end);
  if (!thickness_text.empty() && *end == '\0' && std::isfinite(value) && value < 0)
    throw UsageError("--layer '" + text + "': thickness " + thickness_text + " nm is negative");
  const double thickness =
      parse_number("--layer '" + text + "': thickness_nm", thickness_text, 0.0, kMaxThicknessNm);
  return {parse_index("--layer", text.substr(0, colon)), thickness};
}

struct WavelengthRange {
  double start, step;
  long long count;
};

WavelengthRange parse_lambda(const std::string& text) {
  const size_t a = text.find(':');
  const size_t b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos || text.find(':', b + 1) != std::string::npos)
    throw UsageError("--lambda '" + text + "': expected START:STOP:STEP in nm");
  const std::string what = "--lambda '" + text + "'";
  const double start = parse_number(what + ": START", text.substr(0, a), 0.0, kMaxWavelengthNm);
  const double stop = parse_number(what + ": STOP", text.substr(a + 1, b - a - 1), 0.0,
                                   kMaxWavelengthNm);
  const double step = parse_number(what + ": STEP", text.substr(b + 1), -kMaxWavelengthNm,
                                   kMaxWavelengthNm);
  if (!(start > 0)) throw UsageError(what + ": START must be > 0 nm");
  if (!(step > 0)) throw UsageError(what + ": STEP must be > 0");
  if (stop < start) throw UsageError(what + ": STOP is below START");
  // STOP is included when it lies on the grid up to rounding (400:700:0.1 has 3001 points).
  const double intervals = (stop - start) / step;
  if (intervals >= double(kMaxPoints))
    throw UsageError(what + ": more than " + std::to_string(kMaxPoints) + " wavelengths");
  return {start, step, (long long)std::floor(intervals * (1 + 1e-12) + 1e-9) + 1};
}

// cos of an angle in degrees with exact values at 0° and 90° (cos(π/2) in double is 6e-17, which
// would make "--angle 90" not quite grazing).
double cos_degrees(double degrees) {
  return std::sin((90.0 - degrees) * 3.14159265358979323846 / 180.0);
}

}  // namespace

int optics_command(int argc, char** argv) {
  ArgReader args(argc, argv, 2);
  double ambient = 1.0, angle = 0.0;
  bool have_ambient = false, have_angle = false, have_substrate = false, have_lambda = false;
  std::complex<double> substrate;
  std::vector<OpticalLayer<double>> layers;
  WavelengthRange range{};
  while (!args.done()) {
    const std::string a = args.next();
    auto once = [&](bool& seen) {
      if (seen) throw UsageError(a + " given twice");
      seen = true;
      return args.value_of(a);
    };
    if (a == "--ambient") {
      const std::string text = once(have_ambient);
      if (text.find(',') != std::string::npos)
        throw UsageError("--ambient '" + text + "': the ambient medium must be lossless (no k)");
      ambient = parse_number("--ambient", text, 0.0, kMaxIndex);
      if (!(ambient > 0)) throw UsageError("--ambient: n must be > 0");
    } else if (a == "--layer") {
      if (layers.size() >= size_t(kMaxLayers))
        throw UsageError("more than " + std::to_string(kMaxLayers) + " layers");
      layers.push_back(parse_layer(args.value_of(a)));
    } else if (a == "--substrate") {
      substrate = parse_index("--substrate", once(have_substrate));
    } else if (a == "--angle") {
      angle = parse_number("--angle", once(have_angle), 0.0, 90.0);
    } else if (a == "--lambda") {
      range = parse_lambda(once(have_lambda));
    } else {
      throw UsageError("unknown option '" + a + "'");
    }
  }
  if (!have_substrate) throw UsageError("--substrate N[,K] is required");
  if (!have_lambda) throw UsageError("--lambda START:STOP:STEP is required");

  const double cos_theta = cos_degrees(angle);
  std::printf("lambda_nm,R_s,R_p,R,T_s,T_p,T\n");
  for (long long i = 0; i < range.count; ++i) {
    const double lambda = range.start + double(i) * range.step;
    const PolarizedRT<double> rt =
        layers.size() == 1
            ? airy_film(cos_theta, ambient, layers[0].ior, layers[0].thickness_nm, substrate,
                        lambda)
            : multilayer(cos_theta, ambient, layers.data(), layers.size(), substrate, lambda);
    std::printf("%.10g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", lambda, rt.R_s, rt.R_p, rt.R(),
                rt.T_s, rt.T_p, rt.T());
  }
  return std::fflush(stdout) == 0 ? 0 : 1;
}

}  // namespace spectra::cli
