// Blackbody spectrum against closed forms computed here, independently of the code under test:
// Planck's law in long double, Wien's displacement law, the Stefan–Boltzmann law, the Planckian
// locus of Kim et al. (2002), and the normalisations' defining integrals; plus the scene plugin.
#include "spectra/color/blackbody.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "spectra/color/embedded_data.h"
#include "spectra/render/scene_builder.h"
#include "spectra/scene/scene_description.h"

#include "render_helpers.h"

namespace spectra {
namespace {

// SI Brochure, 9th ed. (2019): exact defining constants, written out again so the test does
// not rely on the header's copies.
constexpr long double kH = 6.62607015e-34L, kC = 299792458.0L, kKb = 1.380649e-23L;
// Wien's displacement constant (CODATA 2018, exact to the digits given), in nm·K.
constexpr double kWienB_nmK = 2.897771955e6;
// Stefan–Boltzmann constant (CODATA 2018), W·m⁻²·K⁻⁴.
constexpr double kSigma = 5.670374419e-8;

// Planck's law in long double, textbook form: 2hc²/λ⁵ / (e^(hc/λkT) − 1), per nm.
long double planck_reference(long double lambda_nm, long double temperature_K) {
  const long double l = lambda_nm * 1e-9L;
  return 2 * kH * kC * kC / (l * l * l * l * l) / std::expm1(kH * kC / (l * kKb * temperature_K)) * 1e-9L;
}

struct Cmf {
  std::vector<double> lambda, x, y, z;
};
const Cmf& cmf() {
  static const Cmf c = [] {
    const CsvTable t = embedded_table("cie1931_2deg_xyz_1nm.csv");
    Cmf r;
    r.lambda = t.column("lambda_nm");
    r.x = t.column("xbar");
    r.y = t.column("ybar");
    r.z = t.column("zbar");
    return r;
  }();
  return c;
}

// Kim, Y.-S., Cho, B.-H., Kang, B.-S., Hong, D.-I., "Color Temperature Conversion System and
// Method Using the Same", US patent 7,024,034 (2006): cubic splines for the CIE 1931 Planckian
// locus, 1667–25000 K.
void kim_planckian_xy(double T, double* x, double* y) {
  const double t = 1e3 / T, t2 = t * t, t3 = t2 * t;
  const double xc = T <= 4000 ? -0.2661239 * t3 - 0.2343589 * t2 + 0.8776956 * t + 0.179910
                              : -3.0258469 * t3 + 2.1070379 * t2 + 0.2226347 * t + 0.240390;
  const double x2 = xc * xc, x3 = x2 * xc;
  double yc;
  if (T <= 2222)
    yc = -1.1063814 * x3 - 1.34811020 * x2 + 2.18555832 * xc - 0.20219683;
  else if (T <= 4000)
    yc = -0.9549476 * x3 - 1.37418593 * x2 + 2.09137015 * xc - 0.16748867;
  else
    yc = 3.0817580 * x3 - 5.87338670 * x2 + 3.75112997 * xc - 0.37001483;
  *x = xc;
  *y = yc;
}

TEST(Blackbody, PlanckValuesMatchLongDoubleReference) {
  const double points[][2] = {{500, 5778}, {360, 1000}, {830, 3000}, {550, 1e6}, {400, 300},
                              {360, 100},  {700, 2856}, {10, 1e4},   {1e6, 1000}, {830, 1e7}};
  for (const auto& p : points) {
    const long double ref = planck_reference(p[0], p[1]);
    const double got = planck_radiance(p[0], p[1]);
    EXPECT_NEAR(got / double(ref), 1.0, 1e-12) << p[0] << " nm, " << p[1] << " K: " << got << " vs " << double(ref);
    EXPECT_NEAR(log_planck_radiance(p[0], p[1]), double(std::log(ref)), 1e-10);
  }
  // Magnitude check of the per-nm units: the solar photosphere (5778 K) at 500 nm.
  EXPECT_NEAR(planck_radiance(500, 5778), 2.63e4, 0.01e4);
}

TEST(Blackbody, RawSpectrumIsPlanckRadianceInsideTheCieRange) {
  for (double T : {1000.0, 3500.0, 6504.0, 1e5}) {
    const auto s = make_blackbody_spectrum(T, BlackbodyNormalization::Raw);
    for (float l = 360; l <= 830; l += 7.5f)
      EXPECT_NEAR(s->eval(l) / double(planck_reference(l, T)), 1.0, 1e-6) << l << " nm, " << T << " K";
    // Mitsuba 3 masks its blackbody to [360, 830] nm.
    EXPECT_EQ(s->eval(359.0f), 0.0f);
    EXPECT_EQ(s->eval(831.0f), 0.0f);
  }
}

TEST(Blackbody, WienPeakFromAFineSearch) {
  for (double T : {5000.0, 6000.0, 7000.0}) {
    const double expected_nm = kWienB_nmK / T;
    ASSERT_GT(expected_nm, 360);
    ASSERT_LT(expected_nm, 830);
    // 0.001 nm search of Planck's law in double.
    double best_nm = 0, best = -1;
    for (double l = 360; l <= 830; l += 0.001) {
      const double b = planck_radiance(l, T);
      if (b > best) best = b, best_nm = l;
    }
    EXPECT_NEAR(best_nm, expected_nm, 0.1) << T << " K";
    EXPECT_NEAR(wien_peak_wavelength_nm(T), expected_nm, 1e-6 * expected_nm);
    // The float spectrum peaks there too (float flattens the top: search its plateau's centre).
    const auto s = make_blackbody_spectrum(T, BlackbodyNormalization::Raw);
    float top = 0;
    for (float l = 360; l <= 830; l += 0.01f) top = std::max(top, s->eval(l));
    double lo = 0, hi = 0;
    for (float l = 360; l <= 830; l += 0.01f)
      if (s->eval(l) == top) {
        if (lo == 0) lo = l;
        hi = l;
      }
    EXPECT_NEAR(0.5 * (lo + hi), expected_nm, 0.1) << T << " K";
    EXPECT_NEAR(s->max_value() / top, 1.0, 1e-6);
  }
}

TEST(Blackbody, StefanBoltzmannOverAWideRange) {
  for (double T : {1000.0, 5778.0, 10000.0}) {
    // π∫B dλ over 10 nm – 1e6 nm, Simpson's rule in u = ln λ (dλ = λ du).
    const double u0 = std::log(10.0), u1 = std::log(1e6);
    const int n = 200000;
    const double h = (u1 - u0) / n;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
      const double l = std::exp(u0 + h * i);
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      sum += w * planck_radiance(l, T) * l;
    }
    const double exitance = M_PI * sum * h / 3;  // W·m⁻²
    EXPECT_NEAR(exitance / (kSigma * T * T * T * T), 1.0, 1e-4) << T << " K";
    std::printf("%6.0f K: pi*integral(B) / (sigma T^4) - 1 = %.2e\n", T, exitance / (kSigma * T * T * T * T) - 1);
  }
}

TEST(Blackbody, FiniteAndNonNegativeAtTheExtremes) {
  for (double T : {100.0, 1e6}) {
    for (double l = 360; l <= 830; l += 0.5) {
      const double b = planck_radiance(l, T);
      EXPECT_TRUE(std::isfinite(b)) << l << " " << T;
      EXPECT_GT(b, 0) << l << " " << T;  // tiny (≈ 5e-167 at 100 K, 360 nm) but representable
    }
    for (auto n : {BlackbodyNormalization::Raw, BlackbodyNormalization::PeakOne, BlackbodyNormalization::Luminance}) {
      const auto s = make_blackbody_spectrum(T, n);
      EXPECT_TRUE(std::isfinite(s->max_value()));
      for (float l = 360; l <= 830; l += 0.5f) {
        const float v = s->eval(l);
        EXPECT_TRUE(std::isfinite(v) && v >= 0) << l << " nm, " << T << " K: " << v;
        EXPECT_LE(v, s->max_value());
      }
    }
  }
  // Normalised spectra stay positive where the raw value underflows float (100 K, 830 nm).
  EXPECT_GT(make_blackbody_spectrum(100, BlackbodyNormalization::PeakOne)->eval(830), 0.99f);
  EXPECT_GT(make_blackbody_spectrum(1, BlackbodyNormalization::Luminance)->eval(830), 0.0f);
  EXPECT_TRUE(std::isfinite(make_blackbody_spectrum(1e7, BlackbodyNormalization::Raw)->max_value()));
}

TEST(Blackbody, MonotonicInTemperature) {
  const std::vector<double> temps = {100, 150, 300, 1000, 2000, 5000, 1e4, 1e5, 1e6, 1e7};
  for (double l = 360; l <= 830; l += 10) {
    for (size_t i = 1; i < temps.size(); ++i)
      EXPECT_GT(planck_radiance(l, temps[i]), planck_radiance(l, temps[i - 1])) << l << " nm, " << temps[i] << " K";
  }
}

// xy of a spectrum with the 1 nm CIE 1931 table.
void chromaticity(const Spectrum& s, double* x, double* y) {
  double X = 0, Y = 0, Z = 0;
  const Cmf& c = cmf();
  for (size_t i = 0; i < c.lambda.size(); ++i) {
    const double v = s.eval(float(c.lambda[i]));
    X += v * c.x[i];
    Y += v * c.y[i];
    Z += v * c.z[i];
  }
  *x = X / (X + Y + Z);
  *y = Y / (X + Y + Z);
}

TEST(Blackbody, ChromaticityOnThePlanckianLocus) {
  for (double T : {2000.0, 4000.0, 6504.0}) {
    double xr, yr, x, y;
    kim_planckian_xy(T, &xr, &yr);
    chromaticity(*make_blackbody_spectrum(T, BlackbodyNormalization::Raw), &x, &y);
    EXPECT_NEAR(x, xr, 1e-3) << T << " K";
    EXPECT_NEAR(y, yr, 1e-3) << T << " K";
    std::printf("%6.0f K: xy = (%.5f, %.5f), Kim et al. (%.5f, %.5f)\n", T, x, y, xr, yr);
    // Normalisation changes brightness, never colour.
    double xl, yl;
    chromaticity(*make_blackbody_spectrum(T, BlackbodyNormalization::Luminance, 3), &xl, &yl);
    EXPECT_NEAR(xl, x, 1e-6);
    EXPECT_NEAR(yl, y, 1e-6);
  }
}

TEST(Blackbody, PeakNormalizationHasUnitMaximum) {
  // 5000 K peaks inside the range; 2000 K at 830 nm; 1e5 K at 360 nm.
  for (double T : {100.0, 2000.0, 5000.0, 1e5, 1e7}) {
    const auto s = make_blackbody_spectrum(T, BlackbodyNormalization::PeakOne);
    EXPECT_FLOAT_EQ(s->max_value(), 1.0f) << T;
    float top = 0;
    for (float l = 360; l <= 830; l += 0.05f) top = std::max(top, s->eval(l));
    top = std::max({top, s->eval(360), s->eval(830)});
    EXPECT_LE(top, 1.0f) << T;
    EXPECT_GT(top, 1.0f - 1e-5f) << T;
    // Shape is Planck's: a ratio against the long-double reference (780 and 830 nm, where even
    // the 100 K spectrum is far above float underflow).
    const double ratio = double(planck_reference(780, T) / planck_reference(830, T));
    EXPECT_NEAR(s->eval(780) / s->eval(830) / ratio, 1.0, 1e-5) << T;
  }
  EXPECT_FLOAT_EQ(make_blackbody_spectrum(5000, BlackbodyNormalization::PeakOne, 0.25)->max_value(), 0.25f);
}

TEST(Blackbody, LuminanceNormalizationGivesUnitY) {
  // Y = ∫ s·ȳ dλ / ∫ȳ dλ by the trapezoid rule at 0.05 nm, ȳ interpolated linearly in the 1 nm table.
  const Cmf& c = cmf();
  auto ybar = [&](double l) {
    const double t = l - c.lambda.front();
    const size_t i = std::min(size_t(t), c.lambda.size() - 2);
    const double f = t - double(i);
    return c.y[i] * (1 - f) + c.y[i + 1] * f;
  };
  for (double T : {100.0, 1000.0, 3500.0, 6504.0, 1e6}) {
    for (double scale : {1.0, 2.5}) {
      const auto s = make_blackbody_spectrum(T, BlackbodyNormalization::Luminance, scale);
      double num = 0, den = 0;
      const int n = 9400;
      for (int i = 0; i <= n; ++i) {
        const double l = 360 + 470.0 * i / n, w = (i == 0 || i == n) ? 0.5 : 1.0;
        num += w * s->eval(float(l)) * ybar(l);
        den += w * ybar(l);
      }
      EXPECT_NEAR(num / den, scale, 2e-4 * scale) << T << " K";
      if (scale == 1.0) std::printf("%8.0f K: Y - 1 = %.2e\n", T, num / den - 1);
    }
  }
}

TEST(Blackbody, InvalidArgumentsNameTheParameter) {
  auto message = [](double T, double scale) -> std::string {
    try {
      make_blackbody_spectrum(T, BlackbodyNormalization::Raw, scale);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  for (double T : {0.0, -5.0, 0.5, 2e7, double(NAN), double(INFINITY)})
    EXPECT_NE(message(T, 1).find("temperature"), std::string::npos) << T << ": " << message(T, 1);
  EXPECT_NE(message(-5, 1).find("-5"), std::string::npos);
  for (double scale : {-1.0, double(NAN), double(INFINITY), 1e38})
    EXPECT_NE(message(1e7, scale).find("scale"), std::string::npos) << scale << ": " << message(1e7, scale);
  EXPECT_NO_THROW(make_blackbody_spectrum(1, BlackbodyNormalization::Raw, 0));
  EXPECT_NO_THROW(make_blackbody_spectrum(1e7, BlackbodyNormalization::Raw));
  EXPECT_THROW(planck_radiance(-1, 1000), std::invalid_argument);
  EXPECT_THROW(planck_radiance(500, 0), std::invalid_argument);
  EXPECT_THROW(planck_radiance(double(NAN), 1000), std::invalid_argument);
}

// ------------------------------------------------------------------------------ scene plugin
std::string scene_with(const std::string& body) {
  return R"(<scene version="3.0.0">
  <sensor type="perspective"><float name="fov" value="45"/>
    <film type="hdrfilm"><integer name="width" value="8"/><integer name="height" value="8"/></film>
  </sensor>
)" + body + "\n</scene>";
}

std::string light(const std::string& spectrum_body) {
  return "<shape type=\"rectangle\"><emitter type=\"area\"><spectrum type=\"blackbody\" name=\"radiance\">" +
         spectrum_body + "</spectrum></emitter></shape>";
}

using test::build_error;

TEST(BlackbodyScene, AreaEmitterAcceptsBlackbody) {
  const auto scene = build_scene(parse_scene_description(
      scene_with(light(R"(<float name="temperature" value="3500"/><string name="normalize" value="luminance"/>)")),
      "ok.xml"));
  ASSERT_EQ(scene->emitters().size(), 1u);
  const std::string d = scene->emitters()[0]->to_string();
  EXPECT_NE(d.find("blackbody(temperature=3500 K, normalize=luminance"), std::string::npos) << d;
  // Defaults: raw radiance, scale 1; peak with a scale.
  EXPECT_NO_THROW(build_scene(parse_scene_description(scene_with(light(R"(<float name="temperature" value="6504"/>)")), "ok.xml")));
  EXPECT_NO_THROW(build_scene(parse_scene_description(
      scene_with(light(R"(<float name="temperature" value="7000"/><string name="normalize" value="peak"/><float name="scale" value="5"/>)")),
      "ok.xml")));
}

TEST(BlackbodyScene, BadParametersAreRefused) {
  std::string e = build_error(scene_with(light(R"(<float name="temperature" value="-100"/>)")));
  EXPECT_NE(e.find("temperature"), std::string::npos) << e;
  EXPECT_NE(e.find("-100"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.xml:5"), std::string::npos) << e;
  e = build_error(scene_with(light("")));
  EXPECT_NE(e.find("temperature"), std::string::npos) << e;
  e = build_error(scene_with(light(R"(<float name="temperature" value="3000"/><string name="normalize" value="max"/>)")));
  EXPECT_NE(e.find("normalize"), std::string::npos) << e;
  EXPECT_NE(e.find("'max'"), std::string::npos) << e;
  e = build_error(scene_with(light(R"(<float name="temperature" value="3000"/><float name="scale" value="-1"/>)")));
  EXPECT_NE(e.find("scale"), std::string::npos) << e;
  e = build_error(scene_with(light(R"(<float name="temperature" value="3000"/><float name="temprature" value="1"/>)")));
  EXPECT_NE(e.find("temprature"), std::string::npos) << e;
}

TEST(BlackbodyScene, ReflectanceMustNotExceedOne) {
  auto diffuse = [](const std::string& spectrum_body) {
    return scene_with("<shape type=\"sphere\"><bsdf type=\"diffuse\"><spectrum type=\"blackbody\" name=\"reflectance\">" +
                      spectrum_body + "</spectrum></bsdf></shape>");
  };
  const std::string e = build_error(diffuse(R"(<float name="temperature" value="3000"/>)"));
  EXPECT_NE(e.find("must not exceed 1"), std::string::npos) << e;
  EXPECT_EQ(build_error(diffuse(R"(<float name="temperature" value="3000"/><string name="normalize" value="peak"/><float name="scale" value="0.8"/>)")),
            "(no error)");
  EXPECT_NE(build_error(diffuse(R"(<float name="temperature" value="3000"/><string name="normalize" value="peak"/><float name="scale" value="1.5"/>)"))
                .find("must not exceed 1"),
            std::string::npos);
}

}  // namespace
}  // namespace spectra
