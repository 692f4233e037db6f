#pragma once
// Helpers shared by the BSDF suites of tests/core: directions given by their angles, the
// unpolarised Fresnel reflectance of a dielectric interface written out independently of
// core/src/optics, the scene node of a <bsdf> written inline, and the directional albedo of a
// glossy BSDF by its own sampler.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/scene/scene_description.h"
#include "spectra/math/vector.h"

namespace spectra::test {

// The unit direction at polar angle θ = theta_degrees from the shading normal +z (from −z when
// `below`) and azimuth φ = phi_degrees about it.
inline Vec3 direction_at(double theta_degrees, double phi_degrees = 30.0, bool below = false) {
  constexpr double kPi = 3.14159265358979323846;
  const double t = theta_degrees * kPi / 180, p = phi_degrees * kPi / 180;
  const double z = std::cos(t) * (below ? -1 : 1);
  return Vec3(float(std::sin(t) * std::cos(p)), float(std::sin(t) * std::sin(p)), float(z));
}
// Some suites once had direction_at(theta, below): a bool in the azimuth's place would silently
// mean φ = 0° or 1°, so such a call does not compile.
template <typename B, typename... Rest, typename = std::enable_if_t<std::is_same_v<B, bool>>>
Vec3 direction_at(double theta_degrees, B below, Rest...) = delete;

// Unpolarised reflectance of a dielectric interface n1 → n2 at incidence cos θi (Born & Wolf
// §1.5.2 eq. 21), written out with sines and cosines; 1 beyond the critical angle.
inline double fresnel_reference(double n1, double n2, double cos_i) {
  const double sin_i = std::sqrt(std::max(0.0, 1 - cos_i * cos_i)), sin_t = n1 / n2 * sin_i;
  if (sin_t >= 1) return 1.0;
  const double cos_t = std::sqrt(1 - sin_t * sin_t);
  const double rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
  const double rp = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t);
  return 0.5 * (rs * rs + rp * rp);
}

// The node of the first element of `bsdf_xml` (one <bsdf> written inline), parsed as the body of
// a scene. Its description is kept for the whole test binary, so the reference stays valid.
inline const SceneNode& bsdf_node(const std::string& bsdf_xml) {
  static std::vector<SceneDescription> keep;  // nodes live as long as their description
  keep.push_back(parse_scene_description("<scene version=\"3.0.0\">" + bsdf_xml + "</scene>", "inline.xml"));
  return *keep.back().root->children.at(0);
}

// A <bsdf> written inline, with its nested ones, built by the plugin registry as the scene
// builder builds it.
class InlineBsdfs final : public BuildContext {
 public:
  std::shared_ptr<const Bsdf> bsdf(const SceneNode& node) override { return bsdf_plugins().find(node.type)->build(node, *this); }
  void warn(const std::string&) override {}
};
inline std::shared_ptr<const Bsdf> build_bsdf(const std::string& bsdf_xml) {
  InlineBsdfs context;
  return context.bsdf(bsdf_node(bsdf_xml));
}

// Directional albedo ∫ f |cos θo| dωo of a glossy BSDF as its mean sample weight (stratified over
// an n × n grid, u1 random) at `wavelengths`, with the radiance-mode 1/η² of refraction undone
// (η_ti² per transmitted sample) so that it counts energy; `reflected` is the glossy reflection's
// part. It rests on the sampler's weights being f |cos θo| / pdf, which the suites check.
struct Albedo {
  SampledSpectrum total, reflected;
};
inline Albedo albedo(const Bsdf& b, Vec3 wi, const SampledWavelengths& wavelengths, int n = 256) {
  const SurfaceInteraction si{};
  Albedo a;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      SampledWavelengths w = wavelengths;
      const Vec2 u((i + U(rng)) / n, (j + U(rng)) / n);
      const auto s = b.sample(si, wi, U(rng), u, w);
      if (!s) continue;
      const bool refl = s->lobe == kBsdfGlossyReflection;
      const SampledSpectrum e = s->weight * (refl ? 1.0f : s->eta * s->eta);
      a.total += e;
      if (refl) a.reflected += e;
    }
  a.total *= 1.0f / (n * n);
  a.reflected *= 1.0f / (n * n);
  return a;
}

}  // namespace spectra::test
