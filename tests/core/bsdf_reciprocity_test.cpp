// Reciprocity of every BSDF's eval (Helmholtz reciprocity; Veach 1997, "Robust Monte Carlo
// Methods for Light Transport Simulation", §5.2 and §6.2). Our eval(wi, wo) is f(wi, wo) |cos θo|,
// with wi on the camera side, so f(wi, wo) = eval(wi, wo) / |cos θo|. We test
//   reflection:    f(wi, wo) = f(wo, wi)
//   refraction:    f(wi, wo) / n_i² = f(wo, wi) / n_o²      (Veach 1997 eq. 5.14 / Theorem 5.2:
//                  f_s(ωi→ωo)/η_o² = f_s(ωo→ωi)/η_i², for our radiance-mode BSDF with n_i the
//                  absolute index on the side of wi and n_o that of wo)
// on random direction pairs over the whole sphere, for each plugin that has a non-delta lobe
// (diffuse, twosided, roughconductor, roughdielectric and roughplastic with GGX and Beckmann,
// the rough conductor and dielectric also under a thinfilm or multilayer, morpho, principled
// opaque and as glass, principledthin), and check that
// the delta ones
// (conductor, dielectric, thinfilm) evaluate to 0 everywhere. A control shows that the refraction
// relation is not plain symmetry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "bsdf_test_helpers.h"
#include "spectra/bsdfs/conductor.h"
#include "spectra/bsdfs/diffuse.h"
#include "spectra/bsdfs/dielectric.h"
#include "spectra/bsdfs/morpho.h"
#include "spectra/bsdfs/multilayer.h"
#include "spectra/bsdfs/principled.h"
#include "spectra/bsdfs/principledthin.h"
#include "spectra/bsdfs/roughconductor.h"
#include "spectra/bsdfs/roughdielectric.h"
#include "spectra/bsdfs/roughplastic.h"
#include "spectra/bsdfs/thinfilm.h"
#include "spectra/bsdfs/twosided.h"
#include "spectra/optics/ior.h"
#include "spectra/scene/scene_description.h"

namespace spectra {
namespace {

using test::bsdf_node;

const SurfaceInteraction kSi{};

Vec3 uniform_sphere(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double z = 1 - 2 * U(rng), phi = 2 * 3.14159265358979323846 * U(rng), s = std::sqrt(std::max(0.0, 1 - z * z));
  return Vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), float(z));
}

// Absolute indices on the exterior (z > 0) and interior side; 1 and 1 for opaque BSDFs.
struct Sides {
  double n_ext = 1, n_int = 1;
};

struct Counts {
  int reflection = 0, transmission = 0;
  int ill_conditioned = 0;  // transmission pairs skipped, see below
  double worst = 0;         // largest relative violation
};

// The refraction relation is exact for directions that obey Snell's law about their generalized
// half vector h ∝ n_i wi + n_o wo, but float directions only do so to ~1e-7, and where one of them
// grazes h (|w·h| → 0) the Fresnel transmittance 1 − F(w·h) amplifies that by ~1/|w·h|²: from
// the two sides the same pair then differs by up to a few % (e.g. 0.1% at |wi·h| = 0.007 in
// double). Such pairs say nothing about the model and are skipped.
bool grazes_half_vector(Vec3 wi, Vec3 wo, double n_i, double n_o) {
  double h[3] = {n_i * wi.x + n_o * wo.x, n_i * wi.y + n_o * wo.y, n_i * wi.z + n_o * wo.z};
  const double len = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  if (!(len > 0)) return true;
  const double wi_h = (wi.x * h[0] + wi.y * h[1] + wi.z * h[2]) / len, wo_h = (wo.x * h[0] + wo.y * h[1] + wo.z * h[2]) / len;
  return std::min(std::fabs(wi_h), std::fabs(wo_h)) < 0.05;
}

// f(wi, wo) / n_i² against f(wo, wi) / n_o² for random pairs at a fixed set of wavelengths.
// `sides` gives the indices at the hero wavelength of u_lambda.
Counts check_reciprocity(const Bsdf& b, const Sides& sides, float u_lambda = 0.3f, int pairs = 20000) {
  std::mt19937_64 rng(2024);
  Counts c;
  for (int j = 0; j < pairs; ++j) {
    const Vec3 wi = uniform_sphere(rng), wo = uniform_sphere(rng);
    if (std::fabs(wi.z) < 1e-3f || std::fabs(wo.z) < 1e-3f) continue;
    SampledWavelengths w1 = SampledWavelengths::sample(u_lambda), w2 = SampledWavelengths::sample(u_lambda);
    const SampledSpectrum forward = b.eval(kSi, wi, wo, w1), backward = b.eval(kSi, wo, wi, w2);
    const double n_i = wi.z > 0 ? sides.n_ext : sides.n_int, n_o = wo.z > 0 ? sides.n_ext : sides.n_int;
    if (forward.is_black() && backward.is_black()) continue;
    if (wi.z * wo.z < 0 && grazes_half_vector(wi, wo, n_i, n_o)) {
      ++c.ill_conditioned;
      continue;
    }
    for (int k = 0; k < kNumWavelengths; ++k) {
      const double a = forward[k] / std::fabs(wo.z) / (n_i * n_i), r = backward[k] / std::fabs(wi.z) / (n_o * n_o);
      EXPECT_TRUE(std::isfinite(a) && a >= 0) << b.to_string();
      // Beckmann's exp(−tan²θ/α²) reaches float denormals far out in its tails, where a value has
      // only a few significant bits.
      if (std::max(a, r) < 1e-30) continue;
      const double violation = std::fabs(a - r) / std::max(a, r);
      c.worst = std::max(c.worst, violation);
      EXPECT_LT(violation, 1e-3) << b.to_string() << "\n  wi (" << wi.x << ", " << wi.y << ", " << wi.z << "), wo ("
                                 << wo.x << ", " << wo.y << ", " << wo.z << "), channel " << k << ": " << a << " vs "
                                 << r;
      if (k == 0) (wi.z * wo.z > 0 ? c.reflection : c.transmission)++;
    }
  }
  std::printf("%s: %d reflection and %d transmission pairs (%d grazing h skipped), worst relative violation %.2e\n",
              b.to_string().c_str(), c.reflection, c.transmission, c.ill_conditioned, c.worst);
  return c;
}

TEST(Reciprocity, Diffuse) {
  const auto b = make_diffuse_bsdf(make_uniform_spectrum(0.7f));
  EXPECT_GT(check_reciprocity(*b, {}).reflection, 3000);
}

TEST(Reciprocity, TwosidedOnBothSides) {
  std::shared_ptr<const Bsdf> front = make_diffuse_bsdf(make_uniform_spectrum(0.7f));
  std::shared_ptr<const Bsdf> back = build_roughconductor_bsdf(
      bsdf_node(R"(<bsdf type="roughconductor"><string name="distribution" value="ggx"/><string name="material" value="Cu"/><float name="alpha" value="0.3"/></bsdf>)"));
  const auto b = make_twosided_bsdf(front, back);
  const Counts c = check_reciprocity(*b, {});
  EXPECT_GT(c.reflection, 6000);  // both hemispheres
  EXPECT_EQ(c.transmission, 0);
}

TEST(Reciprocity, RoughConductor) {
  for (const char* xml :
       {R"(<bsdf type="roughconductor"><string name="distribution" value="ggx"/><string name="material" value="Au"/><float name="alpha" value="0.25"/></bsdf>)",
        R"(<bsdf type="roughconductor"><string name="distribution" value="ggx"/><string name="material" value="Al"/><float name="alpha_u" value="0.08"/><float name="alpha_v" value="0.6"/></bsdf>)",
        R"(<bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="1.0"/></bsdf>)",
        R"(<bsdf type="roughconductor"><string name="distribution" value="beckmann"/><float name="alpha_u" value="0.2"/><float name="alpha_v" value="0.5"/></bsdf>)"}) {
    const auto b = build_roughconductor_bsdf(bsdf_node(xml));
    const Counts c = check_reciprocity(*b, {});
    EXPECT_GT(c.reflection, 1000) << xml;
    EXPECT_EQ(c.transmission, 0);
  }
}

TEST(Reciprocity, RoughPlastic) {
  for (const char* xml :
       {R"(<bsdf type="roughplastic"><rgb name="diffuse_reflectance" value="0.2, 0.6, 0.9"/><float name="alpha" value="0.2"/></bsdf>)",
        R"(<bsdf type="roughplastic"><string name="distribution" value="ggx"/><float name="alpha" value="0.5"/><float name="int_ior" value="1.9"/><boolean name="nonlinear" value="true"/></bsdf>)"}) {
    const auto b = build_roughplastic_bsdf(bsdf_node(xml));
    const Counts c = check_reciprocity(*b, {});
    EXPECT_GT(c.reflection, 1000) << xml;
    EXPECT_EQ(c.transmission, 0);
  }
}

TEST(Reciprocity, Principled) {
  // Every lobe of Mitsuba's Disney BSDF is symmetric (principled.h); its glass lobe is Walter's
  // transmission times the symmetric factor √base_color · bsdf, so the index-squared relation
  // holds with its relative eta. The thin sheet has the same medium on both sides; its diffuse
  // lobes are reciprocal, its straight-through specular transmission is not (principledthin.h:
  // Mitsuba's visibility test of that lobe differs between the two directions of a pair), so the
  // sheet here has spec_trans 0.
  struct Case {
    const char* xml;
    Sides sides;
    bool transmits;
  };
  const Case cases[] = {
      {R"(<bsdf type="principled"><rgb name="base_color" value="0.8, 0.3, 0.1"/><float name="metallic" value="0.3"/>
          <float name="roughness" value="0.45"/><float name="anisotropic" value="0.5"/><float name="sheen" value="0.6"/>
          <float name="clearcoat" value="0.8"/><float name="spec_tint" value="0.4"/><float name="flatness" value="0.3"/></bsdf>)",
       {}, false},
      {R"(<bsdf type="principled"><rgb name="base_color" value="0.6, 0.9, 0.8"/><float name="spec_trans" value="0.8"/>
          <float name="roughness" value="0.4"/><float name="eta" value="1.45"/></bsdf>)",
       {1.0, 1.45}, true},
      {R"(<bsdf type="principledthin"><float name="diff_trans" value="0.9"/><float name="flatness" value="0.4"/>
          <float name="roughness" value="0.4"/><float name="eta" value="1.33"/><float name="sheen" value="0.3"/></bsdf>)",
       {}, true},
  };
  for (const Case& k : cases) {
    const SceneNode& node = bsdf_node(k.xml);
    const std::unique_ptr<Bsdf> b = node.type == "principled" ? build_principled_bsdf(node) : build_principledthin_bsdf(node);
    const Counts c = check_reciprocity(*b, k.sides);
    EXPECT_GT(c.reflection, 1000) << k.xml;
    if (k.transmits) EXPECT_GT(c.transmission, 500) << k.xml;
    else EXPECT_EQ(c.transmission, 0) << k.xml;
  }
}

TEST(Reciprocity, RoughDielectricWithTheIndexSquaredRelation) {
  struct Case {
    const char* xml;
    Sides sides;
  };
  const Case cases[] = {
      {R"(<bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="int_ior" value="1.5"/><float name="ext_ior" value="1"/><float name="alpha" value="0.3"/></bsdf>)",
       {1.0, 1.5}},
      {R"(<bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="int_ior" value="1.5"/><float name="ext_ior" value="1.33"/><float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.7"/></bsdf>)",
       {1.33, 1.5}},
      {R"(<bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="int_ior" value="1.2"/><float name="ext_ior" value="2.0"/><float name="alpha" value="0.8"/></bsdf>)",
       {2.0, 1.2}},
      {R"(<bsdf type="roughdielectric"><string name="distribution" value="beckmann"/><float name="alpha" value="0.4"/></bsdf>)",
       {1.000277, 1.5046}},  // Mitsuba's default indices
  };
  for (const Case& k : cases) {
    const auto b = build_roughdielectric_bsdf(bsdf_node(k.xml));
    const Counts c = check_reciprocity(*b, k.sides);
    EXPECT_GT(c.reflection, 500) << k.xml;
    EXPECT_GT(c.transmission, 500) << k.xml;
  }
}

TEST(Reciprocity, DispersiveRoughDielectricAtTheHeroWavelength) {
  // eval terminates the secondary wavelengths and uses the hero wavelength's index, so the
  // relation holds with n(λ_hero).
  const auto sf11 = make_named_glass("sf11");
  const auto b = make_roughdielectric_bsdf(MicrofacetDistribution(0.3f, 0.3f), sf11, make_constant(1.0), nullptr, nullptr);
  for (float u : {0.1f, 0.6f}) {
    const double n = sf11->eta(SampledWavelengths::sample(u).lambda_nm(0));
    const Counts c = check_reciprocity(*b, {1.0, n}, u);
    EXPECT_GT(c.transmission, 500);
  }
}

TEST(Reciprocity, CoatedRoughBases) {
  // A film or stack over a rough base: R(wi·h) = R(wo·h) in reflection, and the stack's power
  // transmittance is the same from both sides at Snell-related angles (Stokes relations, for
  // absorbing layers too), so the index-squared relation must hold as for the bare base.
  struct Case {
    const char* xml;
    Sides sides;
  };
  const Case cases[] = {
      {R"(<bsdf type="thinfilm"><float name="thickness" value="230"/><float name="film_ior" value="2.6"/>
          <bsdf type="roughconductor"><string name="material" value="Au"/><string name="distribution" value="ggx"/>
          <float name="alpha" value="0.25"/></bsdf></bsdf>)",
       {}},
      {R"(<bsdf type="thinfilm"><float name="thickness" value="40"/><float name="film_ior" value="2.0"/><float name="film_k" value="0.5"/>
          <bsdf type="roughdielectric"><float name="int_ior" value="1.5"/><string name="distribution" value="ggx"/>
          <float name="alpha" value="0.3"/></bsdf></bsdf>)",
       {1.0, 1.5}},
      {R"(<bsdf type="multilayer"><float name="ext_ior" value="1.33"/><integer name="repeat" value="2"/>
          <bsdf type="layer"><float name="ior" value="2.35"/><float name="thickness" value="58"/></bsdf>
          <bsdf type="layer"><float name="ior" value="1.46"/><float name="thickness" value="94"/><float name="k" value="0.02"/></bsdf>
          <bsdf type="roughdielectric"><float name="int_ior" value="1.5"/><string name="distribution" value="beckmann"/>
          <float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.5"/></bsdf></bsdf>)",
       {1.33, 1.5}},
  };
  for (const Case& k : cases) {
    const SceneNode& node = bsdf_node(k.xml);
    const auto b = node.type == "thinfilm" ? build_thinfilm_bsdf(node) : build_multilayer_bsdf(node);
    const Counts c = check_reciprocity(*b, k.sides);
    EXPECT_GT(c.reflection, 500) << k.xml;
    if (k.sides.n_int != k.sides.n_ext) EXPECT_GT(c.transmission, 200) << k.xml;
  }
}

TEST(Reciprocity, RefractionIsNotPlainSymmetry) {
  // Control: with the index factors left out, a glass interface violates f(wi, wo) = f(wo, wi)
  // by the factor (n_o / n_i)² = 2.25, which the test above would catch.
  const auto b = make_roughdielectric_bsdf(MicrofacetDistribution(0.3f, 0.3f), make_constant(1.5), make_constant(1.0),
                                           nullptr, nullptr);
  const Vec3 wi = normalize(Vec3(0.3f, 0.1f, 0.9f)), wo = normalize(Vec3(-0.2f, 0.0f, -0.95f));
  SampledWavelengths w = SampledWavelengths::sample(0.5f);
  const double forward = b->eval(kSi, wi, wo, w)[0] / std::fabs(wo.z), backward = b->eval(kSi, wo, wi, w)[0] / std::fabs(wi.z);
  ASSERT_GT(forward, 0);
  std::printf("f(wi, wo) / f(wo, wi) = %.4f for wi outside, wo inside (n_i/n_o)^2 = %.4f\n", forward / backward,
              1.0 / 2.25);
  EXPECT_NEAR(forward / backward, 1.0 / 2.25, 1e-3);
}

TEST(Reciprocity, Morpho) {
  const auto b = build_morpho_bsdf(bsdf_node(R"(<bsdf type="morpho"/>)"));
  EXPECT_GT(check_reciprocity(*b, {}).reflection, 1000);
}

TEST(Reciprocity, DeltaBsdfsEvaluateToZero) {
  // A delta lobe has no density: eval is 0 for every pair, which is trivially reciprocal; check
  // it also for the exact mirror and refraction pairs.
  const std::unique_ptr<Bsdf> deltas[] = {
      build_conductor_bsdf(bsdf_node(R"(<bsdf type="conductor"><string name="material" value="Au"/></bsdf>)")),
      build_dielectric_bsdf(bsdf_node(R"(<bsdf type="dielectric"/>)")),
      build_thinfilm_bsdf(bsdf_node(
          R"(<bsdf type="thinfilm"><float name="thickness" value="300"/><boolean name="thin_walled" value="true"/></bsdf>)")),
  };
  std::mt19937_64 rng(5);
  for (const auto& b : deltas) {
    for (int j = 0; j < 2000; ++j) {
      const Vec3 wi = uniform_sphere(rng);
      SampledWavelengths w = SampledWavelengths::sample(0.4f);
      EXPECT_TRUE(b->eval(kSi, wi, uniform_sphere(rng), w).is_black()) << b->to_string();
      EXPECT_TRUE(b->eval(kSi, wi, Vec3(-wi.x, -wi.y, wi.z), w).is_black()) << b->to_string();
      const auto s = b->sample(kSi, wi, 0.7f, Vec2(0.2f, 0.3f), w);
      if (s) EXPECT_TRUE(b->eval(kSi, wi, s->wo, w).is_black()) << b->to_string();
    }
  }
}

}  // namespace
}  // namespace spectra
