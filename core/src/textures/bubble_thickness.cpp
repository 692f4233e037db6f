#include "spectra/textures/bubble_thickness.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "scene/hash.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

constexpr double kPiD = 3.14159265358979323846;
constexpr int kSteps = 512;  // table of D(θ) over [0, π]

// D(θ) at θ_j = jπ/kSteps. I(θ) accumulates per step by Simpson's rule in u = φ^(1/3)
// (dφ = 3u² du), where the integrand sin^(1/3)(u³)·3u² is smooth even at φ = 0.
struct DrainageTable {
  std::array<double, kSteps + 1> D{};
  DrainageTable() {
    const auto integrand = [](double u) { return std::cbrt(std::sin(u * u * u)) * 3 * u * u; };
    double I = 0;
    D[0] = 1.0;
    for (int j = 1; j <= kSteps; ++j) {
      const double u0 = std::cbrt((j - 1) * kPiD / kSteps), u1 = std::cbrt(j * kPiD / kSteps);
      constexpr int kSub = 16;  // even
      const double h = (u1 - u0) / kSub;
      double s = integrand(u0) + integrand(u1);
      for (int k = 1; k < kSub; ++k) s += integrand(u0 + k * h) * (k % 2 ? 4 : 2);
      I += s * h / 3;
      const double sin_t = std::sin(j * kPiD / kSteps);
      // At θ = π the profile diverges (the pool); a large finite value is clamped by max_nm.
      D[j] = sin_t > 1e-12 ? std::sqrt(4 * I / 3) / std::cbrt(sin_t * sin_t) : 1e12;
    }
  }
};

const DrainageTable& drainage_table() {
  static const DrainageTable table;
  return table;
}

// ---- gradient noise (Perlin 2002), own lattice hash -----------------------------------------

float fade(float t) { return t * t * t * (t * (t * 6 - 15) + 10); }

float gradient_dot(uint64_t h, float x, float y, float z) {
  // The 12 edge directions of a cube (Perlin 2002), picked by the hash.
  switch (h % 12) {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return x + z;
    case 5: return -x + z;
    case 6: return x - z;
    case 7: return -x - z;
    case 8: return y + z;
    case 9: return -y + z;
    case 10: return y - z;
    default: return -y - z;
  }
}

uint64_t lattice_hash(int64_t i, int64_t j, int64_t k, uint64_t seed) {
  uint64_t h = mix64(seed * kGolden + 0x51ed270b27f0e6a9ULL);
  h = mix64(h ^ uint64_t(i));
  h = mix64(h ^ uint64_t(j) * kGolden);
  return mix64(h ^ uint64_t(k) * 0xd1b54a32d192ed03ULL);
}

float lerp(float t, float a, float b) { return a + t * (b - a); }

float gradient_noise(Vec3 p, uint64_t seed) {
  const float fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
  const int64_t i = int64_t(fx), j = int64_t(fy), k = int64_t(fz);
  const float x = p.x - fx, y = p.y - fy, z = p.z - fz;
  const float u = fade(x), v = fade(y), w = fade(z);
  const auto g = [&](int di, int dj, int dk) {
    return gradient_dot(lattice_hash(i + di, j + dj, k + dk, seed), x - di, y - dj, z - dk);
  };
  return lerp(w, lerp(v, lerp(u, g(0, 0, 0), g(1, 0, 0)), lerp(u, g(0, 1, 0), g(1, 1, 0))),
              lerp(v, lerp(u, g(0, 0, 1), g(1, 0, 1)), lerp(u, g(0, 1, 1), g(1, 1, 1))));
}

class BubbleThicknessTexture final : public Texture {
 public:
  explicit BubbleThicknessTexture(const BubbleThicknessParams& p) : p_(p), up_(normalize(p.up)) {}

  SampledSpectrum eval(const SurfaceInteraction& si, const SampledWavelengths&) const override {
    return SampledSpectrum(eval_float(si));
  }

  float eval_float(const SurfaceInteraction& si) const override {
    const Vec3 r = si.p - p_.center;
    const float len = norm(r);
    if (!(len > 0) || !std::isfinite(len)) return p_.min_nm;
    const Vec3 d = r * (1.0f / len);
    const double theta = std::acos(std::clamp(double(dot(d, up_)), -1.0, 1.0));
    float h = p_.top_nm * float(bubble_drainage_profile(theta));
    if (p_.swirl_nm > 0) {
      const Vec3 x = d * p_.swirl_scale;
      // Fixed offsets decorrelate the three warp components.
      const Vec3 warp(gradient_noise(x + Vec3(17.3f, 4.1f, 9.7f), p_.seed),
                      gradient_noise(x + Vec3(-8.6f, 21.9f, 3.3f), p_.seed),
                      gradient_noise(x + Vec3(5.2f, -13.4f, 30.1f), p_.seed));
      const float n = std::clamp(gradient_noise(x + warp * p_.swirl_warp, p_.seed), -1.0f, 1.0f);
      h += p_.swirl_nm * n;
    }
    if (!std::isfinite(h)) h = p_.max_nm;  // D's divergence at the very bottom
    return std::clamp(h, p_.min_nm, p_.max_nm);
  }

  float min_value() const override { return p_.min_nm; }
  float max_value() const override { return p_.max_nm; }

  std::string to_string() const override {
    std::ostringstream s;
    s << "bubble_thickness(top_nm=" << p_.top_nm << ", min_nm=" << p_.min_nm << ", max_nm=" << p_.max_nm
      << ", swirl_nm=" << p_.swirl_nm << ", swirl_scale=" << p_.swirl_scale << ", swirl_warp=" << p_.swirl_warp
      << ", seed=" << p_.seed << ")";
    return s.str();
  }

 private:
  BubbleThicknessParams p_;
  Vec3 up_;
};

void require(bool ok, const char* name, const char* range, float value) {
  if (ok) return;
  std::ostringstream s;
  s << "parameter '" << name << "' must be " << range << ", got " << value;
  throw std::invalid_argument(s.str());
}

}  // namespace

double bubble_drainage_profile(double theta) {
  const auto& D = drainage_table().D;
  const double x = std::clamp(theta, 0.0, kPiD) / kPiD * kSteps;
  const int j = std::min(int(x), kSteps - 1);
  const double t = x - j;
  return D[j] + t * (D[j + 1] - D[j]);
}

std::shared_ptr<const Texture> make_bubble_thickness_texture(const BubbleThicknessParams& p) {
  require(p.top_nm > 0 && std::isfinite(p.top_nm), "top_nm", "finite and positive (nm)", p.top_nm);
  require(p.min_nm >= 0 && std::isfinite(p.min_nm), "min_nm", "finite and >= 0 (nm)", p.min_nm);
  require(p.max_nm > p.min_nm && p.max_nm <= 20000, "max_nm", "greater than min_nm and at most 20000 (nm)",
          p.max_nm);
  require(p.swirl_nm >= 0 && std::isfinite(p.swirl_nm), "swirl_nm", "finite and >= 0 (nm)", p.swirl_nm);
  require(p.swirl_scale > 0 && p.swirl_scale < 1e4f, "swirl_scale", "in (0, 10000)", p.swirl_scale);
  require(p.swirl_warp >= 0 && p.swirl_warp < 1e4f, "swirl_warp", "in [0, 10000)", p.swirl_warp);
  require(is_finite(p.center), "center", "finite", p.center.x);
  require(norm(p.up) > 0 && is_finite(p.up), "up", "a finite non-zero vector", norm(p.up));
  return std::make_shared<BubbleThicknessTexture>(p);
}

Plugin<TextureFactory> bubble_thickness_texture_plugin() {
  return {"bubble_thickness",
          [](const SceneNode& node, TextureRole) -> std::shared_ptr<const Texture> {
            BubbleThicknessParams p;
            p.top_nm = float(node.get_float("top_nm", p.top_nm));
            p.min_nm = float(node.get_float("min_nm", p.min_nm));
            p.max_nm = float(node.get_float("max_nm", p.max_nm));
            p.swirl_nm = float(node.get_float("swirl_nm", p.swirl_nm));
            p.swirl_scale = float(node.get_float("swirl_scale", p.swirl_scale));
            p.swirl_warp = float(node.get_float("swirl_warp", p.swirl_warp));
            const int64_t seed = node.get_int("seed", 0);
            if (seed < 0) node.fail("seed", "must be >= 0");
            p.seed = uint64_t(seed);
            p.center = node.get_point("center", p.center);
            p.up = node.get_point("up", p.up);
            return make_bubble_thickness_texture(p);
          },
          "The thickness in nm of a draining soap film on a sphere, with swirls (a float texture).",
          {{"top_nm", "float", "250", "drainage thickness at the top (θ = 0), nm, > 0"},
           {"min_nm", "float", "10", "lower clamp, nm, ≥ 0"},
           {"max_nm", "float", "1500", "upper clamp (the pool at the bottom), nm, ≤ 20000, > min_nm"},
           {"swirl_nm", "float", "120", "swirl amplitude, nm, ≥ 0 (0: drainage only)"},
           {"swirl_scale", "float", "2.5", "swirl frequency on the unit sphere, > 0"},
           {"swirl_warp", "float", "1.5", "domain-warp strength (how curled the swirls are), ≥ 0"},
           {"seed", "integer", "0", "picks another, equally deterministic, swirl pattern"},
           {"center", "point", "0, 0, 0", "the bubble's centre, world space"},
           {"up", "vector", "0, 1, 0", "the direction against gravity"}}};
}

}  // namespace spectra
