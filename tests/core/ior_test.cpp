// Index-of-refraction spectra against published datasheet values (n_d, Abbe numbers), closed
// forms of the Sellmeier and Cauchy formulas, parameter validation, and Mitsuba's constant table.
#include "spectra/optics/ior.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace spectra {
namespace {

// Fraunhofer lines (nm): helium d, hydrogen F and C.
constexpr double kLambda_d = 587.56, kLambda_F = 486.13, kLambda_C = 656.27;

double abbe_number(const IorSpectrum& ior) {
  return (ior.eta(kLambda_d) - 1) / (ior.eta(kLambda_F) - ior.eta(kLambda_C));
}

// The message of the std::invalid_argument thrown by f, or "" if none was thrown.
template <typename F>
std::string invalid_argument_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Ior, Bk7IndexAndAbbeNumberMatchTheSchottDatasheet) {
  const auto bk7 = make_named_glass("bk7");
  EXPECT_NEAR(bk7->eta(kLambda_d), 1.5168, 1e-4);
  EXPECT_NEAR(abbe_number(*bk7), 64.2, 0.3);
  EXPECT_TRUE(bk7->dispersive());
  std::printf("bk7: n_d = %.5f, V_d = %.2f (SCHOTT N-BK7: 1.51680, 64.17)\n", bk7->eta(kLambda_d),
              abbe_number(*bk7));
}

TEST(Ior, EveryNamedGlassMatchesItsDatasheetIndex) {
  struct Reference {
    const char* name;
    double n_d, n_tolerance;
    double V_d, V_tolerance;  // V_d = 0: no published Abbe number checked
    const char* source;
  };
  const Reference references[] = {
      {"bk7", 1.51680, 1e-4, 64.17, 0.3, "SCHOTT N-BK7 data sheet"},
      {"sf11", 1.78472, 1e-4, 25.68, 0.3, "SCHOTT N-SF11 data sheet"},
      {"fused-silica", 1.45846, 1e-4, 67.8, 0.3, "Malitson 1965, Table (n_d, V_d = 67.8)"},
      // Ordinary ray; Malitson & Dodge's measured n_o: 1.76871 at 579.07 nm, 1.76804 at 590 nm,
      // interpolated to 587.56 nm: 1.7682.
      {"sapphire", 1.7682, 2e-4, 0, 0, "Malitson & Dodge 1972 measured n_o"},
      // CRC Handbook: n_D(589.3 nm) = 2.4175 for diamond; d line 1.7 nm shorter.
      {"diamond", 2.4175, 4e-4, 0, 0, "CRC Handbook of Chemistry and Physics"},
      // CRC Handbook: distilled water at 20 °C, n_D(589.3 nm) = 1.33299 relative to air.
      // Daimon & Masumura's fit is absolute (relative to vacuum), so the reference is that
      // times the index of air, 1.000277: 1.33336.
      {"water", 1.33299 * 1.000277, 2e-4, 0, 0, "CRC Handbook, water at 20 C, made absolute"},
  };
  for (const auto& r : references) {
    const auto ior = make_named_glass(r.name);
    EXPECT_NEAR(ior->eta(kLambda_d), r.n_d, r.n_tolerance) << r.name << " (" << r.source << ")";
    if (r.V_d > 0) {
      EXPECT_NEAR(abbe_number(*ior), r.V_d, r.V_tolerance) << r.name;
    }
    EXPECT_TRUE(ior->dispersive()) << r.name;
    // Normal dispersion: finite, positive and decreasing with wavelength over the render range.
    double previous = ior->eta(360.0);
    for (double lambda = 361; lambda <= 830; lambda += 1) {
      const double n = ior->eta(lambda);
      ASSERT_TRUE(std::isfinite(n) && n > 1) << r.name << " at " << lambda;
      EXPECT_LT(n, previous) << r.name << " at " << lambda;
      previous = n;
    }
    std::printf("%-12s n_d = %.5f (datasheet %.5f), V_d = %.2f\n", r.name, ior->eta(kLambda_d),
                r.n_d, abbe_number(*ior));
  }
  EXPECT_EQ(named_glass_names().size(), 6u);
}

TEST(Ior, SellmeierAndCauchyMatchTheirClosedForms) {
  // One term with C = 0 is a constant: n² = 1 + B.
  const auto flat = make_sellmeier({1.0}, {0.0});
  EXPECT_NEAR(flat->eta(400), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(flat->eta(800), std::sqrt(2.0), 1e-15);
  EXPECT_FALSE(flat->dispersive());
  // One term with a UV pole at 100 nm (C = 0.01 µm²), at 500 nm (λ² = 0.25 µm²):
  // n² = 1 + 0.25/0.24.
  const auto one = make_sellmeier({1.0}, {0.01});
  EXPECT_NEAR(one->eta(500), std::sqrt(1 + 0.25 / 0.24), 1e-14);
  EXPECT_TRUE(one->dispersive());
  // Cauchy, λ in nm and B in nm²: 1.5 + 4200/500² = 1.5168.
  const auto cauchy = make_cauchy(1.5, 4200);
  EXPECT_NEAR(cauchy->eta(500), 1.5168, 1e-14);
  EXPECT_TRUE(cauchy->dispersive());
  EXPECT_FALSE(make_cauchy(1.5, 0)->dispersive());
  const auto constant = make_constant(1.33);
  EXPECT_EQ(constant->eta(360), 1.33);
  EXPECT_EQ(constant->eta(830), 1.33);
  EXPECT_FALSE(constant->dispersive());
  EXPECT_FALSE(constant->to_string().empty());
  EXPECT_NE(make_named_glass("sf11")->to_string().find("sf11"), std::string::npos);
}

TEST(Ior, InvalidParametersAreRejectedNamingTheParameter) {
  const double nan = std::nan("");
  auto contains = [](const std::string& message, const std::string& what) {
    return message.find(what) != std::string::npos;
  };
  std::string m;
  m = invalid_argument_message([&] { make_sellmeier({1.0, nan}, {0.01, 0.02}); });
  EXPECT_TRUE(contains(m, "B2")) << m;
  m = invalid_argument_message([&] { make_sellmeier({1.0, 0.5}, {0.01, -0.02}); });
  EXPECT_TRUE(contains(m, "C2") && contains(m, "negative")) << m;
  m = invalid_argument_message([&] { make_sellmeier({-1.0}, {0.01}); });
  EXPECT_TRUE(contains(m, "B1") && contains(m, "negative")) << m;
  // A pole at 500 nm: C = 0.25 µm².
  m = invalid_argument_message([&] { make_sellmeier({1.0, 0.2}, {0.25, 0.01}); });
  EXPECT_TRUE(contains(m, "C1") && contains(m, "500")) << m;
  // Poles at the range's ends are inside it.
  EXPECT_FALSE(invalid_argument_message([&] { make_sellmeier({1.0}, {0.36 * 0.36}); }).empty());
  EXPECT_FALSE(invalid_argument_message([&] { make_sellmeier({1.0}, {0.83 * 0.83}); }).empty());
  // An IR pole at 949 nm strong enough to drive n² negative at 830 nm.
  m = invalid_argument_message([&] { make_sellmeier({1.0}, {0.9}); });
  EXPECT_TRUE(contains(m, "830")) << m;
  EXPECT_FALSE(invalid_argument_message([&] { make_sellmeier({1.0}, {0.01, 0.02}); }).empty());
  EXPECT_FALSE(invalid_argument_message([&] { make_sellmeier({}, {}); }).empty());
  m = invalid_argument_message([&] { make_sellmeier({1.0}, {INFINITY}); });
  EXPECT_TRUE(contains(m, "C1")) << m;
  m = invalid_argument_message([&] { make_cauchy(nan, 4200); });
  EXPECT_TRUE(contains(m, "A")) << m;
  m = invalid_argument_message([&] { make_cauchy(1.5, -1); });
  EXPECT_TRUE(contains(m, "B") && contains(m, "negative")) << m;
  m = invalid_argument_message([&] { make_cauchy(-1.5, 0); });
  EXPECT_TRUE(contains(m, "A")) << m;
  m = invalid_argument_message([&] { make_constant(0.0); });
  EXPECT_TRUE(contains(m, "eta")) << m;
  m = invalid_argument_message([&] { make_constant(nan); });
  EXPECT_TRUE(contains(m, "eta")) << m;
  m = invalid_argument_message([&] { make_named_glass("bk8"); });
  EXPECT_TRUE(contains(m, "bk8") && contains(m, "bk7") && contains(m, "sf11") &&
              contains(m, "fused-silica"))
      << m;
}

TEST(Ior, MitsubaNamedConstantsAreConstantsNotOurGlasses) {
  EXPECT_EQ(named_constant_ior("vacuum"), 1.0);
  EXPECT_EQ(named_constant_ior("bk7"), 1.5046);
  EXPECT_EQ(named_constant_ior("BK7"), 1.5046);  // Mitsuba lower-cases the name
  EXPECT_EQ(named_constant_ior("water"), 1.3330);
  EXPECT_EQ(named_constant_ior("diamond"), 2.419);
  EXPECT_EQ(named_constant_ior("air"), 1.000277);
  EXPECT_EQ(named_constant_ior("fused quartz"), 1.458);
  EXPECT_EQ(named_constant_ior_names().size(), 23u);
  // Mitsuba's "bk7" is not SCHOTT N-BK7's n_d: the two lookups must stay distinct.
  EXPECT_GT(std::abs(named_constant_ior("bk7") - make_named_glass("bk7")->eta(kLambda_d)), 0.01);
  const std::string m = invalid_argument_message([] { named_constant_ior("unobtainium"); });
  EXPECT_NE(m.find("unobtainium"), std::string::npos) << m;
  EXPECT_NE(m.find("vacuum"), std::string::npos) << m;
  EXPECT_NE(m.find("pet"), std::string::npos) << m;
}

}  // namespace
}  // namespace spectra
