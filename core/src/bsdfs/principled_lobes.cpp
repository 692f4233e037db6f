#include "bsdfs/principled_lobes.h"

#include <algorithm>
#include <cmath>

namespace spectra::principled {

namespace {
constexpr float kPiF = 3.14159265358979323846f;
}

float schlick_weight(float cos_theta) {
  const float m = std::clamp(1.0f - cos_theta, 0.0f, 1.0f);
  const float m2 = m * m;
  return m2 * m2 * m;
}

float schlick_fresnel_weight(float cos_theta_i, float eta) {
  const float eta_it = cos_theta_i >= 0 ? eta : 1.0f / eta;  // n(far side) / n(wi side)
  if (eta_it > 1.0f) return schlick_weight(std::fabs(cos_theta_i));
  // Into the rarer medium Schlick's form holds in the refracted angle.
  const float sin2_t = (1.0f - cos_theta_i * cos_theta_i) / (eta_it * eta_it);
  return schlick_weight(std::sqrt(std::max(0.0f, 1.0f - sin2_t)));
}

float schlick_r0(float eta) {
  const float r = (eta - 1.0f) / (eta + 1.0f);
  return r * r;
}

SampledSpectrum tint_colour(const SampledSpectrum& base_color, float luminance) {
  return luminance > 0 ? base_color * (1.0f / luminance) : SampledSpectrum(1.0f);
}

SampledSpectrum sheen_colour(float sheen_tint, const SampledSpectrum& c_tint) {
  return SampledSpectrum(1.0f - sheen_tint) + c_tint * sheen_tint;
}

std::pair<float, float> ggx_alphas(float roughness, float anisotropic) {
  const float a = roughness * roughness;
  const float aspect = std::sqrt(std::max(0.0f, 1.0f - 0.9f * anisotropic));
  return {std::max(0.001f, a / aspect), std::max(0.001f, a * aspect)};
}

Gtr1::Gtr1(float alpha) {
  const float alpha2 = alpha * alpha;
  alpha2_minus_1_ = alpha2 - 1.0f;
  log_alpha2_ = std::log(alpha2);
  norm_ = alpha2_minus_1_ / (kPiF * log_alpha2_);
}

float Gtr1::D(Vec3 m) const {
  const float c = m.z;
  const float d = norm_ / (1.0f + alpha2_minus_1_ * c * c);
  return d * c > 1e-20f ? d : 0.0f;
}

float Gtr1::pdf(Vec3 m) const { return m.z < 0 ? 0.0f : m.z * D(m); }

Vec3 Gtr1::sample(Vec2 u) const {
  const float phi = 2.0f * kPiF * u.x;
  // cos²θ = (1 − α^(2(1 − u))) / (1 − α²), the inverse of the CDF of D cos θ in cos²θ.
  const float cos2 = (std::exp(log_alpha2_ * (1.0f - u.y)) - 1.0f) / alpha2_minus_1_;
  const float cos_t = std::sqrt(std::clamp(cos2, 0.0f, 1.0f));
  const float sin_t = std::sqrt(std::clamp(1.0f - cos2, 0.0f, 1.0f));
  return {std::cos(phi) * sin_t, std::sin(phi) * sin_t, cos_t};
}

namespace {
float smith_ggx1(Vec3 v, Vec3 m, float alpha) {
  if ((dot(v, m) * v.z) <= 0) return 0.0f;
  if (v.z == 1.0f) return 1.0f;
  const float c2 = v.z * v.z;
  const float tan2 = (1.0f - c2) / c2;
  return 2.0f / (1.0f + std::sqrt(1.0f + alpha * alpha * tan2));
}
}  // namespace

float clearcoat_G(Vec3 wi, Vec3 wo, Vec3 m) { return smith_ggx1(wi, m, 0.25f) * smith_ggx1(wo, m, 0.25f); }

namespace {
Vec3 towards(Vec3 m, float cos_theta_i) { return std::signbit(cos_theta_i) ? -m : m; }
}  // namespace

bool microfacet_reflects(Vec3 m, Vec3 wi, Vec3 wo) {
  const Vec3 n = towards(m, wi.z);
  return dot(wi, n) > 0 && dot(wo, n) > 0;
}

bool microfacet_refracts(Vec3 m, Vec3 wi, Vec3 wo) {
  const Vec3 n = towards(m, wi.z);
  return dot(wi, n) > 0 && dot(wo, n) < 0;
}

float disney_diffuse(float cos_i, float cos_o, float cos_d, float roughness, float flatness) {
  const float f_o = schlick_weight(cos_o), f_i = schlick_weight(cos_i);
  const float lambert = (1.0f - 0.5f * f_i) * (1.0f - 0.5f * f_o);
  const float r_r = 2.0f * roughness * cos_d * cos_d;
  const float retro = r_r * (f_o + f_i + f_o * f_i * (r_r - 1.0f));
  if (!(flatness > 0)) return lambert + retro;
  // Hanrahan–Krueger-like flattening (Burley 2012 §5.3), F_ss90 = R_R / 2.
  const float f_ss90 = 0.5f * r_r;
  const float f_ss = (1.0f + (f_ss90 - 1.0f) * f_o) * (1.0f + (f_ss90 - 1.0f) * f_i);
  const float subsurface = 1.25f * (f_ss * (1.0f / (cos_o + cos_i) - 0.5f) + 0.5f);
  return lambert + retro + flatness * (subsurface - (lambert + retro));
}

}  // namespace spectra::principled
