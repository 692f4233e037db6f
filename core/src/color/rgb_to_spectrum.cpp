#include "spectra/color/rgb_to_spectrum.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "spectra/color/cie.h"

// The table written by tools/rgb2spec_opt.cpp (format documented there), embedded by the
// assembler file that tools/CMakeLists.txt generates (`.incbin`).
extern "C" const unsigned char spectra_rgb2spec_table_data[];
extern "C" const std::uint64_t spectra_rgb2spec_table_size;

namespace spectra {

namespace {

constexpr char kMagic[8] = {'S', 'P', 'R', 'G', 'B', '2', 'S', '\0'};
constexpr std::uint32_t kFormatVersion = 1;
constexpr std::size_t kHeaderBytes = 16;

// S(x) = ½ + x / (2√(1 + x²)). For x < 0 it equals ½ / (q (q − x)) with q = √(1 + x²), whose
// terms are both positive: no cancellation for the dark tail, where x ≪ 0 and S(x) ≈ 1/(4x²).
// |x| beyond 1e150 (including ±inf, the exact black and white of a grey) gives exactly 0 or 1
// instead of inf/inf.
double sigmoid(double x) {
  if (std::isnan(x)) return x;
  const double ax = std::fabs(x);
  if (ax > 1e150) return x > 0 ? 1.0 : 0.0;
  const double q = std::sqrt(1 + ax * ax);
  const double tail = 0.5 / (q * (q + ax));  // S(−|x|)
  return x < 0 ? tail : 1 - tail;
}

// S⁻¹(v) = (v − ½) / √(v (1 − v)): the constant polynomial whose spectrum is the grey v.
SigmoidPolynomial grey_polynomial(float v) {
  const double inf = std::numeric_limits<double>::infinity();
  const double vd = v;
  const double c2 = vd <= 0 ? -inf : vd >= 1 ? inf : (vd - 0.5) / std::sqrt(vd * (1 - vd));
  return {0.0f, 0.0f, float(c2)};
}

float clamp01(float v) { return v > 0 ? (v < 1 ? v : 1.0f) : 0.0f; }  // NaN → 0

struct Table {
  int res = 0;
  std::vector<float> z_nodes;  // res increasing nodes of the largest component, 0 to 1
  std::vector<float> coeffs;   // [3][res (z)][res (y)][res (x)][3]

  Table(const unsigned char* data, std::uint64_t size) {
    auto fail = [](const std::string& why) {
      return std::runtime_error(
          "embedded RGB-to-spectrum table (from tools/rgb2spec_opt or SPECTRA_RGB2SPEC_TABLE): " +
          why);
    };
    if (size < kHeaderBytes) throw fail("only " + std::to_string(size) + " bytes");
    if (std::memcmp(data, kMagic, sizeof kMagic) != 0) throw fail("not a table (bad magic)");
    std::uint32_t header[2];
    std::memcpy(header, data + sizeof kMagic, sizeof header);
    if (header[0] != kFormatVersion)
      throw fail("format version " + std::to_string(header[0]) + ", expected " +
                 std::to_string(kFormatVersion));
    if (header[1] < 2 || header[1] > 1024)
      throw fail("resolution " + std::to_string(header[1]) + " outside [2, 1024]");
    res = int(header[1]);
    const std::uint64_t n_coeffs = 3ull * res * res * res * 3;
    const std::uint64_t expected = kHeaderBytes + sizeof(float) * (std::uint64_t(res) + n_coeffs);
    if (size != expected)
      throw fail(std::to_string(size) + " bytes, expected " + std::to_string(expected) +
                 " for resolution " + std::to_string(res));
    z_nodes.resize(res);
    coeffs.resize(n_coeffs);
    std::memcpy(z_nodes.data(), data + kHeaderBytes, sizeof(float) * res);
    std::memcpy(coeffs.data(), data + kHeaderBytes + sizeof(float) * res,
                sizeof(float) * n_coeffs);
    if (z_nodes.front() != 0.0f || z_nodes.back() != 1.0f)
      throw fail("z nodes do not span [0, 1]");
    for (int k = 1; k < res; ++k)
      if (!(z_nodes[k] > z_nodes[k - 1])) throw fail("z nodes are not increasing");
    for (float c : coeffs)
      if (!std::isfinite(c)) throw fail("non-finite coefficient");
  }

  const float* at(int table, int zi, int yi, int xi) const {
    return &coeffs[((((std::size_t(table) * res + zi) * res + yi) * res) + xi) * 3];
  }
};

const Table& embedded_table_data() {
  static const Table table(spectra_rgb2spec_table_data, spectra_rgb2spec_table_size);
  return table;
}

}  // namespace

float SigmoidPolynomial::operator()(float lambda_nm) const {
  // Double precision: at λ ≈ 800 nm the three terms can be 1e4 times larger than their sum.
  const double l = lambda_nm;
  return float(sigmoid((double(c0) * l + double(c1)) * l + double(c2)));
}

SampledSpectrum SigmoidPolynomial::sample(const SampledWavelengths& w) const {
  // The per-sample form, in float so that the four wavelengths vectorise. Re-centring the
  // polynomial at 595 nm (in double, once) shrinks its terms tenfold, so float evaluation loses
  // less than 1e-6 of x; the sigmoid 0.5 + x/(2√(1+x²)) is then exact to ~6e-8 absolute.
  // Clamping |x| to 1e18 keeps x² finite, and S(±1e18) rounds to exactly 1 or 0.
  constexpr double kCenterNm = 595.0;
  const float a = c0;
  const float b = float(double(c1) + 2.0 * double(c0) * kCenterNm);
  const float c = float(double(c2) + (double(c1) + double(c0) * kCenterNm) * kCenterNm);
  SampledSpectrum s;
  for (int i = 0; i < kNumWavelengths; ++i) {
    const float t = w.lambda_nm(i) - float(kCenterNm);
    const float x = std::clamp((a * t + b) * t + c, -1e18f, 1e18f);
    s[i] = 0.5f + 0.5f * x / std::sqrt(1.0f + x * x);
  }
  return s;
}

float SigmoidPolynomial::max_value() const {
  // S is increasing, so the maximum is S of the polynomial's maximum over the interval: at an
  // end point, or at the vertex −c1 / (2 c0) when the parabola opens downwards.
  auto p = [this](double l) { return (double(c0) * l + double(c1)) * l + double(c2); };
  double m = std::max(p(kLambdaMinNm), p(kLambdaMaxNm));
  if (c0 < 0) {
    const double vertex_nm = -double(c1) / (2.0 * double(c0));
    if (vertex_nm > kLambdaMinNm && vertex_nm < kLambdaMaxNm) m = std::max(m, p(vertex_nm));
  }
  return float(sigmoid(m));
}

const RgbToSpectrumTable& RgbToSpectrumTable::srgb() {
  static const RgbToSpectrumTable table;
  embedded_table_data();  // parse and validate on first use
  return table;
}

SigmoidPolynomial RgbToSpectrumTable::fetch(Vec3 rgb) const {
  rgb = {clamp01(rgb.x), clamp01(rgb.y), clamp01(rgb.z)};
  // Exact greys (black and white included) are constant spectra: the table would give them only
  // up to the fit tolerance and the interpolation error.
  if (rgb.x == rgb.y && rgb.y == rgb.z) return grey_polynomial(rgb.x);

  const Table& t = embedded_table_data();
  // As in Jakob & Hanika 2019: the table of the largest component i, indexed by
  // (rgb[i+1] / rgb[i], rgb[i+2] / rgb[i], rgb[i]). rgb[i] > 0 here, as not all are equal.
  int i = 0;
  for (int c = 1; c < 3; ++c)
    if (rgb[c] > rgb[i]) i = c;
  const float z = rgb[i];
  const float last = float(t.res - 1);
  const float x = rgb[(i + 1) % 3] / z * last;
  const float y = rgb[(i + 2) % 3] / z * last;
  const int xi = std::min(int(x), t.res - 2);
  const int yi = std::min(int(y), t.res - 2);
  const int zi = std::clamp(
      int(std::upper_bound(t.z_nodes.begin(), t.z_nodes.end(), z) - t.z_nodes.begin()) - 1, 0,
      t.res - 2);
  const float fx = x - float(xi);
  const float fy = y - float(yi);
  const float fz = (z - t.z_nodes[zi]) / (t.z_nodes[zi + 1] - t.z_nodes[zi]);

  float c[3] = {0, 0, 0};
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const float w =
            (dx ? fx : 1 - fx) * (dy ? fy : 1 - fy) * (dz ? fz : 1 - fz);
        const float* node = t.at(i, zi + dz, yi + dy, xi + dx);
        for (int j = 0; j < 3; ++j) c[j] += w * node[j];
      }
  return {c[0], c[1], c[2]};
}

RgbReflectanceSpectrum::RgbReflectanceSpectrum(Vec3 rgb)
    : poly(RgbToSpectrumTable::srgb().fetch(rgb)) {}

RgbIlluminantSpectrum::RgbIlluminantSpectrum(Vec3 rgb) {
  // An emission cannot be negative: negative and NaN components are taken as 0. Components are
  // capped at half the largest float so that the scale stays finite.
  auto component = [](float v) {
    const float max_component = std::numeric_limits<float>::max() / 2;
    return v > 0 ? (v < max_component ? v : max_component) : 0.0f;
  };
  const Vec3 e = {component(rgb.x), component(rgb.y), component(rgb.z)};
  const float m = max_component(e);
  if (!(m > 0)) {
    poly = grey_polynomial(0.0f);  // black, with no division by a zero scale
    scale = 0;
    return;
  }
  // Mitsuba 3 (srgb_d65 spectra): halving the largest component keeps the upsampled reflectance
  // away from the saturated edge of the table, where the sigmoid becomes a box.
  scale = 2 * m;
  poly = RgbToSpectrumTable::srgb().fetch(e / scale);
}

SampledSpectrum RgbIlluminantSpectrum::sample(const SampledWavelengths& w) const {
  SampledSpectrum s;
  for (int i = 0; i < kNumWavelengths; ++i) {
    const float lambda_nm = w.lambda_nm(i);
    s[i] = cie::d65_normalized(lambda_nm);
  }
  return s * poly.sample(w) * scale;
}

}  // namespace spectra
