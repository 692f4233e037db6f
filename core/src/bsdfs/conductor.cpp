#include "spectra/bsdfs/conductor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <typeinfo>

#include "bsdfs/conductor_parameter.h"
#include "bsdfs/fresnel_for_each.h"
#include "spectra/color/embedded_data.h"
#include "spectra/optics/fresnel.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

// A measured optical constant: linear between samples, held at the end values outside the table
// (make_tabulated_spectrum is 0 outside, which would turn a metal into n = k = 0 past 826.6 nm).
class ClampedTableSpectrum final : public Spectrum {
 public:
  ClampedTableSpectrum(std::string label, std::vector<float> lambda_nm, std::vector<float> values)
      : label_(std::move(label)), lambda_(std::move(lambda_nm)), values_(std::move(values)) {
    max_ = *std::max_element(values_.begin(), values_.end());
  }
  SampledSpectrum sample(const SampledWavelengths& w) const override {
    SampledSpectrum s;
    for (int i = 0; i < kNumWavelengths; ++i) s[i] = eval(w.lambda_nm(i));
    return s;
  }
  float eval(float l) const override {
    if (!(l > lambda_.front())) return values_.front();
    if (!(l < lambda_.back())) return values_.back();
    const size_t j = size_t(std::upper_bound(lambda_.begin(), lambda_.end(), l) - lambda_.begin());
    const float t = (l - lambda_[j - 1]) / (lambda_[j] - lambda_[j - 1]);
    return values_[j - 1] + t * (values_[j] - values_[j - 1]);
  }
  float max_value() const override { return max_; }
  std::string to_string() const override { return label_; }

 private:
  std::string label_;
  std::vector<float> lambda_, values_;
  float max_ = 0;
};

const char* const kMaterials[] = {"Ag", "Al", "Au", "Cu"};

std::string join_names() {
  std::string s;
  for (const char* m : kMaterials) s += std::string(s.empty() ? "" : ", ") + m;
  return s + ", none";
}

class ConductorBsdf final : public Bsdf {
 public:
  ConductorBsdf(std::shared_ptr<Spectrum> eta, std::shared_ptr<Spectrum> k, std::shared_ptr<Spectrum> r,
                std::shared_ptr<const FresnelTerm> coating)
      : eta_(std::move(eta)), k_(std::move(k)), reflectance_(std::move(r)), coating_(std::move(coating)) {}
  unsigned flags() const override { return kBsdfDeltaReflection; }

  // A delta lobe has no density with respect to solid angle.
  SampledSpectrum eval(const SurfaceInteraction&, Vec3, Vec3, SampledWavelengths&) const override { return {}; }
  float pdf(const SurfaceInteraction&, Vec3, Vec3, const SampledWavelengths&) const override { return 0.0f; }

  std::optional<BsdfSample> sample(const SurfaceInteraction& si, Vec3 wi, float, Vec2,
                                   SampledWavelengths& w) const override {
    const float cos_i = cos_theta(wi);
    if (!(cos_i > 0)) return std::nullopt;  // one-sided, as Mitsuba 3
    if (coating_) {
      const FresnelQuery q = coating_query(cos_i, w);
      return coated_sample(wi, coating_->eval(q.cos_theta_i, q.n_substrate, q.k_substrate, w, si), w);
    }
    BsdfSample s = mirror_sample(wi, w);
    if (eta_) {
      const SampledSpectrum n = eta_->sample(w), k = k_->sample(w);
      for (int i = 0; i < kNumWavelengths; ++i)
        s.weight[i] *= fresnel_conductor(std::min(cos_i, 1.0f), n[i], k[i]).R;
    }
    return s;
  }

  // The coated conductors among `points` evaluate their terms together (for_each_fresnel).
  void sample_for_each(const Bsdf* const* points, int n, const SurfaceInteraction& si, Vec3 wi, float u1, Vec2 u2,
                       const SampledWavelengths& w, std::optional<BsdfSample>* out,
                       SampledWavelengths* out_w) const override {
    const auto coated = [&](int k) -> const ConductorBsdf* {
      if (typeid(*points[k]) != typeid(ConductorBsdf)) return nullptr;
      const auto* b = static_cast<const ConductorBsdf*>(points[k]);
      return b->coating_ ? b : nullptr;
    };
    const float cos_i = cos_theta(wi);
    for_each_fresnel(
        n, si,
        [&](int k, FresnelQuery& q) {
          const ConductorBsdf* b = coated(k);
          if (!b || !(cos_i > 0)) return false;
          q = b->coating_query(cos_i, w);
          return true;
        },
        [&](int k, const FresnelRT* f) {
          out_w[k] = w;
          const ConductorBsdf* b = coated(k);
          if (!b) out[k] = points[k]->sample(si, wi, u1, u2, out_w[k]);
          else out[k] = f ? std::optional<BsdfSample>(b->coated_sample(wi, *f, w)) : std::nullopt;
        });
  }

  std::string to_string() const override {
    std::string s = "conductor(";
    s += eta_ ? "eta=" + eta_->to_string() + ", k=" + k_->to_string() : std::string("mirror");
    return s + ", specular_reflectance=" + reflectance_->to_string() +
           (coating_ ? ", coating=" + coating_->to_string() : std::string()) + ")";
  }

 private:
  BsdfSample mirror_sample(Vec3 wi, const SampledWavelengths& w) const {
    BsdfSample s;
    s.wo = Vec3{-wi.x, -wi.y, wi.z};
    s.pdf = 1.0f;
    s.lobe = kBsdfDeltaReflection;
    s.weight = reflectance_->sample(w);
    return s;
  }

  // The coating's call at cos_i > 0 on this metal. The ideal mirror is the substrate n = 0, k = 1
  // (R = 1 bare, as Mitsuba defines it).
  FresnelQuery coating_query(float cos_i, const SampledWavelengths& w) const {
    FresnelQuery q;
    q.term = coating_.get();
    q.cos_theta_i = std::min(cos_i, 1.0f);
    q.n_substrate = eta_ ? eta_->sample(w) : SampledSpectrum(0.0f);
    q.k_substrate = eta_ ? k_->sample(w) : SampledSpectrum(1.0f);
    q.w = w;
    return q;
  }

  BsdfSample coated_sample(Vec3 wi, const FresnelRT& f, const SampledWavelengths& w) const {
    BsdfSample s = mirror_sample(wi, w);
    s.weight *= f.R;
    return s;
  }

  std::shared_ptr<Spectrum> eta_, k_;  // both null for the ideal mirror
  std::shared_ptr<Spectrum> reflectance_;
  std::shared_ptr<const FresnelTerm> coating_;  // null: the bare interface
};

}  // namespace

ConductorIndex named_conductor_index(const std::string& material) {
  if (std::find_if(std::begin(kMaterials), std::end(kMaterials), [&](const char* m) { return material == m; }) ==
      std::end(kMaterials))
    throw std::invalid_argument("parameter 'material': unknown conductor '" + material + "' (valid: " + join_names() +
                                ")");
  const CsvTable t = embedded_table("conductors/" + material + ".csv");
  const std::vector<double> l = t.column("lambda_nm"), n = t.column("n"), k = t.column("k");
  if (l.size() < 2) throw std::runtime_error("conductors/" + material + ".csv: fewer than 2 rows");
  for (size_t i = 1; i < l.size(); ++i)
    if (!(l[i] > l[i - 1])) throw std::runtime_error("conductors/" + material + ".csv: wavelengths not increasing");
  const std::vector<float> lf(l.begin(), l.end()), nf(n.begin(), n.end()), kf(k.begin(), k.end());
  return {std::make_shared<ClampedTableSpectrum>(material + ".n", lf, nf),
          std::make_shared<ClampedTableSpectrum>(material + ".k", lf, kf)};
}

std::unique_ptr<Bsdf> make_conductor_bsdf(std::shared_ptr<Spectrum> eta, std::shared_ptr<Spectrum> k,
                                          std::shared_ptr<Spectrum> specular_reflectance,
                                          std::shared_ptr<const FresnelTerm> coating) {
  if (!specular_reflectance) specular_reflectance = make_uniform_spectrum(1.0f);
  check_conductor_index({eta, k}, "conductor");
  return std::make_unique<ConductorBsdf>(std::move(eta), std::move(k), std::move(specular_reflectance),
                                         std::move(coating));
}

std::unique_ptr<Bsdf> build_conductor_bsdf(const SceneNode& node, std::shared_ptr<const FresnelTerm> coating) {
  ConductorIndex index = conductor_index_parameter(node);
  return make_conductor_bsdf(std::move(index.eta), std::move(index.k),
                             reflectance_property(node, "specular_reflectance", 1.0f), std::move(coating));
}

Plugin<BsdfFactory> conductor_plugin() {
  return {"conductor",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> {
            return build_conductor_bsdf(node);
          },
          "A smooth metal: the exact complex Fresnel reflectance of n + ik.",
          conductor_index_docs()};
}

}  // namespace spectra
