// int_ior / ext_ior written as spectra in a scene: nested `sellmeier` and `cauchy` plugins,
// tabulated indices (`value="nm:n, ..."` and `irregular`), checked through the built BSDFs against
// the closed forms evaluated here (Sellmeier: n² = 1 + Σ Bλ²/(λ² − C), λ in µm; Cauchy:
// n = A + B/λ², λ in nm; linear interpolation), and every bad value's message (file:line,
// parameter, reason). make_tabulated_ior is also checked directly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>

#include "bsdf_test_helpers.h"
#include "render_helpers.h"
#include "spectra/bsdfs/dielectric.h"
#include "spectra/bsdfs/thindielectric.h"
#include "spectra/optics/ior.h"

namespace spectra {
namespace {

using test::bsdf_node;

const SurfaceInteraction kSi{};

double sellmeier_n(double lambda_nm, const double (&B)[3], const double (&C)[3]) {
  const double l2 = (lambda_nm / 1000) * (lambda_nm / 1000);
  double n2 = 1;
  for (int i = 0; i < 3; ++i) n2 += B[i] * l2 / (l2 - C[i]);
  return std::sqrt(n2);
}

// A thin pane of the index `ior_xml` in vacuum: per hero wavelength, reflection's energy
// pdf·weight is the slab reflectance 2R/(1 + R), R = ((n − 1)/(n + 1))² at normal incidence, so
// n(λ) can be read back at all four wavelengths at once. Returns max |n_read − n_expected|.
double max_index_error(const std::string& ior_xml, const std::function<double(double)>& expected_n,
                       bool expect_dispersive = true) {
  const auto bsdf = build_thindielectric_bsdf(bsdf_node(
      "<bsdf type=\"thindielectric\">" + ior_xml + "<float name=\"ext_ior\" value=\"1\"/></bsdf>"));
  double worst = 0;
  for (float u : {0.0f, 0.11f, 0.23f, 0.37f, 0.49f, 0.61f, 0.83f, 0.97f}) {
    SampledWavelengths w = SampledWavelengths::sample(u);
    const auto s = bsdf->sample(kSi, Vec3(0, 0, 1), 0.0f, Vec2(0.5f, 0.5f), w);
    if (!s || s->lobe != kBsdfDeltaReflection) return std::numeric_limits<double>::infinity();
    for (int i = 0; i < kNumWavelengths; ++i) {
      const double Rp = double(s->pdf) * s->weight[i], R = Rp / (2 - Rp), r = std::sqrt(R);
      const double n = (1 + r) / (1 - r);
      worst = std::max(worst, std::abs(n - expected_n(w.lambda_nm(i))));
    }
  }
  // A dispersive index must split a refracting `dielectric` path, a constant one must not.
  const auto glass = build_dielectric_bsdf(bsdf_node("<bsdf type=\"dielectric\">" + ior_xml + "</bsdf>"));
  SampledWavelengths w = SampledWavelengths::sample(0.3f);
  EXPECT_TRUE(glass->sample(kSi, Vec3(0.3f, 0, 0.9539392f), 0.999f, Vec2(0.5f, 0.5f), w));
  EXPECT_EQ(w.secondary_terminated(), expect_dispersive) << ior_xml;
  return worst;
}

TEST(IorSpectrumXml, NestedSellmeierMatchesTheClosedForm) {
  // SCHOTT N-BK7, written out in the scene.
  const double B[3] = {1.03961212, 0.231792344, 1.01046945}, C[3] = {0.00600069867, 0.0200179144, 103.560653};
  const std::string xml = R"(<spectrum type="sellmeier" name="int_ior">
      <float name="B1" value="1.03961212"/><float name="C1" value="0.00600069867"/>
      <float name="B2" value="0.231792344"/><float name="C2" value="0.0200179144"/>
      <float name="B3" value="1.01046945"/><float name="C3" value="103.560653"/></spectrum>)";
  const double err = max_index_error(xml, [&](double l) { return sellmeier_n(l, B, C); });
  std::printf("nested sellmeier (N-BK7): max |n - closed form| = %.2e, n_d = %.5f\n", err, sellmeier_n(587.56, B, C));
  EXPECT_LT(err, 2e-4);  // float Fresnel and the inversion R → n lose ~1e-5
  EXPECT_NEAR(sellmeier_n(587.56, B, C), 1.5168, 1e-4);

  // A one-term fit (B2, C2, B3, C3 absent) is a one-term formula.
  const double B1[3] = {1.2, 0, 0}, C1[3] = {0.01, 0, 0};
  EXPECT_LT(max_index_error(R"(<spectrum type="sellmeier" name="int_ior"><float name="B1" value="1.2"/>
      <float name="C1" value="0.01"/></spectrum>)", [&](double l) { return sellmeier_n(l, B1, C1); }), 2e-4);
}

TEST(IorSpectrumXml, NestedCauchyMatchesTheClosedForm) {
  const double err = max_index_error(
      R"(<spectrum type="cauchy" name="int_ior"><float name="A" value="1.5"/><float name="B" value="8000"/></spectrum>)",
      [](double l) { return 1.5 + 8000 / (l * l); });
  std::printf("nested cauchy (A 1.5, B 8000 nm^2): max |n - closed form| = %.2e\n", err);
  EXPECT_LT(err, 2e-4);
  // B = 0: constant, so nothing is split.
  EXPECT_LT(max_index_error(R"(<spectrum type="cauchy" name="int_ior"><float name="A" value="1.6"/><float name="B" value="0"/></spectrum>)",
                            [](double) { return 1.6; }, false), 2e-4);
}

double table_n(double l) {
  // 400:1.53, 500:1.52, 600:1.515, 700:1.512, held constant outside.
  const double x[] = {400, 500, 600, 700}, y[] = {1.53, 1.52, 1.515, 1.512};
  if (l <= 400) return 1.53;
  if (l >= 700) return 1.512;
  int i = 1;
  while (l > x[i]) ++i;
  return y[i - 1] + (l - x[i - 1]) / (x[i] - x[i - 1]) * (y[i] - y[i - 1]);
}

TEST(IorSpectrumXml, TabulatedIndicesInterpolateAndHoldTheirEnds) {
  const double err = max_index_error(R"(<spectrum name="int_ior" value="400:1.53, 500:1.52, 600:1.515, 700:1.512"/>)", table_n);
  const double err_irregular = max_index_error(R"(<spectrum type="irregular" name="int_ior">
      <string name="wavelengths" value="400, 500, 600, 700"/><string name="values" value="1.53, 1.52, 1.515, 1.512"/></spectrum>)",
                                               table_n);
  std::printf("tabulated index: max error %.2e (value pairs), %.2e (irregular)\n", err, err_irregular);
  EXPECT_LT(err, 2e-4);
  EXPECT_LT(err_irregular, 2e-4);
  // A uniform spectrum plugin and a flat table are constants.
  EXPECT_LT(max_index_error(R"(<spectrum type="uniform" name="int_ior"><float name="value" value="1.7"/></spectrum>)",
                            [](double) { return 1.7; }, false), 2e-4);
  EXPECT_LT(max_index_error(R"(<spectrum name="int_ior" value="400:1.4, 700:1.4"/>)", [](double) { return 1.4; }, false), 2e-4);
}

TEST(IorSpectrum, TabulatedFactoryValidates) {
  const auto t = make_tabulated_ior({400, 500, 700}, {1.6, 1.5, 1.45});
  EXPECT_TRUE(t->dispersive());
  EXPECT_DOUBLE_EQ(t->eta(450), 1.55);
  EXPECT_DOUBLE_EQ(t->eta(600), 1.475);
  EXPECT_DOUBLE_EQ(t->eta(360), 1.6);
  EXPECT_DOUBLE_EQ(t->eta(830), 1.45);
  EXPECT_DOUBLE_EQ(t->eta(500), 1.5);
  EXPECT_TRUE(std::isfinite(t->eta(std::nan(""))));
  EXPECT_FALSE(make_tabulated_ior({400, 700}, {1.5, 1.5})->dispersive());

  const auto message = [](std::vector<double> l, std::vector<double> n) {
    try {
      make_tabulated_ior(l, n);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(message({400}, {1.5}).find("at least 2"), std::string::npos);
  EXPECT_NE(message({400, 500}, {1.5}).find("2 wavelengths but 1"), std::string::npos);
  EXPECT_NE(message({500, 400}, {1.5, 1.4}).find("increase"), std::string::npos);
  EXPECT_NE(message({400, 400}, {1.5, 1.4}).find("wavelength 2"), std::string::npos);
  EXPECT_NE(message({-10, 400}, {1.5, 1.4}).find("positive"), std::string::npos);
  EXPECT_NE(message({400, nan}, {1.5, 1.4}).find("finite"), std::string::npos);
  EXPECT_NE(message({400, 500}, {1.5, -1.4}).find("index at 500 nm"), std::string::npos);
  EXPECT_NE(message({400, 500}, {0, 1.4}).find("positive"), std::string::npos);
  EXPECT_NE(message({400, 500}, {inf, 1.4}).find("finite"), std::string::npos);
}

// ------------------------------------------------------------------------------- scene errors

// The dielectric opens on line 3 and its spectrum on line 4; each parameter line after that.
std::string scene_with_ior(const std::string& spectrum_xml, const std::string& bsdf = "dielectric") {
  return "<scene version=\"3.0.0\">\n"
         "<sensor type=\"perspective\"><film type=\"hdrfilm\"><integer name=\"width\" value=\"4\"/><integer name=\"height\" value=\"4\"/></film></sensor>\n"
         "<shape type=\"sphere\"><bsdf type=\"" + bsdf + "\">\n" + spectrum_xml + "\n</bsdf></shape></scene>";
}

void expect_error(const std::string& spectrum_xml, const std::vector<std::string>& parts,
                  const std::string& bsdf = "dielectric") {
  const std::string e = test::build_error(scene_with_ior(spectrum_xml, bsdf));
  for (const std::string& p : parts) EXPECT_NE(e.find(p), std::string::npos) << "'" << p << "' not in: " << e;
}

TEST(IorSpectrumXml, BadValuesNameFileLineParameterAndReason) {
  const std::string open = "<spectrum type=\"sellmeier\" name=\"int_ior\">\n";
  const std::string term1 = "<float name=\"B1\" value=\"1.0\"/>\n<float name=\"C1\" value=\"0.01\"/>\n";
  // C2 = 0.16 µm² puts a pole at 400 nm.
  expect_error(open + term1 + "<float name=\"B2\" value=\"0.2\"/>\n<float name=\"C2\" value=\"0.16\"/>\n</spectrum>",
               {"bad.xml:8", "int_ior", "C2", "pole at 400 nm"});
  expect_error(open + term1 + "<float name=\"B2\" value=\"0.2\"/>\n<float name=\"C2\" value=\"0.16\"/>\n</spectrum>",
               {"bad.xml:8", "thindielectric", "C2"}, "thindielectric");
  expect_error(open + "<float name=\"B1\" value=\"-1\"/>\n<float name=\"C1\" value=\"0.01\"/>\n</spectrum>",
               {"bad.xml:5", "int_ior", "B1", "negative"});
  expect_error(open + "<float name=\"B1\" value=\"1\"/>\n<float name=\"C1\" value=\"-0.01\"/>\n</spectrum>",
               {"bad.xml:6", "C1", "negative"});
  expect_error(open + "<float name=\"B1\" value=\"nan\"/>\n<float name=\"C1\" value=\"0.01\"/>\n</spectrum>",
               {"bad.xml:5", "B1"});
  expect_error(open + "<float name=\"C1\" value=\"0.01\"/>\n</spectrum>", {"bad.xml:4", "int_ior", "'B1'"});
  expect_error(open + term1 + "<float name=\"B2\" value=\"0.2\"/>\n</spectrum>", {"bad.xml:4", "int_ior", "'C2'"});
  expect_error(open + term1 + "<float name=\"D1\" value=\"0.2\"/>\n</spectrum>", {"bad.xml:7", "D1"});
  expect_error("<spectrum type=\"cauchy\" name=\"ext_ior\">\n<float name=\"A\" value=\"1.5\"/>\n</spectrum>",
               {"bad.xml:4", "ext_ior", "'B'"});
  expect_error("<spectrum type=\"cauchy\" name=\"int_ior\">\n<float name=\"A\" value=\"-1.5\"/>\n<float name=\"B\" value=\"10\"/>\n</spectrum>",
               {"bad.xml:5", "int_ior", "A", "positive"});
  expect_error("<spectrum type=\"cauchy\" name=\"int_ior\">\n<float name=\"A\" value=\"1.5\"/>\n<float name=\"B\" value=\"-10\"/>\n</spectrum>",
               {"bad.xml:6", "B", "negative"});
  expect_error("<spectrum name=\"int_ior\" value=\"400:1.5, 500:-1.4\"/>", {"bad.xml:4", "int_ior", "index at 500 nm"});
  expect_error("<spectrum type=\"irregular\" name=\"int_ior\">\n<string name=\"wavelengths\" value=\"500, 400\"/>\n"
               "<string name=\"values\" value=\"1.5, 1.4\"/>\n</spectrum>",
               {"bad.xml:4", "int_ior", "increase"});
  expect_error("<spectrum type=\"irregular\" name=\"int_ior\">\n<string name=\"wavelengths\" value=\"400, 500\"/>\n"
               "<string name=\"values\" value=\"1.5, x\"/>\n</spectrum>",
               {"bad.xml:4", "values", "x' is not a number"});
  expect_error("<spectrum type=\"d65\" name=\"int_ior\"/>", {"bad.xml:4", "int_ior", "not an index of refraction", "sellmeier"});
  expect_error("<spectrum type=\"blackbody\" name=\"int_ior\"><float name=\"temperature\" value=\"3000\"/></spectrum>",
               {"bad.xml:4", "int_ior", "cauchy"});
  EXPECT_EQ(test::build_error(scene_with_ior(open + term1 + "</spectrum>")), "(no error)");
}

}  // namespace
}  // namespace spectra
