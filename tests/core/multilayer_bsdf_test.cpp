// `multilayer` BSDF against independent references: one layer equals `thinfilm` (the Airy sum, a
// different routine of the optics library than the transfer matrix); zero-thickness layers equal
// the bare dielectric (fresnel.h); a quarter-wave Bragg mirror reaches the closed form
// R = ((n0 − Y)/(n0 + Y))², Y = (nH/nL)^(2N) nS (Macleod, Thin-Film Optical Filters, §5.1, from
// the admittance n²/Y of each quarter-wave layer); R + T = 1 for lossless stacks; transmission
// reciprocity through an absorbing asymmetric free-standing stack; a furnace; the errors. And the
// term's four-lane glue against the scalar long double stack, wavelength by wavelength.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "film_bsdf_helpers.h"
#include "render_helpers.h"
#include "spectra/bsdfs/dielectric.h"
#include "spectra/bsdfs/multilayer.h"
#include "spectra/bsdfs/thinfilm.h"
#include "spectra/optics/ior.h"
#include "spectra/optics/transfer_matrix_stack.h"
#include "spectra/math/ray.h"

namespace spectra {
namespace {

using test::bsdf_from;
using test::direction_at;
using test::Lobes;
using test::lobes;

std::string layer(double ior, double thickness, double k = 0) {
  return R"(<bsdf type="layer"><float name="ior" value=")" + std::to_string(ior) + R"("/><float name="thickness" value=")" +
         std::to_string(thickness) + R"("/><float name="k" value=")" + std::to_string(k) + R"("/></bsdf>)";
}
const std::string kGlass = R"(<bsdf type="dielectric"><float name="int_ior" value="1.52"/></bsdf>)";

// The term evaluates its four hero wavelengths in one four-lane call (multilayer_lanes): each
// wavelength must be what multilayer<long double> gives for that wavelength alone, with the
// stack's indices at it (rounded to float, as the term takes them), in order from the exterior,
// or reversed from inside the substrate. Dispersive and constant layers, a dispersive exterior, a
// repeated layer sharing one index spectrum, absorption, a gold-like substrate from outside.
TEST(Multilayer, TermMatchesTheScalarStackAtEachWavelength) {
  using LD = long double;
  const auto tio2 = make_cauchy(2.2, 3.0e4), sio2 = make_sellmeier({0.6961663, 0.4079426, 0.8974794},
                                                                   {0.0046791, 0.0135121, 97.934});
  const auto constant = make_constant(1.9);
  std::vector<StackLayer> stack;
  for (int r = 0; r < 3; ++r) {
    stack.push_back({tio2, 0.0f, 58.0f});
    stack.push_back({sio2, 0.0f, 94.0f});
  }
  stack.push_back({constant, 0.04f, 130.0f});
  stack.push_back({tio2, 0.0f, 0.0f});
  const auto ext = make_cauchy(1.33, 3.1e3);
  const auto term = make_multilayer_term(ext, stack);
  const SurfaceInteraction si{};
  double worst = 0;
  int checked = 0;
  for (float u : {0.05f, 0.37f, 0.81f}) {
    const SampledWavelengths w = SampledWavelengths::sample(u);
    for (bool inside : {false, true}) {
      for (float cos_theta : {1.0f, 0.8f, 0.45f, 0.1f, 0.0f}) {
        SampledSpectrum n_sub, k_sub;
        for (int i = 0; i < kNumWavelengths; ++i) {
          n_sub[i] = 1.52f + 0.01f * float(i);
          k_sub[i] = inside ? 0.0f : 2.9f;
        }
        const FresnelRT f = term->eval(inside ? -cos_theta : cos_theta, n_sub, k_sub, w, si);
        for (int i = 0; i < kNumWavelengths; ++i) {
          const float lambda = w.lambda_nm(i);
          std::vector<OpticalLayer<LD>> layers;
          for (const StackLayer& l : stack)
            layers.push_back({{LD(float(l.ior->eta(lambda))), LD(l.k)}, LD(l.thickness_nm)});
          const LD n_ext = float(ext->eta(lambda));
          PolarizedRT<LD> ref;
          if (inside) {
            std::reverse(layers.begin(), layers.end());
            ref = multilayer(LD(cos_theta), LD(n_sub[i]), layers.data(), layers.size(),
                             std::complex<LD>(n_ext, 0), LD(lambda));
          } else {
            ref = multilayer(LD(cos_theta), n_ext, layers.data(), layers.size(),
                             std::complex<LD>(n_sub[i], k_sub[i]), LD(lambda));
          }
          const double e =
              double(std::max(std::abs(LD(f.R[i]) - ref.R()), std::abs(LD(f.T[i]) - ref.T())));
          worst = std::max(worst, std::isfinite(e) ? e : 1.0);
          EXPECT_LE(e, 1e-6) << "u " << u << (inside ? " inside" : " outside") << " cos " << cos_theta
                             << " lambda " << lambda;
          ++checked;
        }
      }
    }
  }
  std::printf("multilayer term vs multilayer<long double> per wavelength: %d values, max |R, T "
              "difference| %.3g\n", checked, worst);
}

TEST(Multilayer, OneLayerEqualsThinFilm) {
  const auto ml = bsdf_from(R"(<bsdf type="multilayer">)" + layer(1.38, 412) + kGlass + "</bsdf>");
  const auto tf = bsdf_from(R"(<bsdf type="thinfilm"><float name="thickness" value="412"/><float name="film_ior" value="1.38"/>)" +
                            kGlass + "</bsdf>");
  for (bool below : {false, true})
    for (double theta : {0.0, 35.0, 70.0, 89.0}) {
      const Lobes a = lobes(*ml, direction_at(theta, 30, below), 0.3f), b = lobes(*tf, direction_at(theta, 30, below), 0.3f);
      for (int i = 0; i < kNumWavelengths; ++i) {
        EXPECT_NEAR(a.R[i], b.R[i], 2e-5) << theta << (below ? " inside" : "");
        EXPECT_NEAR(a.T[i], b.T[i], 2e-5) << theta;
      }
    }
}

TEST(Multilayer, ZeroThicknessLayersAreTheBareInterface) {
  const auto ml = bsdf_from(R"(<bsdf type="multilayer">)" + layer(2.4, 0) + layer(1.46, 0) + layer(1.9, 0, 0.3) + kGlass + "</bsdf>");
  const auto bare = bsdf_from(R"(<bsdf type="dielectric"><float name="int_ior" value="1.52"/><float name="ext_ior" value="1"/></bsdf>)");
  for (double theta : {0.0, 50.0, 85.0}) {
    const Lobes a = lobes(*ml, direction_at(theta), 0.6f), b = lobes(*bare, direction_at(theta), 0.6f);
    for (int i = 0; i < kNumWavelengths; ++i) {
      EXPECT_NEAR(a.R[i], b.R[i], 1e-4 * b.R[i] + 1e-6) << theta;
      EXPECT_NEAR(a.T[i], b.T[i], 1e-4 * b.T[i]) << theta;
    }
  }
}

TEST(Multilayer, BraggMirrorReachesItsClosedForm) {
  const double nH = 2.35, nL = 1.46, nS = 1.52;
  SampledWavelengths w = SampledWavelengths::sample(0.45f);
  const double lambda0 = w.lambda_nm(0);
  for (int pairs : {1, 3, 7}) {
    const auto ml = bsdf_from(R"(<bsdf type="multilayer"><integer name="repeat" value=")" + std::to_string(pairs) + R"("/>)" +
                              layer(nH, lambda0 / (4 * nH)) + layer(nL, lambda0 / (4 * nL)) + kGlass + "</bsdf>");
    const Lobes l = lobes(*ml, Vec3(0, 0, 1), 0.45f);
    const double Y = std::pow(nH / nL, 2 * pairs) * nS, R = std::pow((1 - Y) / (1 + Y), 2);
    std::printf("Bragg mirror, %d pairs at %.1f nm: R = %.6f, closed form %.6f\n", pairs, lambda0, l.R[0], R);
    EXPECT_NEAR(l.R[0], R, 3e-5);
    EXPECT_NEAR(l.R[0] + l.T[0] * l.eta_t * l.eta_t, 1.0, 1e-5) << "lossless";
  }
}

TEST(Multilayer, FreeStandingLosslessStackConservesEnergy) {
  const auto ml = bsdf_from(R"(<bsdf type="multilayer"><boolean name="thin_walled" value="true"/><integer name="repeat" value="4"/>)" +
                            layer(1.56, 90) + layer(1.0, 160) + "</bsdf>");
  for (bool below : {false, true})
    for (double theta : {0.0, 40.0, 80.0})
      for (float u : {0.1f, 0.5f, 0.9f}) {
        const Lobes l = lobes(*ml, direction_at(theta, 30, below), u);
        ASSERT_TRUE(l.has_t);
        EXPECT_FLOAT_EQ(l.wo_t.z, -direction_at(theta, 30, below).z) << "straight through";
        for (int i = 0; i < kNumWavelengths; ++i) EXPECT_NEAR(l.R[i] + l.T[i], 1.0, 2e-5) << theta;
      }
}

// An absorbing layer on one side only: R differs between the two sides, T does not.
TEST(Multilayer, AsymmetricAbsorbingStackIsReciprocalInTransmission) {
  const auto ml = bsdf_from(R"(<bsdf type="multilayer"><boolean name="thin_walled" value="true"/>)" + layer(1.8, 120) +
                            layer(2.2, 25, 0.8) + layer(1.4, 300) + "</bsdf>");
  for (double theta : {0.0, 45.0}) {
    const Lobes front = lobes(*ml, direction_at(theta), 0.35f), back = lobes(*ml, direction_at(theta, 30, true), 0.35f);
    double max_dR = 0;
    for (int i = 0; i < kNumWavelengths; ++i) {
      EXPECT_NEAR(front.T[i], back.T[i], 1e-4 * front.T[i]) << theta;
      EXPECT_LT(front.R[i] + front.T[i], 0.95) << "absorbs";
      max_dR = std::max(max_dR, double(std::fabs(front.R[i] - back.R[i])));
    }
    EXPECT_GT(max_dR, 1e-3) << "the two sides differ in reflectance";
  }
}

TEST(MultilayerFurnace, LosslessFreeStandingStackVanishes) {
  const auto [centre, corners, invalid] = test::sphere_under_sky(
      R"(<bsdf type="multilayer"><boolean name="thin_walled" value="true"/>)" + layer(1.5, 200) + layer(2.0, 80) + "</bsdf>",
      false, 50);
  std::printf("multilayer furnace: centre (%.4f, %.4f, %.4f), corners (%.4f, %.4f, %.4f)\n", centre.x, centre.y,
              centre.z, corners.x, corners.y, corners.z);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], corners[c], 0.03 * corners[c]) << "channel " << c;
  EXPECT_EQ(invalid, 0);
}

TEST(MultilayerBuilder, ErrorsNameFileLineAndParameter) {
  const auto scene = [](const std::string& bsdf) {
    return "<scene version=\"3.0.0\">\n<sensor type=\"perspective\"><film type=\"hdrfilm\"><integer name=\"width\" "
           "value=\"4\"/><integer name=\"height\" value=\"4\"/></film></sensor>\n<shape type=\"sphere\">\n" +
           bsdf + "</shape></scene>";
  };
  const std::string ok = R"(<bsdf type="multilayer">)" + layer(1.4, 100) + kGlass + "</bsdf>";
  EXPECT_EQ(test::build_error(scene(ok)), "(no error)");
  struct Case {
    std::string bsdf, must_contain;
  };
  const Case cases[] = {
      {R"(<bsdf type="multilayer">)" + layer(1.4, -3) + kGlass + "</bsdf>", "thickness"},
      {R"(<bsdf type="multilayer">)" + layer(1.4, 100, -0.5) + kGlass + "</bsdf>", "'k'"},
      {R"(<bsdf type="multilayer">)" + layer(-1.4, 100) + kGlass + "</bsdf>", "ior"},
      {R"(<bsdf type="multilayer"><bsdf type="layer"><float name="thickness" value="5"/></bsdf>)" + kGlass + "</bsdf>", "ior"},
      {R"(<bsdf type="multilayer"><bsdf type="layer"><float name="ior" value="1.5"/></bsdf>)" + kGlass + "</bsdf>", "thickness"},
      {R"(<bsdf type="multilayer"><bsdf type="layer"><float name="ior" value="1.5"/><float name="thickness" value="5"/><float name="thick" value="5"/></bsdf>)" + kGlass + "</bsdf>", "thick"},
      {R"(<bsdf type="multilayer">)" + kGlass + "</bsdf>", "layer"},
      {R"(<bsdf type="multilayer">)" + layer(1.4, 100) + "</bsdf>", "thin_walled"},
      {R"(<bsdf type="multilayer"><boolean name="thin_walled" value="true"/>)" + layer(1.4, 100) + kGlass + "</bsdf>", "thin_walled"},
      {R"(<bsdf type="multilayer"><integer name="repeat" value="0"/>)" + layer(1.4, 100) + kGlass + "</bsdf>", "repeat"},
      {R"(<bsdf type="multilayer"><integer name="repeat" value="300"/>)" + layer(1.4, 100) + kGlass + "</bsdf>", "repeat"},
      {layer(1.4, 100), "only valid nested"},
  };
  for (const Case& c : cases) {
    const std::string e = test::build_error(scene(c.bsdf));
    EXPECT_NE(e.find("bad.xml:4"), std::string::npos) << c.bsdf << "\n -> " << e;
    EXPECT_NE(e.find(c.must_contain), std::string::npos) << c.bsdf << "\n -> " << e;
  }
}

}  // namespace
}  // namespace spectra
