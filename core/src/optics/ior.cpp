#include "spectra/optics/ior.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "spectra/color/embedded_data.h"

namespace spectra {
namespace {

// The renderer's wavelength range (ARCHITECTURE.md, spectral conventions).
constexpr double kMinWavelength_nm = 360.0;
constexpr double kMaxWavelength_nm = 830.0;

std::string format_double(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

[[noreturn]] void invalid(const std::string& where, const std::string& parameter, double value,
                          const std::string& reason) {
  throw std::invalid_argument(where + ": parameter " + parameter + " = " + format_double(value) +
                              " " + reason);
}

void require_finite(const std::string& where, const std::string& parameter, double value) {
  if (!std::isfinite(value)) invalid(where, parameter, value, "is not a finite number");
}

class ConstantIor final : public IorSpectrum {
 public:
  explicit ConstantIor(double eta) : IorSpectrum(false), eta_(eta) {}
  double eta(double) const override { return eta_; }
  std::string to_string() const override { return "constant(eta=" + format_double(eta_) + ")"; }

 private:
  double eta_;
};

class CauchyIor final : public IorSpectrum {
 public:
  CauchyIor(double A, double B_nm2) : IorSpectrum(B_nm2 != 0.0), A_(A), B_nm2_(B_nm2) {}
  double eta(double lambda_nm) const override {
    return A_ + B_nm2_ / (lambda_nm * lambda_nm);
  }
  std::string to_string() const override {
    return "cauchy(A=" + format_double(A_) + ", B=" + format_double(B_nm2_) + " nm^2)";
  }

 private:
  double A_, B_nm2_;
};

class TabulatedIor final : public IorSpectrum {
 public:
  TabulatedIor(std::vector<double> lambda_nm, std::vector<double> eta)
      : IorSpectrum(std::any_of(eta.begin(), eta.end(), [&](double n) { return n != eta[0]; })),
        lambda_nm_(std::move(lambda_nm)), eta_(std::move(eta)) {}
  double eta(double lambda_nm) const override {
    if (!(lambda_nm > lambda_nm_.front())) return eta_.front();  // also NaN: never extrapolate
    if (lambda_nm >= lambda_nm_.back()) return eta_.back();
    const size_t i = size_t(std::upper_bound(lambda_nm_.begin(), lambda_nm_.end(), lambda_nm) -
                            lambda_nm_.begin());
    const double t = (lambda_nm - lambda_nm_[i - 1]) / (lambda_nm_[i] - lambda_nm_[i - 1]);
    return eta_[i - 1] + t * (eta_[i] - eta_[i - 1]);
  }
  std::string to_string() const override {
    return "tabulated(" + std::to_string(lambda_nm_.size()) + " samples, " +
           format_double(lambda_nm_.front()) + "-" + format_double(lambda_nm_.back()) + " nm)";
  }

 private:
  std::vector<double> lambda_nm_, eta_;
};

class SellmeierIor final : public IorSpectrum {
 public:
  // Only terms with B != 0. A term with C = 0 is a constant B (a resonance at λ = 0), so only
  // terms with C != 0 make the index depend on λ.
  SellmeierIor(std::vector<double> B, std::vector<double> C_um2, std::string name)
      : IorSpectrum(std::any_of(C_um2.begin(), C_um2.end(), [](double c) { return c != 0; })),
        B_(std::move(B)), C_um2_(std::move(C_um2)),
        name_(std::move(name)) {}

  double n_squared(double lambda_nm) const {
    const double lambda_um = lambda_nm * 1e-3;
    const double x = lambda_um * lambda_um;
    double n2 = 1.0;
    for (size_t i = 0; i < B_.size(); ++i) n2 += B_[i] * x / (x - C_um2_[i]);
    return n2;
  }
  double eta(double lambda_nm) const override { return std::sqrt(n_squared(lambda_nm)); }
  std::string to_string() const override {
    if (!name_.empty()) return "glass(" + name_ + ")";
    std::string s = "sellmeier(";
    for (size_t i = 0; i < B_.size(); ++i)
      s += (i ? ", " : "") + std::string("B=") + format_double(B_[i]) +
           " C=" + format_double(C_um2_[i]) + " um^2";
    return s + ")";
  }

 private:
  std::vector<double> B_, C_um2_;
  std::string name_;
};

std::shared_ptr<const IorSpectrum> sellmeier(const std::vector<double>& B,
                                             const std::vector<double>& C_um2,
                                             const std::string& where, std::string name) {
  if (B.size() != C_um2.size())
    throw std::invalid_argument(where + ": " + std::to_string(B.size()) + " B coefficients but " +
                                std::to_string(C_um2.size()) + " C coefficients");
  if (B.empty() || B.size() > 8)
    throw std::invalid_argument(where + ": needs 1 to 8 terms, got " + std::to_string(B.size()));
  std::vector<double> kept_B, kept_C;
  for (size_t i = 0; i < B.size(); ++i) {
    const std::string b = "B" + std::to_string(i + 1), c = "C" + std::to_string(i + 1);
    require_finite(where, b, B[i]);
    require_finite(where, c, C_um2[i]);
    if (B[i] < 0) invalid(where, b, B[i], "is negative (an oscillator strength is >= 0)");
    if (C_um2[i] < 0) invalid(where, c, C_um2[i], "is negative (C is a squared wavelength, um^2)");
    if (B[i] == 0) continue;  // no oscillator, hence no pole
    const double pole_nm = std::sqrt(C_um2[i]) * 1e3;
    if (pole_nm >= kMinWavelength_nm && pole_nm <= kMaxWavelength_nm)
      invalid(where, c, C_um2[i],
              "um^2 puts a pole at " + format_double(pole_nm) +
                  " nm, inside the rendered range 360-830 nm (is C in um^2, not nm^2 or um?)");
    kept_B.push_back(B[i]);
    kept_C.push_back(C_um2[i]);
  }
  auto ior = std::make_shared<SellmeierIor>(std::move(kept_B), std::move(kept_C), std::move(name));
  // Each term's derivative in λ² is −B·C/(λ² − C)² ≤ 0, so with no pole in the range n² is
  // smallest at the long end: checking 830 nm covers the whole range.
  const double n2_min = ior->n_squared(kMaxWavelength_nm);
  if (!(n2_min > 0))
    throw std::invalid_argument(where + ": n^2 = " + format_double(n2_min) +
                                " at 830 nm; the coefficients give no real index there");
  return ior;
}

struct NamedGlass {
  std::string name;
  std::vector<double> B, C_um2;
};

// glasses.csv has a text column, which embedded_table (numeric only) cannot read, so it is
// parsed here. Any malformation is a build-time data bug: report file:line.
std::vector<NamedGlass> parse_glasses() {
  const std::string file = "glasses.csv";
  const auto& files = embedded_files();
  const auto it = files.find(file);
  if (it == files.end()) throw std::runtime_error("no embedded data file '" + file + "'");
  std::istringstream in{std::string(it->second)};
  std::vector<NamedGlass> glasses;
  std::string line;
  int line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    const std::string where = file + ":" + std::to_string(line_no);
    if (!have_header) {
      if (fields.size() < 3 || fields.size() % 2 == 0 || fields[0] != "name")
        throw std::runtime_error(where + ": header must be name,B1,C1,B2,C2,...");
      have_header = true;
      continue;
    }
    if (fields.size() < 3 || fields.size() % 2 == 0)
      throw std::runtime_error(where + ": expected a name and (B, C) pairs, got " +
                               std::to_string(fields.size()) + " fields");
    NamedGlass g;
    g.name = fields[0];
    for (size_t i = 1; i < fields.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(fields[i].c_str(), &end);
      if (fields[i].empty() || end != fields[i].c_str() + fields[i].size())
        throw std::runtime_error(where + ": field " + std::to_string(i + 1) + " '" + fields[i] +
                                 "' is not a number");
      (i % 2 ? g.B : g.C_um2).push_back(v);
    }
    glasses.push_back(std::move(g));
  }
  return glasses;
}

const std::vector<NamedGlass>& named_glasses() {
  static const std::vector<NamedGlass> glasses = parse_glasses();
  return glasses;
}

struct ConstantIorEntry {
  const char* name;
  double eta;
};

// Mitsuba 3, include/mitsuba/render/ior.h (values from Hecht, Optics, 4th ed., measured between
// 0 and 20 °C at ~589 nm). Same names and values, so `int_ior="bk7"` renders as in Mitsuba.
constexpr ConstantIorEntry kMitsubaIors[] = {
    {"vacuum", 1.0},
    {"helium", 1.000036},
    {"hydrogen", 1.000132},
    {"air", 1.000277},
    {"carbon dioxide", 1.00045},
    {"water", 1.3330},
    {"acetone", 1.36},
    {"ethanol", 1.361},
    {"carbon tetrachloride", 1.461},
    {"glycerol", 1.4729},
    {"benzene", 1.501},
    {"silicone oil", 1.52045},
    {"bromine", 1.661},
    {"water ice", 1.31},
    {"fused quartz", 1.458},
    {"pyrex", 1.470},
    {"acrylic glass", 1.49},
    {"polypropylene", 1.49},
    {"bk7", 1.5046},
    {"sodium chloride", 1.544},
    {"amber", 1.55},
    {"pet", 1.5750},
    {"diamond", 2.419},
};

}  // namespace

std::shared_ptr<const IorSpectrum> make_constant(double eta) {
  require_finite("constant ior", "eta", eta);
  if (!(eta > 0)) invalid("constant ior", "eta", eta, "must be positive");
  return std::make_shared<ConstantIor>(eta);
}

std::shared_ptr<const IorSpectrum> make_sellmeier(const std::vector<double>& B,
                                                  const std::vector<double>& C_um2) {
  return sellmeier(B, C_um2, "sellmeier", "");
}

std::shared_ptr<const IorSpectrum> make_cauchy(double A, double B_nm2) {
  require_finite("cauchy", "A", A);
  require_finite("cauchy", "B", B_nm2);
  if (!(A > 0)) invalid("cauchy", "A", A, "must be positive");
  if (B_nm2 < 0) invalid("cauchy", "B", B_nm2, "nm^2 is negative (normal dispersion has B >= 0)");
  return std::make_shared<CauchyIor>(A, B_nm2);
}

std::shared_ptr<const IorSpectrum> make_tabulated_ior(const std::vector<double>& wavelengths_nm,
                                                      const std::vector<double>& eta) {
  const std::string where = "tabulated ior";
  if (wavelengths_nm.size() != eta.size())
    throw std::invalid_argument(where + ": " + std::to_string(wavelengths_nm.size()) +
                                " wavelengths but " + std::to_string(eta.size()) + " indices");
  if (eta.size() < 2)
    throw std::invalid_argument(where + ": needs at least 2 (wavelength, index) pairs, got " +
                                std::to_string(eta.size()) + " (a single index is a float)");
  for (size_t i = 0; i < eta.size(); ++i) {
    const std::string at = " at " + format_double(wavelengths_nm[i]) + " nm";
    const std::string l = "wavelength " + std::to_string(i + 1), n = "index" + at;
    require_finite(where, l, wavelengths_nm[i]);
    if (!(wavelengths_nm[i] > 0)) invalid(where, l, wavelengths_nm[i], "nm must be positive");
    if (i > 0 && !(wavelengths_nm[i] > wavelengths_nm[i - 1]))
      invalid(where, l, wavelengths_nm[i],
              "nm is not greater than the previous " + format_double(wavelengths_nm[i - 1]) +
                  " nm (wavelengths must increase)");
    require_finite(where, n, eta[i]);
    if (!(eta[i] > 0)) invalid(where, n, eta[i], "must be positive");
  }
  return std::make_shared<TabulatedIor>(wavelengths_nm, eta);
}

std::vector<std::string> named_glass_names() {
  std::vector<std::string> names;
  for (const auto& g : named_glasses()) names.push_back(g.name);
  return names;
}

std::shared_ptr<const IorSpectrum> make_named_glass(const std::string& name) {
  for (const auto& g : named_glasses())
    if (g.name == name) return sellmeier(g.B, g.C_um2, "glasses.csv row '" + name + "'", name);
  throw std::invalid_argument("unknown glass '" + name +
                              "'; valid names are: " + join(named_glass_names()));
}

std::vector<std::string> named_constant_ior_names() {
  std::vector<std::string> names;
  for (const auto& e : kMitsubaIors) names.push_back(e.name);
  return names;
}

double named_constant_ior(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const auto& e : kMitsubaIors)
    if (lower == e.name) return e.eta;
  throw std::invalid_argument("unknown IOR name '" + name +
                              "'; valid names are: " + join(named_constant_ior_names()));
}

}  // namespace spectra
