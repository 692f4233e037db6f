#include "spectra/bsdfs/morpho.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "bsdfs/one_pass_bsdf.h"
#include "spectra/optics/transfer_matrix_stack.h"
#include "spectra/scene/scene_error.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/math/warp.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

constexpr float kSqrtPi = 1.77245385090551602730f;

// The lamellae of one ridge as a multilayer stack. Its unpolarised reflectance R and the
// transmittance T into the air under it are tabulated once over wavelength and incidence cosine
// from the double-precision transfer-matrix result (transfer_matrix_stack.h), then interpolated
// bilinearly: one exact evaluation is a transfer-matrix product per wavelength, and a BSDF evaluation needs three
// per hero wavelength. Both vary slowly on the grid: the reflection band of a stack of a few
// lamellae is tens of nm wide, and the phase n·d·cosθ of every layer is smooth in cosθ
// (the test suite bounds the interpolation error against direct evaluation).
class LamellaStack {
 public:
  static constexpr int kLambdaNodes = 236;  // 360..830 nm, 2 nm apart
  static constexpr int kCosNodes = 129;     // cosθ = 0..1, 1/128 apart

  explicit LamellaStack(const MorphoParameters& p) {
    std::vector<OpticalLayer<double>> layers;
    const std::complex<double> cuticle(p.cuticle_ior, p.cuticle_k);
    for (int i = 0; i < p.lamellae; ++i) {
      if (i > 0) layers.push_back({std::complex<double>(1.0, 0.0), double(p.air_thickness_nm)});
      layers.push_back({cuticle, double(p.cuticle_thickness_nm)});
    }
    R_.resize(size_t(kLambdaNodes) * kCosNodes);
    T_.resize(R_.size());
    for (int c = 0; c < kCosNodes; ++c) {
      for (int l = 0; l < kLambdaNodes; ++l) {
        const PolarizedRT<double> rt =
            multilayer(double(c) / (kCosNodes - 1), 1.0, layers.data(), layers.size(),
                       std::complex<double>(1.0, 0.0), lambda_of(l));
        const size_t k = size_t(c) * kLambdaNodes + l;
        R_[k] = float(std::clamp(rt.R(), 0.0, 1.0));
        T_[k] = float(std::clamp(rt.T(), 0.0, 1.0 - double(R_[k])));
      }
    }
  }

  static double lambda_of(int node) {
    return kLambdaMinNm + double(node) * (kLambdaMaxNm - kLambdaMinNm) / (kLambdaNodes - 1);
  }

  // R and T at incidence cosine cos_theta (from the air above) for every hero wavelength.
  void eval(float cos_theta, const SampledWavelengths& w, SampledSpectrum& R,
            SampledSpectrum& T) const {
    const float xc = std::clamp(cos_theta, 0.0f, 1.0f) * (kCosNodes - 1);
    const int c0 = std::min(int(xc), kCosNodes - 2);
    const float fc = xc - c0;
    for (int i = 0; i < kNumWavelengths; ++i) {
      const float xl = std::clamp((w.lambda_nm(i) - kLambdaMinNm) / (kLambdaMaxNm - kLambdaMinNm),
                                  0.0f, 1.0f) * (kLambdaNodes - 1);
      const int l0 = std::min(int(xl), kLambdaNodes - 2);
      const float fl = xl - l0;
      const size_t k = size_t(c0) * kLambdaNodes + l0;
      const auto lerp2 = [&](const std::vector<float>& t) {
        const float lo = t[k] + fl * (t[k + 1] - t[k]);
        const float hi = t[k + kLambdaNodes] + fl * (t[k + kLambdaNodes + 1] - t[k + kLambdaNodes]);
        return lo + fc * (hi - lo);
      };
      R[i] = lerp2(R_);
      T[i] = lerp2(T_);
    }
  }
  SampledSpectrum transmittance(float cos_theta, const SampledWavelengths& w) const {
    SampledSpectrum R, T;
    eval(cos_theta, w, R, T);
    return T;
  }

 private:
  std::vector<float> R_, T_;  // [cos node][λ node]
};

// The anisotropic Gaussian (Beckmann) spread of the lamella orientations, x along the ridges.
class LamellaSpread {
 public:
  LamellaSpread(float alpha_along, float alpha_across) : ax_(alpha_along), ay_(alpha_across) {}

  float D(Vec3 h) const {
    // Below 1e-4 (θh > 89.99°) the Gaussian is 0 in float anyway, and h_z⁴ would underflow to
    // give 0/0.
    if (!(h.z > 1e-4f)) return 0.0f;
    const float z2 = h.z * h.z;
    const float e = (h.x * h.x / (ax_ * ax_) + h.y * h.y / (ay_ * ay_)) / z2;
    return std::exp(-e) / (kPi * ax_ * ay_ * z2 * z2);
  }
  // Smith's Λ for the Beckmann slopes, with the roughness projected on the azimuth of w.
  float lambda(Vec3 w) const {
    const float z2 = w.z * w.z;
    const float s2 = std::max(0.0f, 1.0f - z2);
    if (s2 <= 0) return 0.0f;
    const float a2_proj = (w.x * w.x * ax_ * ax_ + w.y * w.y * ay_ * ay_) / s2;
    // a = cotθ / α(φ); tanθ = sinθ / cosθ.
    const float a = std::fabs(w.z) / std::sqrt(a2_proj * s2);
    if (a > 8.0f) return 0.0f;  // erf(8) = 1 and e^{-64} ≈ 0 in float
    return 0.5f * (std::erf(a) - 1.0f) + std::exp(-a * a) / (2.0f * a * kSqrtPi);
  }
  float G2(Vec3 wi, Vec3 wo) const { return 1.0f / (1.0f + lambda(wi) + lambda(wo)); }

  // h with density D(h)·cosθh: the slopes (−h_x/h_z, −h_y/h_z) are Gaussian with standard
  // deviations α/√2, drawn by Box–Muller.
  Vec3 sample(Vec2 u) const {
    const float r = std::sqrt(-std::log1p(-std::min(u.x, 0.99999994f)));
    const float phi = 2.0f * kPi * u.y;
    const float sx = ax_ * r * std::cos(phi), sy = ay_ * r * std::sin(phi);
    return normalize(Vec3(-sx, -sy, 1.0f));
  }

 private:
  float ax_, ay_;
};

Vec3 reflect(Vec3 w, Vec3 h) { return h * (2.0f * dot(w, h)) - w; }

class MorphoBsdf final : public OnePassBsdf {
 public:
  explicit MorphoBsdf(const MorphoParameters& p)
      : params_(p),
        stack_(p),
        spread_(p.alpha_along, p.alpha_across),
        pigment_(p.pigment_reflectance) {
    const float rho_max = pigment_->max_value();
    p_pigment_ = rho_max > 0 ? rho_max / (rho_max + 0.5f) : 0.0f;
  }

  unsigned flags() const override { return kBsdfGlossyReflection | kBsdfDiffuseReflection; }

  SampledSpectrum eval(const SurfaceInteraction&, Vec3 wi, Vec3 wo,
                       SampledWavelengths& w) const override {
    if (!(cos_theta(wi) > 0) || !(cos_theta(wo) > 0)) return {};
    return eval_with(wi, wo, w, stack_.transmittance(cos_theta(wi), w), pigment_->sample(w));
  }

  float pdf(const SurfaceInteraction&, Vec3 wi, Vec3 wo, const SampledWavelengths&) const override {
    if (!(cos_theta(wi) > 0) || !(cos_theta(wo) > 0)) return 0.0f;
    return pdf_of(wi, wo);
  }

  // T(cosθi) and the pigment are computed once for the light sample and the continuation.
  BsdfVertex eval_and_sample(const SurfaceInteraction&, Vec3 wi, const Vec3* wo_light, float u1,
                             Vec2 u2, SampledWavelengths& w) const override {
    BsdfVertex v;
    if (!(cos_theta(wi) > 0)) return v;
    const SampledSpectrum t_in = stack_.transmittance(cos_theta(wi), w);
    const SampledSpectrum rho = pigment_->sample(w);
    if (wo_light && cos_theta(*wo_light) > 0) {
      v.f_light = eval_with(wi, *wo_light, w, t_in, rho);
      if (!v.f_light.is_black()) v.pdf_light = pdf_of(wi, *wo_light);
    }
    Vec3 wo;
    unsigned lobe;
    if (u1 < p_pigment_) {
      wo = warp::square_to_cosine_hemisphere(u2);
      lobe = kBsdfDiffuseReflection;
    } else {
      const Vec3 h = spread_.sample(u2);
      // A lamella facing away from ωi cannot reflect it (and normalize(ωi + ωo) would not
      // recover h, so pdf() would not count the sample).
      if (!(dot(wi, h) > 0)) return v;
      wo = reflect(wi, h);
      lobe = kBsdfGlossyReflection;
    }
    if (!(cos_theta(wo) > 0)) return v;  // reflected below the surface: no sample
    const float pdf = pdf_of(wi, wo);
    if (!(pdf > 0) || !std::isfinite(pdf)) return v;
    BsdfSample s;
    s.wo = wo;
    s.pdf = pdf;
    s.lobe = lobe;
    s.weight = eval_with(wi, wo, w, t_in, rho) * (1.0f / pdf);
    if (!s.weight.is_finite()) return v;
    v.sample = s;
    return v;
  }

  std::string to_string() const override {
    std::ostringstream s;
    s << "morpho(cuticle_ior=" << params_.cuticle_ior << ", cuticle_k=" << params_.cuticle_k
      << ", cuticle_thickness_nm=" << params_.cuticle_thickness_nm
      << ", air_thickness_nm=" << params_.air_thickness_nm << ", lamellae=" << params_.lamellae
      << ", alpha_along=" << params_.alpha_along << ", alpha_across=" << params_.alpha_across
      << ", pigment_reflectance=" << pigment_->to_string() << ")";
    return s.str();
  }

 private:
  // f·cosθo of eq. (1) + (2) of the header for directions above the surface.
  SampledSpectrum eval_with(Vec3 wi, Vec3 wo, const SampledWavelengths& w,
                            const SampledSpectrum& t_in, const SampledSpectrum& rho) const {
    SampledSpectrum R, t_out;
    stack_.eval(cos_theta(wo), w, R, t_out);
    SampledSpectrum f = rho * t_in * t_out * (kInvPi * cos_theta(wo));
    const Vec3 hsum = wi + wo;
    const float len = norm(hsum);
    if (len > 0) {
      const Vec3 h = hsum / len;
      const float d = spread_.D(h);
      if (d > 0) {
        SampledSpectrum R_h, T_h;
        stack_.eval(dot(wi, h), w, R_h, T_h);
        // f·cosθo = R D G₂ / (4 cosθi).
        f += R_h * (d * spread_.G2(wi, wo) / (4.0f * cos_theta(wi)));
      }
    }
    return f;
  }

  float pdf_of(Vec3 wi, Vec3 wo) const {
    float p = p_pigment_ * warp::square_to_cosine_hemisphere_pdf(wo);
    const Vec3 hsum = wi + wo;
    const float len = norm(hsum);
    if (len > 0) {
      const Vec3 h = hsum / len;
      const float wo_h = dot(wo, h);
      if (wo_h > 0) p += (1.0f - p_pigment_) * spread_.D(h) * h.z / (4.0f * wo_h);
    }
    return p;
  }

  MorphoParameters params_;
  LamellaStack stack_;
  LamellaSpread spread_;
  std::shared_ptr<Spectrum> pigment_;
  float p_pigment_ = 0;
};

struct RangeCheck {
  const char* name;
  double value, lo, hi;
};

std::vector<RangeCheck> range_checks(const MorphoParameters& p) {
  return {{"cuticle_ior", p.cuticle_ior, 1e-3, 10.0},
          {"cuticle_k", p.cuticle_k, 0.0, 10.0},
          {"cuticle_thickness_nm", p.cuticle_thickness_nm, 0.0, 5000.0},
          {"air_thickness_nm", p.air_thickness_nm, 0.0, 5000.0},
          {"lamellae", double(p.lamellae), 1.0, 64.0},
          {"alpha_along", p.alpha_along, 1e-3, 2.0},
          {"alpha_across", p.alpha_across, 1e-3, 2.0}};
}

// Empty when the value is in range (NaN is not).
std::string range_problem(const RangeCheck& c) {
  if (c.value >= c.lo && c.value <= c.hi) return {};
  std::ostringstream msg;
  msg << "parameter '" << c.name << "' must be in [" << c.lo << ", " << c.hi << "], got " << c.value;
  return msg.str();
}

}  // namespace

std::unique_ptr<Bsdf> make_morpho_bsdf(const MorphoParameters& parameters) {
  MorphoParameters p = parameters;
  for (const RangeCheck& c : range_checks(p))
    if (const std::string problem = range_problem(c); !problem.empty())
      throw std::invalid_argument(problem);
  if (!p.pigment_reflectance) p.pigment_reflectance = make_uniform_spectrum(0.05f);
  const float rho_max = p.pigment_reflectance->max_value();
  if (!(rho_max >= 0 && rho_max <= 1))
    throw std::invalid_argument("parameter 'pigment_reflectance' must stay in [0, 1]");
  return std::make_unique<MorphoBsdf>(p);
}

std::unique_ptr<Bsdf> build_morpho_bsdf(const SceneNode& node) {
  MorphoParameters p;
  p.cuticle_ior = float(node.get_float("cuticle_ior", p.cuticle_ior));
  p.cuticle_k = float(node.get_float("cuticle_k", p.cuticle_k));
  p.cuticle_thickness_nm = float(node.get_float("cuticle_thickness_nm", p.cuticle_thickness_nm));
  p.air_thickness_nm = float(node.get_float("air_thickness_nm", p.air_thickness_nm));
  const int64_t lamellae = node.get_int("lamellae", p.lamellae);
  p.lamellae = int(std::clamp<int64_t>(lamellae, -1, 1 << 20));
  p.alpha_along = float(node.get_float("alpha_along", p.alpha_along));
  p.alpha_across = float(node.get_float("alpha_across", p.alpha_across));
  // SceneError itself when the reflectance leaves [0, 1].
  p.pigment_reflectance = reflectance_property(node, "pigment_reflectance", 0.05f);
  for (RangeCheck c : range_checks(p)) {
    if (std::string(c.name) == "lamellae") c.value = double(lamellae);
    if (const std::string problem = range_problem(c); !problem.empty()) {
      // At the parameter's own line (it was given, since every default is in range).
      const Property* prop = node.find(c.name);
      throw SceneError(prop ? prop->loc : node.loc, node.describe() + ": " + problem);
    }
  }
  return make_morpho_bsdf(p);
}

Plugin<BsdfFactory> morpho_plugin() {
  return {"morpho",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> {
            return build_morpho_bsdf(node);
          },
          "The structural blue of Morpho butterfly wing scales: a lamellar multilayer on tilted ridges over a melanin base.",
          {{"cuticle_ior", "float", "1.56", "real index n of the lamellae (chitin cuticle), > 0"},
           {"cuticle_k", "float", "0.06", "extinction coefficient k of the cuticle, ≥ 0"},
           {"cuticle_thickness_nm", "float", "80", "thickness of one lamella, nm, in [0, 5000]"},
           {"air_thickness_nm", "float", "120", "air gap between lamellae, nm, in [0, 5000]"},
           {"lamellae", "integer", "6", "cuticle lamellae per ridge, in [1, 64]"},
           {"alpha_along", "float", "0.065", "slope spread along the ridges (uv tangent u), in [0.001, 2]"},
           {"alpha_across", "float", "0.47", "slope spread across the ridges, in [0.001, 2]"},
           {"pigment_reflectance", "spectrum, rgb, float", "0.05", "albedo of the melanin base under the scales, in [0, 1]"}}};
}

}  // namespace spectra
