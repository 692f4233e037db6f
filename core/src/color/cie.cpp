#include "spectra/color/cie.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "spectra/color/embedded_data.h"

namespace spectra::cie {

namespace {

struct Tables {
  // 1 nm CMFs from 360 nm.
  std::vector<Vec3> xyz;  // interleaved, so the film needs one lookup per wavelength
  double y_integral = 0;
  // 5 nm D65 from its first wavelength.
  float d65_first_nm = 0, d65_step_nm = 5;
  std::vector<float> d65;
  double d65_normalization = 1;  // ∫ȳ / ∫ d65·ȳ

  Tables() {
    const CsvTable cmf = embedded_table("cie1931_2deg_xyz_1nm.csv");
    for (const auto& row : cmf.rows) {
      y_integral += row[2];  // 1 nm steps
      xyz.push_back(Vec3(float(row[1]), float(row[2]), float(row[3])));
    }
    const CsvTable d = embedded_table("cie_d65_5nm.csv");
    d65_first_nm = float(d.rows.front()[0]);
    d65_step_nm = float(d.rows[1][0] - d.rows[0][0]);
    for (const auto& row : d.rows) d65.push_back(float(row[1]));
    double d65_y = 0;
    for (int i = 0; i < int(xyz.size()); ++i) d65_y += double(d65_raw(360.0f + i)) * xyz[i].y;
    d65_normalization = y_integral / d65_y;
  }

  float d65_raw(float lambda_nm) const {
    const float t = (lambda_nm - d65_first_nm) / d65_step_nm;
    if (t <= 0) return d65.front();
    const int i = int(t);
    if (i >= int(d65.size()) - 1) return d65.back();
    const float f = t - i;
    return d65[i] * (1 - f) + d65[i + 1] * f;
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}


}  // namespace

double y_integral() { return tables().y_integral; }

Vec3 xyz_bar(float lambda_nm) {
  const std::vector<Vec3>& table = tables().xyz;
  const float t = lambda_nm - kLambdaMinNm;
  if (!(t >= 0) || t > float(table.size() - 1)) return {};
  const int i = std::min(int(t), int(table.size()) - 2);
  const float f = t - float(i);
  return table[i] * (1 - f) + table[i + 1] * f;
}

float d65(float lambda_nm) { return tables().d65_raw(lambda_nm); }

float d65_normalized(float lambda_nm) {
  const Tables& t = tables();
  return float(t.d65_raw(lambda_nm) * t.d65_normalization);
}

Vec3 xyz_from_samples(const SampledSpectrum& radiance, const SampledWavelengths& wavelengths) {
  return XyzFromSamples(wavelengths).xyz(radiance);
}

XyzFromSamples::XyzFromSamples(const SampledWavelengths& wavelengths) {
  for (int i = 0; i < kNumWavelengths; ++i) {
    pdf_[i] = wavelengths.pdf(i);
    if (pdf_[i] != 0.0f) bar_[i] = xyz_bar(wavelengths.lambda_nm(i));
  }
}

Vec3 XyzFromSamples::xyz(const SampledSpectrum& radiance) const {
  Vec3 xyz;
  for (int i = 0; i < kNumWavelengths; ++i) {
    if (pdf_[i] == 0.0f) continue;
    xyz += bar_[i] * (radiance[i] / pdf_[i]);
  }
  return xyz * float(1.0 / (kNumWavelengths * y_integral()));
}

// IEC 61966-2-1 (sRGB), derived from the Rec. 709 primaries and the D65 white point.
Vec3 xyz_to_linear_srgb(Vec3 c) {
  return {3.2404542f * c.x - 1.5371385f * c.y - 0.4985314f * c.z,
          -0.9692660f * c.x + 1.8760108f * c.y + 0.0415560f * c.z,
          0.0556434f * c.x - 0.2040259f * c.y + 1.0572252f * c.z};
}

Vec3 linear_srgb_to_xyz(Vec3 c) {
  return {0.4124564f * c.x + 0.3575761f * c.y + 0.1804375f * c.z,
          0.2126729f * c.x + 0.7151522f * c.y + 0.0721750f * c.z,
          0.0193339f * c.x + 0.1191920f * c.y + 0.9503041f * c.z};
}

}  // namespace spectra::cie
