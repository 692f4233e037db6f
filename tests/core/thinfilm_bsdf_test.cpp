// `thinfilm` BSDF against independent references: at d = 0 (and for a film matching the ambient)
// it must equal the bare dielectric and conductor BSDFs, whose Fresnel term is a separate code path
// (fresnel.h, not the Airy sum); a free-standing film against the closed form of a plane-parallel
// plate (Born & Wolf §7.6.1: R = F sin²(δ/2) / (1 + F sin²(δ/2)), written out here in double); a
// film on glass at normal incidence against the real closed form of Heavens (1955) eq. (4.13); the
// quarter-wave anti-reflection condition; R + T = 1 for lossless films; reciprocity of the
// transmittance through an absorbing film; spectral termination rules; white furnaces; and the
// builder's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "film_bsdf_helpers.h"
#include "render_helpers.h"
#include "spectra/bsdfs/conductor.h"
#include "spectra/bsdfs/dielectric.h"
#include "spectra/bsdfs/thinfilm.h"
#include "spectra/optics/ior.h"

namespace spectra {
namespace {

constexpr double kPi = 3.14159265358979323846;
const SurfaceInteraction kSi{};

using test::bsdf_from;
using test::direction_at;
using test::Lobes;
using test::lobes;
using test::sphere_scene_with;

std::string film_xml(const std::string& thickness, const std::string& film_ior, const std::string& inner,
                     const std::string& extra = "") {
  return R"(<bsdf type="thinfilm"><float name="thickness" value=")" + thickness +
         R"("/><float name="film_ior" value=")" + film_ior + R"("/>)" + extra + inner + "</bsdf>";
}

// Unpolarised reflectance of a plane-parallel plate of index n and thickness d in air, at vacuum
// wavelength λ and incidence θ (Born & Wolf §7.6.1, eq. (16)): for each polarisation, with ρ the
// single-surface amplitude reflectance, R = F sin²(δ/2)/(1 + F sin²(δ/2)), F = 4ρ²/(1 − ρ²)²,
// δ = 4π n d cos θt / λ.
double plate_reflectance(double n, double d_nm, double lambda_nm, double cos_i) {
  const double sin_i = std::sqrt(1 - cos_i * cos_i), sin_t = sin_i / n, cos_t = std::sqrt(1 - sin_t * sin_t);
  const double rs = (cos_i - n * cos_t) / (cos_i + n * cos_t), rp = (n * cos_i - cos_t) / (n * cos_i + cos_t);
  const double half_delta = 2 * kPi * n * d_nm * cos_t / lambda_nm;
  double R = 0;
  for (double rho : {rs, rp}) {
    const double F = 4 * rho * rho / ((1 - rho * rho) * (1 - rho * rho));
    const double s2 = std::sin(half_delta) * std::sin(half_delta);
    R += 0.5 * F * s2 / (1 + F * s2);
  }
  return R;
}

// ------------------------------------------------------------------------------ d = 0: the base

TEST(ThinFilm, ZeroThicknessEqualsBareDielectric) {
  const auto film = bsdf_from(film_xml("0", "1.8", R"(<bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>)",
                                       R"(<float name="ext_ior" value="1.0"/>)"));
  const auto bare = bsdf_from(R"(<bsdf type="dielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/></bsdf>)");
  int checked = 0;
  for (bool below : {false, true})
    for (double theta : {0.0, 25.0, 41.0, 60.0, 85.0, 89.9}) {
      const Vec3 wi = direction_at(theta, 30, below);
      const Lobes f = lobes(*film, wi, 0.37f), b = lobes(*bare, wi, 0.37f);
      ASSERT_EQ(f.has_t, b.has_t) << theta;
      for (int i = 0; i < kNumWavelengths; ++i) {
        EXPECT_NEAR(f.R[i], b.R[i], 2e-5 + 1e-4 * b.R[i]) << "theta " << theta << (below ? " inside" : "");
        if (b.has_t) EXPECT_NEAR(f.T[i], b.T[i], 2e-5 + 1e-4 * b.T[i]) << "theta " << theta;
        ++checked;
      }
      EXPECT_FLOAT_EQ(f.wo_r.z, b.wo_r.z);
      if (b.has_t) {
        EXPECT_NEAR(f.wo_t.x, b.wo_t.x, 1e-6f);
        EXPECT_NEAR(f.wo_t.z, b.wo_t.z, 1e-6f);
        EXPECT_FLOAT_EQ(f.eta_t, b.eta_t);
      }
    }
  EXPECT_EQ(checked, 48);
}

TEST(ThinFilm, ZeroThicknessEqualsBareGold) {
  const auto film = bsdf_from(film_xml("0", "1.45", R"(<bsdf type="conductor"><string name="material" value="Au"/></bsdf>)"));
  const auto bare = bsdf_from(R"(<bsdf type="conductor"><string name="material" value="Au"/></bsdf>)");
  for (double theta : {0.0, 45.0, 80.0, 89.9})
    for (float u : {0.1f, 0.6f}) {
      const Lobes f = lobes(*film, direction_at(theta), u), b = lobes(*bare, direction_at(theta), u);
      for (int i = 0; i < kNumWavelengths; ++i) EXPECT_NEAR(f.R[i], b.R[i], 1e-4 * b.R[i]) << theta;
    }
}

// A film with the ambient's index is no film at all, whatever its thickness.
TEST(ThinFilm, FilmMatchingTheAmbientIsInvisible) {
  const auto film = bsdf_from(film_xml("733", "1.0", R"(<bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>)"));
  const auto bare = bsdf_from(R"(<bsdf type="dielectric"><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/></bsdf>)");
  for (double theta : {0.0, 30.0, 70.0}) {
    const Lobes f = lobes(*film, direction_at(theta), 0.8f), b = lobes(*bare, direction_at(theta), 0.8f);
    for (int i = 0; i < kNumWavelengths; ++i) EXPECT_NEAR(f.R[i], b.R[i], 1e-4 * b.R[i] + 1e-6) << theta;
  }
}

// ------------------------------------------------------------------------------ closed forms

TEST(ThinFilm, FreeStandingFilmMatchesPlaneParallelPlate) {
  double max_err = 0;
  for (double d : {90.0, 500.0, 700.0, 1000.0, 1500.0}) {
    const auto bubble = bsdf_from(film_xml(std::to_string(d), "1.33", "", R"(<boolean name="thin_walled" value="true"/>)"));
    for (double theta : {0.0, 30.0, 60.0, 85.0})
      for (bool below : {false, true})
        for (float u : {0.05f, 0.45f, 0.85f}) {
          const Vec3 wi = direction_at(theta, 30, below);
          const Lobes l = lobes(*bubble, wi, u);
          SampledWavelengths w = SampledWavelengths::sample(u);
          ASSERT_TRUE(l.has_t);
          EXPECT_FLOAT_EQ(l.wo_t.x, -wi.x) << "straight through";
          EXPECT_FLOAT_EQ(l.wo_t.z, -wi.z);
          EXPECT_FLOAT_EQ(l.wo_r.z, wi.z);
          for (int i = 0; i < kNumWavelengths; ++i) {
            const double R = plate_reflectance(1.33, d, w.lambda_nm(i), std::cos(theta * kPi / 180));
            max_err = std::max(max_err, std::fabs(l.R[i] - R));
            EXPECT_NEAR(l.R[i], R, 5e-4) << "d " << d << " theta " << theta << " lambda " << w.lambda_nm(i);
            EXPECT_NEAR(l.R[i] + l.T[i], 1.0, 1e-5) << "lossless: R + T = 1";
          }
        }
  }
  std::printf("free-standing film vs plate closed form: max |dR| = %.2e\n", max_err);
}

// Film n1 on a substrate n2 in air at normal incidence (Heavens 1955, eq. 4.13):
// R = (r01² + r12² + 2 r01 r12 cos 2β) / (1 + r01² r12² + 2 r01 r12 cos 2β), β = 2π n1 d / λ.
TEST(ThinFilm, FilmOnGlassAtNormalIncidenceMatchesClosedForm) {
  const double n1 = 1.33, n2 = 1.5;
  const double r01 = (1 - n1) / (1 + n1), r12 = (n1 - n2) / (n1 + n2);
  for (double d : {100.0, 350.0, 1200.0}) {
    const auto film = bsdf_from(film_xml(std::to_string(d), "1.33", R"(<bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>)"));
    for (float u : {0.2f, 0.7f}) {
      SampledWavelengths w = SampledWavelengths::sample(u);
      const Lobes l = lobes(*film, Vec3(0, 0, 1), u);
      for (int i = 0; i < kNumWavelengths; ++i) {
        const double c = std::cos(4 * kPi * n1 * d / w.lambda_nm(i));
        const double R = (r01 * r01 + r12 * r12 + 2 * r01 * r12 * c) / (1 + r01 * r01 * r12 * r12 + 2 * r01 * r12 * c);
        EXPECT_NEAR(l.R[i], R, 2e-5) << "d " << d << " lambda " << w.lambda_nm(i);
        // Entering glass: T / η² is what the weight carries (radiance compression).
        EXPECT_NEAR(l.T[i] * l.eta_t * l.eta_t + l.R[i], 1.0, 1e-5);
      }
    }
  }
}

// A quarter-wave layer n2 between n1 and n3 reaches R = ((n1 n3 − n2²)/(n1 n3 + n2²))² at the
// wavelength λ0 = 4 n2 d.
TEST(ThinFilm, QuarterWaveCoatingReachesItsMinimum) {
  const double n1 = 1.0, n2 = 1.38, n3 = 1.52;  // MgF2 on crown glass
  SampledWavelengths w = SampledWavelengths::sample(0.41f);
  const double lambda0 = w.lambda_nm(0), d = lambda0 / (4 * n2);
  const auto film = bsdf_from(film_xml(std::to_string(d), "1.38", R"(<bsdf type="dielectric"><float name="int_ior" value="1.52"/></bsdf>)"));
  const Lobes l = lobes(*film, Vec3(0, 0, 1), 0.41f);
  const double expected = std::pow((n1 * n3 - n2 * n2) / (n1 * n3 + n2 * n2), 2);
  std::printf("quarter wave at %.1f nm: R = %.6f, closed form %.6f, bare glass %.4f\n", lambda0, l.R[0], expected,
              std::pow((n3 - 1) / (n3 + 1), 2));
  EXPECT_NEAR(l.R[0], expected, 2e-5);
}

// Total internal reflection from inside the glass: a film cannot open a way out into air.
TEST(ThinFilm, TotalInternalReflectionReflectsEverything) {
  const auto film = bsdf_from(film_xml("300", "1.33", R"(<bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>)"));
  for (double theta : {42.0, 60.0, 89.9}) {
    const Lobes l = lobes(*film, direction_at(theta, 30, true), 0.3f);
    EXPECT_FALSE(l.has_t) << theta;
    for (int i = 0; i < kNumWavelengths; ++i) EXPECT_NEAR(l.R[i], 1.0, 1e-5) << theta;
  }
}

// An absorbing film: R + T < 1, and the transmittance is the same in both directions (reciprocity
// of the transmitted power, Stokes relations for non-magnetic media) although R differs.
TEST(ThinFilm, AbsorbingFilmIsReciprocalInTransmission) {
  const auto film = bsdf_from(film_xml("40", "2.0", R"(<bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>)",
                                       R"(<float name="film_k" value="0.5"/>)"));
  for (double theta : {0.0, 30.0, 55.0}) {
    const Vec3 wi = direction_at(theta);
    const Lobes fwd = lobes(*film, wi, 0.5f);
    ASSERT_TRUE(fwd.has_t);
    const Lobes bwd = lobes(*film, fwd.wo_t, 0.5f);
    ASSERT_TRUE(bwd.has_t);
    EXPECT_NEAR(bwd.wo_t.z, wi.z, 1e-5f) << "the reverse path leaves along the incident direction";
    for (int i = 0; i < kNumWavelengths; ++i) {
      const double T_fwd = fwd.T[i] * fwd.eta_t * fwd.eta_t, T_bwd = bwd.T[i] * bwd.eta_t * bwd.eta_t;
      EXPECT_NEAR(T_fwd, T_bwd, 1e-4 * T_fwd) << theta;
      EXPECT_LT(fwd.R[i] + T_fwd, 0.99) << "absorbs";
      EXPECT_GT(fwd.R[i], 0.0f);
    }
  }
}

// A textured thickness is looked up at the hit: a checkerboard of 0 nm and 500 nm gives no film
// (R = 0, T = 1 for a free-standing film) on one square and the plate of 500 nm on the other
// (a float checkerboard has color1 at the uv origin's square, as Mitsuba's eval_1).
TEST(ThinFilm, TexturedThicknessIsReadAtTheHit) {
  const auto bubble = bsdf_from(R"(<bsdf type="thinfilm"><boolean name="thin_walled" value="true"/>
      <texture name="thickness" type="checkerboard"><float name="color0" value="0"/><float name="color1" value="500"/></texture>
      </bsdf>)");
  for (const auto& [uv, d] : {std::pair{Vec2(0.75f, 0.25f), 0.0}, std::pair{Vec2(0.25f, 0.25f), 500.0}}) {
    SurfaceInteraction si;
    si.uv = uv;
    SampledWavelengths w = SampledWavelengths::sample(0.6f);
    const auto s = bubble->sample(si, direction_at(20), 0.0f, Vec2(0.5f, 0.5f), w);
    ASSERT_TRUE(s);
    if (d == 0) {
      EXPECT_EQ(s->lobe, unsigned(kBsdfDeltaTransmission)) << "no film: nothing to reflect";
      for (int i = 0; i < kNumWavelengths; ++i) EXPECT_NEAR(s->weight[i] * s->pdf, 1.0, 1e-5);
    } else {
      ASSERT_EQ(s->lobe, unsigned(kBsdfDeltaReflection));
      for (int i = 0; i < kNumWavelengths; ++i)
        EXPECT_NEAR(s->weight[i] * s->pdf, plate_reflectance(1.33, d, w.lambda_nm(i), std::cos(20 * kPi / 180)), 5e-4);
    }
  }
}

// ------------------------------------------------------------------------------ spectral rules

TEST(ThinFilm, DispersionTerminatesOnlyRefractionIntoADispersiveBase) {
  struct Case {
    std::string xml;
    bool terminate_on_transmission;
  };
  const Case cases[] = {
      {R"(<bsdf type="thinfilm"><float name="thickness" value="400"/><string name="film_ior" value="glass:bk7"/>
           <boolean name="thin_walled" value="true"/></bsdf>)", false},
      {R"(<bsdf type="thinfilm"><float name="thickness" value="400"/><string name="film_ior" value="glass:bk7"/>
           <bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf></bsdf>)", false},
      {R"(<bsdf type="thinfilm"><float name="thickness" value="400"/><float name="film_ior" value="1.33"/>
           <bsdf type="dielectric"><string name="int_ior" value="glass:sf11"/></bsdf></bsdf>)", true},
  };
  for (const Case& c : cases) {
    const auto bsdf = bsdf_from(c.xml);
    for (float u1 : {0.0f, 0.999999f}) {
      SampledWavelengths w = SampledWavelengths::sample(0.3f);
      const auto s = bsdf->sample(kSi, direction_at(35), u1, Vec2(0.5f, 0.5f), w);
      ASSERT_TRUE(s);
      const bool expect = c.terminate_on_transmission && s->lobe == kBsdfDeltaTransmission;
      EXPECT_EQ(w.secondary_terminated(), expect) << c.xml << " lobe " << s->lobe;
      if (!expect)
        for (int i = 1; i < kNumWavelengths; ++i) EXPECT_GT(s->weight[i], 0.0f);
    }
  }
}

// The lobe choice follows the mean R over the wavelengths and the weights undo it exactly:
// E[weight] over u1 is R + T (= 1 here) per wavelength.
TEST(ThinFilm, LobeChoiceIsUnbiasedPerWavelength) {
  const auto bubble = bsdf_from(film_xml("500", "1.33", "", R"(<boolean name="thin_walled" value="true"/>)"));
  const int n = 20000;
  SampledSpectrum sum(0.0f);
  int reflected = 0;
  for (int j = 0; j < n; ++j) {
    SampledWavelengths w = SampledWavelengths::sample(0.55f);
    const auto s = bubble->sample(kSi, direction_at(50), (j + 0.5f) / n, Vec2(0.5f, 0.5f), w);
    ASSERT_TRUE(s);
    sum += s->weight * (1.0f / n);
    reflected += s->lobe == kBsdfDeltaReflection;
  }
  const Lobes l = lobes(*bubble, direction_at(50), 0.55f);
  // The defensive mixture of fresnel_term.h, from the lobes' R and T (here R + T = 1).
  const double p_reflect = 0.5 * l.R.average() / (l.R.average() + l.T.average()) + 0.25;
  EXPECT_NEAR(double(reflected) / n, p_reflect, 1e-4) << "P(reflect)";
  for (int i = 0; i < kNumWavelengths; ++i) EXPECT_NEAR(sum[i], 1.0, 2e-3);
}

// ------------------------------------------------------------------------------ furnaces

// test::sphere_under_sky at `spp` samples per pixel: the lobe choice of a film (fresnel_term.h)
// gives weights that vary between wavelengths, so a film in a furnace is not zero-variance the way
// a bare dielectric nearly is, and 64 spp leave ~2 % of noise.
test::SkyFurnace furnace(const std::string& bsdf_xml, int spp, int max_depth) {
  return test::sphere_under_sky(bsdf_xml, false, max_depth, test::kUniformD65Sky, "inline.xml", spp);
}

// A lossless bubble in a uniform sky reflects and transmits everything, unbent: it must vanish.
TEST(ThinFilmFurnace, LosslessBubbleVanishesUnderConstantSky) {
  const auto [centre, corners, invalid] = furnace(
      R"(<bsdf type="thinfilm"><boolean name="thin_walled" value="true"/><float name="thickness" value="500"/></bsdf>)",
      1024, 50);
  std::printf("bubble furnace: centre (%.4f, %.4f, %.4f), corners (%.4f, %.4f, %.4f)\n", centre.x, centre.y,
              centre.z, corners.x, corners.y, corners.z);
  // Against the sky's exact value: D65 develops to linear sRGB (1, 1, 1) (film_test). The
  // corners, sky alone, carry the same ~0.5% of spectral noise as the centre.
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], 1.0, 0.01) << "channel " << c;
  EXPECT_EQ(invalid, 0);
}

TEST(ThinFilmFurnace, CoatedGlassSphereVanishesUnderConstantSky) {
  const auto [centre, corners, invalid] =
      furnace(film_xml("350", "1.33", R"(<bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>)"), 1024, 100);
  std::printf("coated glass furnace: centre (%.4f, %.4f, %.4f), corners (%.4f, %.4f, %.4f)\n", centre.x, centre.y,
              centre.z, corners.x, corners.y, corners.z);
  // Against the sky's exact value: D65 develops to linear sRGB (1, 1, 1) (film_test). The
  // corners, sky alone, carry the same ~0.5% of spectral noise as the centre.
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], 1.0, 0.01) << "channel " << c;
  EXPECT_EQ(invalid, 0);
}

// Over dispersive glass (SF11) the refracted branch of the integrator's split (Bsdf::
// split_delta_lobes) drops its secondary wavelengths while the reflected one keeps them: each
// branch's radiance must be rescaled to the parent path's wavelengths for the sphere to vanish
// (without it the refracted hero would count a quarter, and the dropped wavelengths too). Paths that keep one wavelength are
// noisier (the red reads 0.967 at 2048 spp): 2 % at 8192 spp, where the centre reads (0.991,
// 1.003, 1.006), and (0.990, 1.007, 1.008) without the split.
TEST(ThinFilmFurnace, CoatedDispersiveGlassSphereVanishesUnderConstantSky) {
  const auto [centre, corners, invalid] = furnace(
      film_xml("350", "1.33", R"(<bsdf type="dielectric"><string name="int_ior" value="glass:sf11"/></bsdf>)"), 8192, 100);
  std::printf("coated SF11 furnace: centre (%.4f, %.4f, %.4f), corners (%.4f, %.4f, %.4f)\n", centre.x, centre.y,
              centre.z, corners.x, corners.y, corners.z);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(centre[c], 1.0, 0.02) << "channel " << c;
  EXPECT_EQ(invalid, 0);
}

// The furnace can fail: an absorbing bubble shows against the sky.
TEST(ThinFilmFurnace, AbsorbingBubbleIsVisible) {
  const auto [centre, corners, invalid] = test::sphere_under_sky(
      R"(<bsdf type="thinfilm"><boolean name="thin_walled" value="true"/><float name="thickness" value="200"/>
         <float name="film_k" value="0.2"/></bsdf>)",
      false, 50);
  for (int c = 0; c < 3; ++c) EXPECT_LT(centre[c], 0.9 * corners[c]) << "channel " << c;
  EXPECT_EQ(invalid, 0);
}

// ------------------------------------------------------------------------------ builder errors

TEST(ThinFilmBuilder, ErrorsNameFileLineAndParameter) {
  const std::string glass = R"(<bsdf type="dielectric"/>)";
  struct Case {
    std::string bsdf, must_contain;
  };
  const Case cases[] = {
      {film_xml("-5", "1.33", glass), "thickness"},
      {film_xml("25000", "1.33", glass), "thickness"},
      {film_xml("nan", "1.33", glass), "thickness"},
      {film_xml("100", "1.33", glass, R"(<float name="film_k" value="-0.1"/>)"), "film_k"},
      {film_xml("100", "-1.33", glass), "film_ior"},
      {film_xml("100", "1.33", glass, R"(<float name="ext_ior" value="0"/>)"), "ext_ior"},
      {film_xml("100", "1.33", ""), "thin_walled"},
      {film_xml("100", "1.33", glass, R"(<boolean name="thin_walled" value="true"/>)"), "thin_walled"},
      {film_xml("100", "1.33", glass + glass), "second"},
      {film_xml("100", "1.33", R"(<bsdf type="diffuse"/>)"), "diffuse"},
      {film_xml("100", "1.33", R"(<bsdf type="dielectric"><float name="ext_ior" value="1.2"/></bsdf>)"), "ext_ior"},
      {R"(<bsdf type="thinfilm"><boolean name="thin_walled" value="true"/></bsdf>)", "thickness"},
      {R"(<bsdf type="thinfilm"><boolean name="thin_walled" value="true"/><texture name="thickness" type="checkerboard">
          <float name="color0" value="0"/><float name="color1" value="30000"/></texture></bsdf>)", "thickness"},
      {film_xml("100", "1.33", "", R"(<boolean name="thin_walled" value="true"/><float name="thikness" value="1"/>)"),
       "thikness"},
  };
  for (const Case& c : cases) {
    const std::string e = test::build_error(sphere_scene_with(c.bsdf));
    EXPECT_NE(e.find("bad.xml:"), std::string::npos) << c.bsdf << "\n -> " << e;
    EXPECT_NE(e.find(c.must_contain), std::string::npos) << c.bsdf << "\n -> " << e;
  }
  // The line of the parameter: the bsdf sits on line 4 of sphere_scene_with's text.
  const std::string neg = test::build_error(sphere_scene_with(film_xml("-5", "1.33", glass)));
  EXPECT_NE(neg.find("bad.xml:4"), std::string::npos) << neg;
  EXPECT_EQ(test::build_error(sphere_scene_with(film_xml("100", "1.33", glass))), "(no error)");
  EXPECT_EQ(test::build_error(sphere_scene_with(film_xml("100", "1.33", R"(<bsdf type="conductor"><string name="material" value="Au"/></bsdf>)"))),
            "(no error)");
  EXPECT_NE(supported_plugins("bsdf").find("thinfilm"), std::string::npos);
}

}  // namespace
}  // namespace spectra
