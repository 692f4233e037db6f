#pragma once
// Index of refraction as a function of vacuum wavelength: constant, or dispersive (Sellmeier,
// Cauchy, named glasses with published coefficients).
//
// | factory                       | formula                                  | units            |
// |-------------------------------|------------------------------------------|------------------|
// | make_constant(eta)            | n(λ) = eta                               | -                |
// | make_sellmeier(B, C)          | n²(λ) = 1 + Σᵢ Bᵢ λ² / (λ² − Cᵢ)          | λ in µm, Cᵢ in µm² |
// | make_cauchy(A, B)             | n(λ) = A + B / λ²                        | λ in nm, B in nm² |
// | make_named_glass(name)        | Sellmeier with the coefficients in core/data/glasses.csv |  |
// | make_tabulated_ior(λ, n)      | piecewise linear in λ between (λᵢ, nᵢ), constant beyond the ends | λ in nm |
//
// Named glasses (dispersive; sources cited row by row in core/data/glasses.csv): bk7 (SCHOTT
// N-BK7), fused-silica (Malitson 1965), sapphire (ordinary ray, Malitson & Dodge 1972), diamond
// (Peter 1923), water (20 °C, Daimon & Masumura 2007), sf11 (SCHOTT N-SF11, a dense flint).
//
// Not to be confused with named_constant_ior(): Mitsuba 3 scenes write int_ior="bk7" and mean the
// constant 1.5046 from Mitsuba's table (include/mitsuba/render/ior.h, values from Hecht, Optics,
// 4th ed., at ~589 nm). Mitsuba's "bk7" is therefore not our dispersive "bk7" (whose n_d is
// 1.5168). A scene loader reading a Mitsuba `int_ior` string must use named_constant_ior() to
// render what Mitsuba renders, and make_named_glass() only for our dispersive extension.
//
// Valid over 360–830 nm (the renderer's wavelength range): parameters are validated so that n is
// finite and positive there. Outside it the formulas are extrapolated unchecked.
#include <memory>
#include <string>
#include <vector>

namespace spectra {

class IorSpectrum {
 public:
  virtual ~IorSpectrum() = default;
  // Absolute index of refraction at the vacuum wavelength lambda_nm.
  virtual double eta(double lambda_nm) const = 0;
  // True when eta depends on the wavelength: a path hitting such an interface must terminate its
  // secondary hero wavelengths.
  bool dispersive() const { return dispersive_; }
  virtual std::string to_string() const = 0;

 protected:
  explicit IorSpectrum(bool dispersive) : dispersive_(dispersive) {}

 private:
  bool dispersive_;
};

// Each factory throws std::invalid_argument naming the offending parameter (e.g. "C2") and the
// reason: NaN or infinite values, negative coefficients, a Sellmeier pole √Cᵢ inside 360–830 nm,
// or an index that is not positive somewhere in 360–830 nm.
std::shared_ptr<const IorSpectrum> make_constant(double eta);
// B and C_um2 must have the same size, 1 to 8 terms. Terms with B = 0 are allowed (and ignored).
std::shared_ptr<const IorSpectrum> make_sellmeier(const std::vector<double>& B,
                                                  const std::vector<double>& C_um2);
std::shared_ptr<const IorSpectrum> make_cauchy(double A, double B_nm2);
// Measured indices (λᵢ in nm, nᵢ): at least two pairs, λ finite, positive and strictly
// increasing, every nᵢ finite and positive. Between samples n is interpolated linearly; beyond
// the first or last sample it is held constant (an index table that stops at 400 nm must not
// fall to 0 at 390 nm, as a reflectance table would). Dispersive unless all nᵢ are equal.
std::shared_ptr<const IorSpectrum> make_tabulated_ior(const std::vector<double>& wavelengths_nm,
                                                      const std::vector<double>& eta);
// One of named_glass_names(); throws std::invalid_argument listing them on an unknown name.
std::shared_ptr<const IorSpectrum> make_named_glass(const std::string& name);
std::vector<std::string> named_glass_names();

// Mitsuba 3's table of constant indices at ~589 nm (vacuum 1.0, air 1.000277, water 1.3330,
// bk7 1.5046, diamond 2.419, ...). Case-insensitive like Mitsuba's lookup_ior; throws
// std::invalid_argument listing the valid names on an unknown name.
double named_constant_ior(const std::string& name);
std::vector<std::string> named_constant_ior_names();

}  // namespace spectra
