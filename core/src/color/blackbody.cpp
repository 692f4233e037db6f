#include "spectra/color/blackbody.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "spectra/color/cie.h"

namespace spectra {

namespace {

// Second radiation constant c₂ = hc / k_B in nm·K (≈ 1.438777e7).
constexpr double kC2_nmK = kPlanckConstant_Js * kSpeedOfLight_m_per_s / kBoltzmannConstant_J_per_K * 1e9;
// 2hc² in W·m²·sr⁻¹, times 1e-9 (per metre → per nm of the density) and 1e45 (λ⁵ in nm⁵ instead
// of m⁵): B = kC1_nm / λ_nm⁵ / (e^x − 1) in W·m⁻²·sr⁻¹·nm⁻¹.
constexpr double kC1_nm = 2.0 * kPlanckConstant_Js * kSpeedOfLight_m_per_s * kSpeedOfLight_m_per_s * 1e-9 * 1e45;

constexpr double kMinTemperature_K = 1.0, kMaxTemperature_K = 1e7;
// Luminance normalisation quadrature step: B varies by e^(c₂/(λ²T)·Δλ) per step, which at 1 K is
// steep (~0.1 per 0.1 nm near 830 nm); the trapezoid rule in λ with a log-sum-exp keeps it exact
// enough (relative error ~1e-6 above 1000 K) while never underflowing.
constexpr double kQuadratureStep_nm = 0.1;

// Root of x = 5(1 − e^(−x)): where d/dλ of λ⁻⁵/(e^(c₂/λT) − 1) vanishes. Newton from 5 converges
// in 4 steps to double precision (f' = 1 − 5e^(−x) ≈ 0.97 there).
double wien_x5() {
  static const double x5 = [] {
    double x = 5.0;
    for (int i = 0; i < 8; ++i) x -= (x - 5.0 * (1.0 - std::exp(-x))) / (1.0 - 5.0 * std::exp(-x));
    return x;
  }();
  return x5;
}

// ln B without argument checks (callers guarantee λ, T finite and positive).
double log_planck_unchecked(double lambda_nm, double temperature_K) {
  const double x = kC2_nmK / (lambda_nm * temperature_K);
  // e^x − 1 = e^x (1 − e^(−x)); −expm1(−x) keeps full precision for small x (Rayleigh–Jeans).
  return std::log(kC1_nm) - 5.0 * std::log(lambda_nm) - x - std::log(-std::expm1(-x));
}

const char* normalization_name(BlackbodyNormalization n) {
  switch (n) {
    case BlackbodyNormalization::Raw: return "none";
    case BlackbodyNormalization::PeakOne: return "peak";
    case BlackbodyNormalization::Luminance: return "luminance";
  }
  return "?";
}

std::string number(double v) {
  std::ostringstream os;
  os.precision(9);
  os << v;
  return os.str();
}

class BlackbodySpectrum final : public Spectrum {
 public:
  BlackbodySpectrum(double temperature_K, BlackbodyNormalization normalization, double scale)
      : temperature_K_(temperature_K), normalization_(normalization), scale_(scale) {
    if (!std::isfinite(temperature_K) || temperature_K < kMinTemperature_K || temperature_K > kMaxTemperature_K)
      throw std::invalid_argument("blackbody: parameter 'temperature' must be finite and in [1, 1e7] K (got " +
                                  number(temperature_K) + ")");
    if (!std::isfinite(scale) || scale < 0)
      throw std::invalid_argument("blackbody: parameter 'scale' must be finite and non-negative (got " +
                                  number(scale) + ")");
    // B is unimodal in λ, so its maximum over the range is at Wien's peak or the nearer end.
    peak_nm_ = std::clamp(wien_peak_wavelength_nm(temperature_K), double(kLambdaMinNm), double(kLambdaMaxNm));
    double log_norm = 0;  // ln N: the spectrum is scale · B / N
    switch (normalization) {
      case BlackbodyNormalization::Raw: log_norm = 0; break;
      case BlackbodyNormalization::PeakOne: log_norm = log_planck_unchecked(peak_nm_, temperature_K); break;
      case BlackbodyNormalization::Luminance: log_norm = log_luminance(temperature_K); break;
    }
    log_k_ = std::log(kC1_nm) - log_norm;
    fast_k_ = log_k_ < 700;
    k_ = fast_k_ ? std::exp(log_k_) : 0;
    const double max_value = scale * std::exp(log_planck_unchecked(peak_nm_, temperature_K) - log_norm);
    if (!(max_value <= double(FLT_MAX)))
      throw std::invalid_argument("blackbody: parameter 'scale' (" + number(scale) +
                                  ") makes the spectrum exceed the float range at " + number(temperature_K) + " K");
    max_value_ = float(max_value);
  }

  SampledSpectrum sample(const SampledWavelengths& w) const override {
    SampledSpectrum s;
    for (int i = 0; i < kNumWavelengths; ++i) s[i] = eval(w.lambda_nm(i));
    return s;
  }

  float eval(float lambda_nm) const override {
    // Mitsuba 3 masks its blackbody to the CIE range; the renderer never samples outside it.
    if (!(lambda_nm >= kLambdaMinNm && lambda_nm <= kLambdaMaxNm)) return 0.0f;
    const double l = lambda_nm, x = kC2_nmK / (l * temperature_K_);
    const double l2 = l * l, l5 = l2 * l2 * l;
    // scale·B/N = scale·e^(ln K − x) / (λ⁵ (1 − e^(−x))): the exponent never exceeds ln(max·λ⁵),
    // so nothing overflows, and e^(−x) replaces e^x so large x only underflows towards 0.
    // For 0.5 < x < 700 (T below ~35,000 K at 830 nm) 1 − e^(−x) is formed without cancellation
    // from the same exponential, one transcendental call instead of two, and e^(−x) and K are
    // normal doubles (fast_k_); elsewhere expm1 and the exponent of the quotient keep it exact.
    if (fast_k_ && x > 0.5 && x < 700) {
      const double t = std::exp(-x);
      return float(scale_ * k_ * t / (l5 * (1.0 - t)));
    }
    return float(scale_ * std::exp(log_k_ - x) / (l5 * -std::expm1(-x)));
  }

  float max_value() const override { return max_value_; }

  std::string to_string() const override {
    return "blackbody(temperature=" + number(temperature_K_) + " K, normalize=" +
           normalization_name(normalization_) + ", scale=" + number(scale_) + ")";
  }

 private:
  // ln(∫B ȳ dλ / ∫ȳ dλ) over 360–830 nm by the trapezoid rule, summed as a log-sum-exp so that
  // the integral is representable even where B itself underflows double (T of a few K).
  static double log_luminance(double temperature_K) {
    const int n = int(std::lround((double(kLambdaMaxNm) - double(kLambdaMinNm)) / kQuadratureStep_nm));
    std::vector<double> terms;
    terms.reserve(size_t(n) + 1);
    double top = -INFINITY;
    for (int i = 0; i <= n; ++i) {
      const double l = double(kLambdaMinNm) + kQuadratureStep_nm * i;
      const double y = cie::xyz_bar(float(l)).y;
      if (!(y > 0)) continue;
      const double weight = (i == 0 || i == n) ? 0.5 * kQuadratureStep_nm : kQuadratureStep_nm;
      const double t = log_planck_unchecked(l, temperature_K) + std::log(y * weight);
      terms.push_back(t);
      top = std::max(top, t);
    }
    double sum = 0;
    for (double t : terms) sum += std::exp(t - top);
    return top + std::log(sum) - std::log(cie::y_integral());
  }

  double temperature_K_;
  BlackbodyNormalization normalization_;
  double scale_;
  double peak_nm_ = 0;
  double log_k_ = 0;  // ln(c₁ / N), c₁ in nm units
  double k_ = 0;      // c₁ / N, when fast_k_
  bool fast_k_ = false;
  float max_value_ = 0;
};

void check_arguments(double lambda_nm, double temperature_K) {
  if (!std::isfinite(lambda_nm) || !(lambda_nm > 0))
    throw std::invalid_argument("planck_radiance: wavelength must be finite and positive (got " + number(lambda_nm) +
                                " nm)");
  if (!std::isfinite(temperature_K) || !(temperature_K > 0))
    throw std::invalid_argument("planck_radiance: temperature must be finite and positive (got " +
                                number(temperature_K) + " K)");
  // x = c₂/(λT) must not underflow to 0 (the Rayleigh–Jeans limit would then be 1/0).
  if (!(kC2_nmK / (lambda_nm * temperature_K) > 0))
    throw std::invalid_argument("planck_radiance: λ·T = " + number(lambda_nm * temperature_K) +
                                " nm·K is beyond the representable range");
}

}  // namespace

double log_planck_radiance(double lambda_nm, double temperature_K) {
  check_arguments(lambda_nm, temperature_K);
  return log_planck_unchecked(lambda_nm, temperature_K);
}

double planck_radiance(double lambda_nm, double temperature_K) {
  return std::exp(log_planck_radiance(lambda_nm, temperature_K));
}

double wien_peak_wavelength_nm(double temperature_K) { return kC2_nmK / (wien_x5() * temperature_K); }

std::shared_ptr<Spectrum> make_blackbody_spectrum(double temperature_K, BlackbodyNormalization normalization,
                                                  double scale) {
  return std::make_shared<BlackbodySpectrum>(temperature_K, normalization, scale);
}

}  // namespace spectra
