#include "spectra/optics/microfacet.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace spectra {

namespace {

// Mitsuba 3 clamps roughness to 1e-4: below it D(+z) = 1/(π α²) overflows the useful float range
// of the products it enters.
constexpr float kMinAlpha = 1e-4f;

float checked_alpha(float alpha, const char* name) {
  if (!std::isfinite(alpha) || !(alpha >= 0.0f)) {
    std::ostringstream s;
    s << "GGX: '" << name << "' must be finite and non-negative, got " << alpha;
    throw std::invalid_argument(s.str());
  }
  return std::max(alpha, kMinAlpha);
}

// α² tan²θ of direction v along its azimuth, (αu² v.x² + αv² v.y²) / v.z² (Heitz 2014 eq. 86).
float alpha2_tan2(Vec3 v, float au, float av) {
  const float x = au * v.x, y = av * v.y;
  return (x * x + y * y) / (v.z * v.z);
}

// Beckmann slopes in the α = 1 configuration, where their density is P22(x, y) = exp(−x² − y²) / π
// (Heitz & d'Eon 2014): both slope marginals seen from the normal are e^{−x²} / √π.
//
// Largest |slope| drawn. Giles's fit below holds for w ≤ 16 (|x| ≤ 3.9), which covers every u
// of float resolution 2⁻²⁴; the Newton bracket is wider so that it never binds for such u.
constexpr double kMaxGilesW = 16.0;
constexpr double kMaxUnitSlope = 6.0;
constexpr double kSqrtPiOver2 = 0.88622692545275801;

// The p-quantile of e^{−x²} / √π, erfinv(2p − 1), by the single-precision approximation of
// M. Giles 2012, "Approximating the erfinv function" (GPU Computing Gems Jade), whose
// argument w = −ln(1 − (2p − 1)²) is formed as −ln(4p(1 − p)) so that neither tail cancels.
double unit_slope_quantile(double p) {
  double w = std::min(-std::log(4.0 * p * (1.0 - p)), kMaxGilesW), r;
  if (w < 5.0) {
    w -= 2.5;
    r = 2.81022636e-08;
    for (double c : {3.43273939e-07, -3.5233877e-06, -4.39150654e-06, 0.00021858087, -0.00125372503,
                     -0.00417768164, 0.246640727, 1.50140941})
      r = r * w + c;
  } else {
    w = std::sqrt(w) - 3.0;
    r = -0.000200214257;
    for (double c : {0.000100950558, 0.00134934322, -0.00367342844, 0.00573950773, -0.0076224613, 0.00943887047,
                     1.00167406, 2.83297682})
      r = r * w + c;
  }
  return r * (2.0 * p - 1.0);
}

// The slope x of a visible normal seen from (sin θ, 0, cos θ) in the α = 1 configuration: with
// m ∝ (−x, −y, 1), D_wi in slope space is ∝ max(0, cos θ − x sin θ) P22(x, y) (the cos⁴ of D and the
// cos³ of the slope Jacobian cancel), so y keeps its Gaussian marginal and x has the density
// (cos θ − x sin θ) e^{−x²} on x < cot θ, whose integral from −∞ is
//   F(x) = cos θ (√π/2) erfc(−x) + sin θ e^{−x²} / 2.
// F(x) = u F(cot θ) is solved by Newton's method, falling back to bisection whenever a step
// leaves the bracket (F' vanishes at cot θ, so Newton alone overshoots for u near 1); this takes
// the place of the fitted inversion of Jakob 2014. Double, because F(cot θ) − F(x) is quadratic
// in cot θ − x there.
double unit_visible_slope_x(double cos_theta, double sin_theta, double u) {
  const auto F = [&](double x) { return cos_theta * kSqrtPiOver2 * std::erfc(-x) + 0.5 * sin_theta * std::exp(-x * x); };
  double lo = -kMaxUnitSlope;
  double hi = sin_theta > 0 ? std::min(kMaxUnitSlope, cos_theta / sin_theta) : kMaxUnitSlope;
  const double target = u * F(hi);
  // Start from the Gaussian truncated to x < cot θ, exact at normal incidence.
  double x = std::clamp(unit_slope_quantile(0.5 * u * std::erfc(-hi)), lo, hi);
  for (int i = 0; i < 100; ++i) {
    const double f = F(x) - target;
    if (f == 0) break;
    (f > 0 ? hi : lo) = x;
    double next = x - f / ((cos_theta - x * sin_theta) * std::exp(-x * x));
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::fabs(next - x) < 1e-9;
    x = next;
    if (converged) break;
  }
  return x;
}

}  // namespace

MicrofacetDistribution::MicrofacetDistribution(float alpha_u, float alpha_v, bool sample_visible,
                                               MicrofacetType type)
    : alpha_u_(checked_alpha(alpha_u, "alpha_u")), alpha_v_(checked_alpha(alpha_v, "alpha_v")),
      sample_visible_(sample_visible), type_(type) {}

float MicrofacetDistribution::D(Vec3 m) const {
  if (!(m.z > 0.0f)) return 0.0f;
  const float x = m.x / alpha_u_, y = m.y / alpha_v_, z2 = m.z * m.z;
  if (type_ == MicrofacetType::Beckmann)
    return std::exp(-(x * x + y * y) / z2) / (kPi * alpha_u_ * alpha_v_ * z2 * z2);
  const float t = x * x + y * y + z2;
  return 1.0f / (kPi * alpha_u_ * alpha_v_ * t * t);
}

float MicrofacetDistribution::lambda(Vec3 v) const {
  if (v.z == 0.0f) return std::numeric_limits<float>::infinity();
  const float a2 = alpha2_tan2(v, alpha_u_, alpha_v_);
  if (type_ == MicrofacetType::Beckmann) {
    if (!(a2 > 0.0f)) return 0.0f;
    const float a = 1.0f / std::sqrt(a2);
    // (erf(a) − 1)/2 written with erfc, which keeps its precision where both terms are tiny.
    return 0.5f * (std::exp(-a * a) / (a * 1.7724538509055160f) - std::erfc(a));
  }
  // (√(1 + a2) − 1) / 2 without the cancellation at small a2.
  return a2 / (2.0f * (1.0f + std::sqrt(1.0f + a2)));
}

float MicrofacetDistribution::G1(Vec3 v, Vec3 m) const {
  if (!(dot(v, m) * v.z > 0.0f)) return 0.0f;
  if (type_ == MicrofacetType::Beckmann) return 1.0f / (1.0f + lambda(v));
  // GGX: 1 / (1 + Λ) = 2 / (1 + √(1 + α² tan²θ)); infinite α² tan²θ (grazing) gives 0.
  return 2.0f / (1.0f + std::sqrt(1.0f + alpha2_tan2(v, alpha_u_, alpha_v_)));
}

float MicrofacetDistribution::visible_pdf(Vec3 wi, Vec3 m) const {
  if (!(wi.z > 0.0f) || !(m.z > 0.0f)) return 0.0f;
  const float wi_m = dot(wi, m);
  if (!(wi_m > 0.0f)) return 0.0f;
  return G1(wi, m) * wi_m * D(m) / wi.z;
}

Vec3 MicrofacetDistribution::sample_ggx_visible(Vec3 wi, Vec2 u) const {
  // Heitz 2018 §3: in the space stretched by (αu, αv, 1) the distribution is the α = 1 one, whose
  // visible normals from direction v are uniform over the disk seen from v (the projected
  // hemisphere, "Sampling the GGX Distribution of Visible Normals", Fig. 2-4).
  const Vec3 v = normalize(Vec3(alpha_u_ * wi.x, alpha_v_ * wi.y, wi.z));
  // A frame (t1, t2, v) with t1 horizontal; the normal direction is arbitrary when v = +z.
  const float len2 = v.x * v.x + v.y * v.y;
  const Vec3 t1 = len2 > 0.0f ? Vec3(-v.y, v.x, 0.0f) * (1.0f / std::sqrt(len2)) : Vec3(1.0f, 0.0f, 0.0f);
  const Vec3 t2 = cross(v, t1);
  // A uniform point on the unit disk (polar map). The projected hemisphere seen from v is half of
  // that disk plus half an ellipse of semi-axis cos θv = v.z: the lower half is squeezed towards
  // the upper one by the blend s (Heitz 2018 §4.2, Listing 1 steps 3-4).
  const float r = std::sqrt(u.x), phi = 2.0f * kPi * u.y;
  const float p1 = r * std::cos(phi);
  const float s = 0.5f * (1.0f + v.z);
  const float p2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - p1 * p1)) + s * r * std::sin(phi);
  // Lift the disk point onto the hemisphere around v, then undo the stretch (the normal
  // transforms with the inverse transpose, i.e. it is scaled by (αu, αv, 1)).
  const Vec3 n = t1 * p1 + t2 * p2 + v * std::sqrt(std::max(0.0f, 1.0f - p1 * p1 - p2 * p2));
  return normalize(Vec3(alpha_u_ * n.x, alpha_v_ * n.y, std::max(0.0f, n.z)));
}

Vec3 MicrofacetDistribution::sample_beckmann_visible(Vec3 wi, Vec2 u) const {
  // Heitz & d'Eon 2014: stretch wi to the α = 1 configuration, draw the slopes of a visible
  // normal there with wi's azimuth turned to 0, turn them back and unstretch them (slopes scale
  // by (αu, αv)). Double keeps sin θ accurate near normal incidence, where v.z rounds to 1.
  const double vx = double(alpha_u_) * wi.x, vy = double(alpha_v_) * wi.y, vz = wi.z;
  const double horizontal = std::sqrt(vx * vx + vy * vy), length = std::sqrt(horizontal * horizontal + vz * vz);
  const double cos_theta = vz / length, sin_theta = horizontal / length;
  const double cos_phi = horizontal > 0 ? vx / horizontal : 1.0, sin_phi = horizontal > 0 ? vy / horizontal : 0.0;
  const double x = unit_visible_slope_x(cos_theta, sin_theta, u.x), y = unit_slope_quantile(u.y);
  const double slope_x = alpha_u_ * (cos_phi * x - sin_phi * y), slope_y = alpha_v_ * (sin_phi * x + cos_phi * y);
  return normalize(Vec3(float(-slope_x), float(-slope_y), 1.0f));
}

Vec3 MicrofacetDistribution::sample(Vec3 wi, Vec2 u) const {
  // From wi = +z the visible normals are distributed as D(m) cos θm (G1(+z, m) = 1).
  const Vec3 from = sample_visible_ ? wi : Vec3(0.0f, 0.0f, 1.0f);
  if (type_ == MicrofacetType::Beckmann) return sample_beckmann_visible(from, u);
  return sample_ggx_visible(from, u);
}

float MicrofacetDistribution::pdf(Vec3 wi, Vec3 m) const {
  if (!samples_visible_normals()) return D(m) * std::max(0.0f, m.z);
  return visible_pdf(wi, m);
}

std::string MicrofacetDistribution::to_string() const {
  std::ostringstream s;
  s << (type_ == MicrofacetType::Beckmann ? "beckmann(" : "ggx(");
  if (is_isotropic())
    s << "alpha=" << alpha_u_;
  else
    s << "alpha_u=" << alpha_u_ << ", alpha_v=" << alpha_v_;
  if (!sample_visible_) s << ", sample_visible=false";
  s << ")";
  return s.str();
}

}  // namespace spectra
