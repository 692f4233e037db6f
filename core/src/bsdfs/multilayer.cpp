#include "spectra/bsdfs/multilayer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bsdfs/coated_base.h"
#include "bsdfs/fresnel_lanes.h"
#include "bsdfs/ior_parameter.h"
#include "optics/lanes.h"
#include "optics/multilayer_lanes.h"
#include "spectra/optics/transfer_matrix_stack.h"
#include "spectra/scene/scene_error.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

constexpr float kMaxThicknessNm = 20000.0f;  // the validated range of the optics
constexpr size_t kMaxLayers = 256;           // per stack after `repeat`; bounds the per-sample array

using fresnel_lanes::widen;

class MultilayerTerm final : public FresnelTerm {
 public:
  MultilayerTerm(std::shared_ptr<const IorSpectrum> ext, std::vector<StackLayer> layers)
      : ext_(std::move(ext)), layers_(std::move(layers)) {
    for (const StackLayer& l : layers_) layers_dispersive_ = layers_dispersive_ || l.ior->dispersive();
    if (!ext_->dispersive()) constant_ext_ = float(ext_->eta(550.0));
    // Both orders of the stack in the layout of multilayer_lanes, built once: the whole stack for
    // constant indices, k and the thickness (the per-wavelength index filled in per sample) for
    // dispersive layers.
    const size_t n = layers_.size();
    front_.resize(n);
    back_.resize(n);
    for (size_t j = 0; j < n; ++j) {
      const StackLayer& l = layers_[j];
      const double eta = l.ior->dispersive() ? 0.0 : double(float(l.ior->eta(550.0)));
      for (int i = 0; i < lanes::kLanes; ++i) {
        front_[j].n[i] = back_[n - 1 - j].n[i] = eta;
        front_[j].k[i] = back_[n - 1 - j].k[i] = l.k;
        front_[j].thickness_nm[i] = back_[n - 1 - j].thickness_nm[i] = l.thickness_nm;
      }
    }
    // A repeated stack (`repeat`) shares its index spectra: each is looked up once per sample.
    first_same_ior_.resize(n);
    for (size_t j = 0; j < n; ++j) {
      first_same_ior_[j] = j;
      for (size_t m = 0; m < j; ++m)
        if (layers_[m].ior == layers_[j].ior) {
          first_same_ior_[j] = m;
          break;
        }
    }
  }

  std::shared_ptr<const IorSpectrum> ambient_ior() const override { return ext_; }

  // All four hero wavelengths in one four-lane evaluation (multilayer_lanes, in double:
  // transfer_matrix_stack.h gives the precision and cost), dispersive or not.
  FresnelRT eval(float cos_theta_i, const SampledSpectrum& n_substrate, const SampledSpectrum& k_substrate,
                 const SampledWavelengths& w, const SurfaceInteraction&) const override {
    if (layers_dispersive_) return eval_dispersive(cos_theta_i, n_substrate, k_substrate, w);
    return eval_stack(cos_theta_i < 0 ? back_.data() : front_.data(), cos_theta_i, n_substrate, k_substrate, w);
  }

  std::string to_string() const override {
    std::ostringstream s;
    s << "multilayer(ext_ior=" << ext_->to_string() << ", layers=[";
    for (size_t j = 0; j < layers_.size(); ++j)
      s << (j ? ", " : "") << layers_[j].ior->to_string() << "+" << layers_[j].k << "i:" << layers_[j].thickness_nm
        << "nm";
    s << "])";
    return s.str();
  }

 private:
  // The per-wavelength indices filled into a copy of the stack (out of line: the copy is up to
  // 24 KiB, which the constant stack's frame need not hold).
  __attribute__((noinline)) FresnelRT eval_dispersive(float cos_theta_i, const SampledSpectrum& n_substrate,
                                                      const SampledSpectrum& k_substrate,
                                                      const SampledWavelengths& w) const {
    const bool from_substrate = cos_theta_i < 0;
    const size_t n = layers_.size();
    std::array<MultilayerLanesLayer, kMaxLayers> scratch;
    const std::vector<MultilayerLanesLayer>& prebuilt = from_substrate ? back_ : front_;
    std::copy(prebuilt.begin(), prebuilt.end(), scratch.begin());
    // Layer j of the exterior-first list sits at n − 1 − j in the reversed stack. The index is
    // rounded to float first, as a SampledSpectrum of indices holds it.
    const auto at = [&](size_t j) { return from_substrate ? n - 1 - j : j; };
    for (size_t j = 0; j < n; ++j) {
      if (!layers_[j].ior->dispersive()) continue;
      const size_t first = first_same_ior_[j];
      if (first != j) {
        std::copy_n(scratch[at(first)].n, lanes::kLanes, scratch[at(j)].n);
        continue;
      }
      for (int i = 0; i < lanes::kLanes; ++i) scratch[at(j)].n[i] = float(layers_[j].ior->eta(w.lambda_nm(i)));
    }
    return eval_stack(scratch.data(), cos_theta_i, n_substrate, k_substrate, w);
  }

  FresnelRT eval_stack(const MultilayerLanesLayer* stack, float cos_theta_i, const SampledSpectrum& n_substrate,
                       const SampledSpectrum& k_substrate, const SampledWavelengths& w) const {
    using lanes::broadcast;
    using lanes::D4;
    const bool from_substrate = cos_theta_i < 0;
    const D4 n_ext = ext_->dispersive() ? widen(sample_eta(*ext_, w)) : broadcast(constant_ext_);
    const D4 n_sub = widen(n_substrate);
    // Seen from inside a dielectric substrate the stack reverses: substrate | layers | exterior.
    const PolarizedRTLanes f = multilayer_lanes(
        broadcast(std::fabs(double(cos_theta_i))), from_substrate ? n_sub : n_ext, stack, layers_.size(),
        from_substrate ? n_ext : n_sub, from_substrate ? broadcast(0.0) : widen(k_substrate),
        fresnel_lanes::wavelengths_nm(w));
    return fresnel_lanes::unpolarised(f);
  }

  std::shared_ptr<const IorSpectrum> ext_;
  std::vector<StackLayer> layers_;
  std::vector<MultilayerLanesLayer> front_, back_;  // the stack in both orders (above)
  std::vector<size_t> first_same_ior_;  // the first layer with the same index spectrum
  bool layers_dispersive_ = false;
  float constant_ext_ = 1.0f;
};

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::shared_ptr<const FresnelTerm> make_multilayer_term(std::shared_ptr<const IorSpectrum> ext_ior,
                                                        std::vector<StackLayer> layers) {
  if (!ext_ior) throw std::invalid_argument("multilayer: ext_ior is required");
  if (layers.empty()) throw std::invalid_argument("multilayer: needs at least one layer");
  if (layers.size() > kMaxLayers)
    throw std::invalid_argument("multilayer: " + std::to_string(layers.size()) + " layers exceed the limit of " +
                                std::to_string(kMaxLayers));
  for (size_t j = 0; j < layers.size(); ++j) {
    const std::string which = "layer " + std::to_string(j + 1) + ": parameter ";
    if (!layers[j].ior) throw std::invalid_argument(which + "'ior' is required");
    if (!(layers[j].k >= 0) || !std::isfinite(layers[j].k))
      throw std::invalid_argument(which + "'k' must be finite and >= 0, got " + format_number(layers[j].k));
    if (!(layers[j].thickness_nm >= 0 && layers[j].thickness_nm <= kMaxThicknessNm))
      throw std::invalid_argument(which + "'thickness' must lie in [0, 20000] nm, got " +
                                  format_number(layers[j].thickness_nm));
  }
  return std::make_shared<MultilayerTerm>(std::move(ext_ior), std::move(layers));
}

std::unique_ptr<Bsdf> build_multilayer_bsdf(const SceneNode& node) {
  std::vector<StackLayer> layers;
  std::vector<std::shared_ptr<SceneNode>> bases;
  for (const auto& child : node.children_of("bsdf")) {
    if (child->type != "layer") {
      bases.push_back(child);
      continue;
    }
    const SceneNode& l = *child;
    if (!l.has("thickness")) l.fail("", "missing parameter 'thickness' (the layer thickness in nm)");
    if (!l.has("ior") && !l.child_named("ior")) l.fail("", "missing parameter 'ior' (the layer's index of refraction)");
    StackLayer s;
    s.ior = ior_parameter(l, "ior", 1.0);
    s.k = float(l.get_float("k", 0.0));
    s.thickness_nm = float(l.get_float("thickness"));
    if (!(s.k >= 0)) l.fail("k", "must be >= 0, got " + format_number(s.k));
    if (!(s.thickness_nm >= 0 && s.thickness_nm <= kMaxThicknessNm))
      l.fail("thickness", "must lie in [0, 20000] nm, got " + format_number(s.thickness_nm));
    l.check_all_used();
    layers.push_back(std::move(s));
  }
  if (layers.empty()) node.fail("", "needs at least one nested <bsdf type=\"layer\">");
  const int64_t repeat = node.get_int("repeat", 1);
  if (repeat < 1 || uint64_t(repeat) * layers.size() > kMaxLayers)
    node.fail("repeat", "must be >= 1 with at most " + std::to_string(kMaxLayers) + " layers in all, got " +
                            std::to_string(repeat) + " x " + std::to_string(layers.size()));
  std::vector<StackLayer> stack;
  for (int64_t r = 0; r < repeat; ++r) stack.insert(stack.end(), layers.begin(), layers.end());
  auto ext_ior = ior_parameter(node, "ext_ior", 1.0);
  std::shared_ptr<const FresnelTerm> term =
      node.with_parameter("", [&] { return make_multilayer_term(std::move(ext_ior), std::move(stack)); });
  return build_coated_base(node, bases, std::move(term), "multilayer");
}

Plugin<BsdfFactory> multilayer_plugin() {
  return {"multilayer",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> {
            return build_multilayer_bsdf(node);
          },
          "A stack of thin layers (transfer-matrix method) over a base, or free-standing; each layer a nested bsdf of type layer.",
          {{"ext_ior", "float, string", "1", "exterior index: " + ior_forms()},
           {"repeat", "integer", "1", "how many times the layer list is stacked, ≥ 1"},
           {"thin_walled", "boolean", "false", "free-standing stack with ext_ior on both sides (no base)"},
           {"(children)", "bsdf layer", "required", "the layers, outermost first; at most 256 after repeat"},
           {"(child)", "bsdf", "none", "the base: " + coated_base_plugins().supported()}}};
}

Plugin<BsdfFactory> layer_plugin() {
  return {"layer",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> {
            node.fail("", "a layer is only valid nested in a <bsdf type=\"multilayer\">");
          },
          "One layer of a multilayer stack; valid only nested in a multilayer.",
          {{"ior", "float, string", "required", "layer index, same forms as ext_ior (dispersive allowed)"},
           {"k", "float", "0", "extinction coefficient, ≥ 0"},
           {"thickness", "float", "required", "geometric thickness in nm, in [0, 20000]"}}};
}

}  // namespace spectra
