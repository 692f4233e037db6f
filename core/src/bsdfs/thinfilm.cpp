#include "spectra/bsdfs/thinfilm.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <typeinfo>

#include "bsdfs/coated_base.h"
#include "bsdfs/fresnel_lanes.h"
#include "bsdfs/ior_parameter.h"
#include "optics/airy_film_lanes.h"
#include "optics/lanes.h"
#include "spectra/scene/scene_error.h"
#include "spectra/textures/spectrum_property.h"
#include "spectra/textures/texture.h"
#include "spectra/optics/airy_film.h"
#include "spectra/scene/plugin_registry.h"

namespace spectra {

namespace {

// The validated range of the optics (airy_film.h); beyond ~20 µm a film is thicker than the
// coherence length of sunlight anyway and shows no colour.
constexpr float kMaxThicknessNm = 20000.0f;

using fresnel_lanes::widen;

class ThinFilmTerm final : public FresnelTerm {
 public:
  ThinFilmTerm(std::shared_ptr<const IorSpectrum> ext, std::shared_ptr<const IorSpectrum> film,
               std::shared_ptr<Spectrum> film_k, float thickness_nm, std::shared_ptr<const Texture> thickness)
      : ext_(std::move(ext)), film_(std::move(film)), film_k_(std::move(film_k)), thickness_nm_(thickness_nm),
        thickness_(std::move(thickness)) {
    ext_dispersive_ = ext_->dispersive();
    film_dispersive_ = film_->dispersive();
    if (!ext_dispersive_) constant_ext_ = float(ext_->eta(550.0));
    if (!film_dispersive_) constant_film_ = float(film_->eta(550.0));
    constant_ext_d_ = constant_ext_;
    constant_film_d_ = constant_film_;
    thickness_nm_d_ = thickness_nm_;
    // make_thin_film_term checked k ≥ 0 over 360-830 nm, so a maximum of 0 is k = 0 everywhere
    // (the common, lossless film): no spectrum lookup per sample.
    film_k_zero_ = film_k_->max_value() == 0.0f;
    constant_ = !ext_dispersive_ && !film_dispersive_ && film_k_zero_ && !thickness_;
  }

  std::shared_ptr<const IorSpectrum> ambient_ior() const override { return ext_; }

  // noinline: it is only ever called through the virtual table, and it keeps GCC from splitting
  // the fast path below into a second function behind one more call.
  __attribute__((noinline)) FresnelRT eval(float cos_theta_i, const SampledSpectrum& n_substrate,
                                           const SampledSpectrum& k_substrate, const SampledWavelengths& w,
                                           const SurfaceInteraction& si) const override {
    // The common film (constant indices, lossless, a plain thickness) makes no call but the
    // optics: the frame of this function then holds only the lane inputs.
    if (__builtin_expect(!constant_, 0)) return eval_general(cos_theta_i, n_substrate, k_substrate, w, si);
    using lanes::broadcast;
    return eval_lanes(cos_theta_i, n_substrate, k_substrate, w, broadcast(constant_ext_d_),
                      broadcast(constant_film_d_), broadcast(0.0), thickness_nm_d_);
  }

  // The films of the points that are thin films with this one's indices at this hit (whatever
  // their thicknesses, textured or not) share one optics setup (airy_film_lanes_thicknesses);
  // any other term makes its own call.
  void eval_for_each(const FresnelTerm* const* terms, int n, float cos_theta_i, const SampledSpectrum& n_substrate,
                     const SampledSpectrum& k_substrate, const SampledWavelengths& w, const SurfaceInteraction& si,
                     FresnelRT* out) const override {
    const LaneInputs shared = inputs(w, si);
    constexpr int kChunk = 32;
    double thickness_nm[kChunk];
    int index[kChunk];
    PolarizedRTLanes rt[kChunk];
    int m = 0;
    const auto flush = [&] {
      eval_lanes_thicknesses(cos_theta_i, n_substrate, k_substrate, w, shared, thickness_nm, m, rt);
      for (int j = 0; j < m; ++j) out[index[j]] = fresnel_lanes::unpolarised(rt[j]);
      m = 0;
    };
    for (int k = 0; k < n; ++k) {
      const FresnelTerm* term = terms[k];
      if (typeid(*term) == typeid(ThinFilmTerm)) {
        const LaneInputs in = static_cast<const ThinFilmTerm*>(term)->inputs(w, si);
        if (same_indices(in, shared)) {
          thickness_nm[m] = in.thickness_nm;
          index[m++] = k;
          if (m == kChunk) flush();
          continue;
        }
      }
      out[k] = term->eval(cos_theta_i, n_substrate, k_substrate, w, si);
    }
    if (m > 0) flush();
  }

  // Points that are all plain films (constant indices, lossless, no thickness texture) with this
  // one's indices differ only in their thicknesses: those are read once, here, and each vertex
  // makes only eval_for_each's batched optics call.
  std::unique_ptr<FresnelPoints> prepare_for_each(const FresnelTerm* const* terms, int n) const override {
    std::vector<double> thickness_nm;
    for (int k = 0; k < n; ++k) {
      if (typeid(*terms[k]) != typeid(ThinFilmTerm)) return FresnelTerm::prepare_for_each(terms, n);
      const auto& film = static_cast<const ThinFilmTerm&>(*terms[k]);
      if (!film.constant_ || !constant_ || film.constant_ext_d_ != constant_ext_d_ ||
          film.constant_film_d_ != constant_film_d_)
        return FresnelTerm::prepare_for_each(terms, n);
      thickness_nm.push_back(film.thickness_nm_d_);
    }
    return std::make_unique<Thicknesses>(*this, std::move(thickness_nm));
  }

  std::string to_string() const override {
    std::ostringstream s;
    s << "thin_film(thickness=";
    if (thickness_)
      s << thickness_->to_string();
    else
      s << thickness_nm_ << " nm";
    s << ", film_ior=" << film_->to_string()
      << ", film_k=" << film_k_->to_string() << ", ext_ior=" << ext_->to_string() << ")";
    return s.str();
  }

 private:
  __attribute__((noinline)) FresnelRT eval_general(float cos_theta_i, const SampledSpectrum& n_substrate,
                                                   const SampledSpectrum& k_substrate, const SampledWavelengths& w,
                                                   const SurfaceInteraction& si) const {
    const LaneInputs in = general_inputs(w, si);
    return eval_lanes(cos_theta_i, n_substrate, k_substrate, w, in.n_ext, in.n_film, in.k_film, in.thickness_nm);
  }

  // The film's own inputs to the optics at one hit: its indices at the path's wavelengths and its
  // thickness.
  struct LaneInputs {
    lanes::D4 n_ext, n_film, k_film;
    double thickness_nm;
  };

  LaneInputs inputs(const SampledWavelengths& w, const SurfaceInteraction& si) const {
    using lanes::broadcast;
    if (constant_) return {broadcast(constant_ext_d_), broadcast(constant_film_d_), broadcast(0.0), thickness_nm_d_};
    return general_inputs(w, si);
  }

  LaneInputs general_inputs(const SampledWavelengths& w, const SurfaceInteraction& si) const {
    using lanes::broadcast;
    // The texture's bounds were checked against [0, 20000] nm when the scene was built; the
    // clamp only keeps a NaN from a broken texture out of the optics.
    LaneInputs in;
    in.thickness_nm = thickness_ ? std::clamp(thickness_->eval_float(si), 0.0f, kMaxThicknessNm) : thickness_nm_;
    // A non-dispersive index is the same float at every wavelength, widened once at
    // construction; a dispersive one is rounded to float per wavelength first, as a
    // SampledSpectrum holds it, so that both give the optics the same inputs.
    in.n_ext = broadcast(constant_ext_d_), in.n_film = broadcast(constant_film_d_);
    if (ext_dispersive_) in.n_ext = widen(sample_eta(*ext_, w));
    if (film_dispersive_) in.n_film = widen(sample_eta(*film_, w));
    in.k_film = film_k_zero_ ? broadcast(0.0) : widen(film_k_->sample(w));
    return in;
  }

  // The same indices in every lane, bit for bit: then only the thickness tells two films apart.
  static bool same_indices(const LaneInputs& a, const LaneInputs& b) {
    return std::memcmp(&a.n_ext, &b.n_ext, sizeof a.n_ext) == 0 &&
           std::memcmp(&a.n_film, &b.n_film, sizeof a.n_film) == 0 &&
           std::memcmp(&a.k_film, &b.k_film, sizeof a.k_film) == 0;
  }

  // All four hero wavelengths in one four-lane evaluation (airy_film_lanes, in double: airy_film.h
  // gives the precision and cost), its inputs passed in registers (optics/airy_film_lanes.h).
  __attribute__((always_inline)) static FresnelRT eval_lanes(float cos_theta_i, const SampledSpectrum& n_substrate,
                              const SampledSpectrum& k_substrate, const SampledWavelengths& w, lanes::D4 n_ext,
                              lanes::D4 n_film, lanes::D4 k_film, double thickness_nm) {
    using lanes::broadcast;
    // Seen from inside a dielectric substrate the stack reverses: substrate | film | exterior.
    const lanes::D4 n_sub = widen(n_substrate);
    const bool from_substrate = cos_theta_i < 0;
    const PolarizedRTLanes f = airy_film_lanes(
        broadcast(std::fabs(double(cos_theta_i))), from_substrate ? n_sub : n_ext, n_film, k_film,
        broadcast(thickness_nm), from_substrate ? n_ext : n_sub,
        from_substrate ? broadcast(0.0) : widen(k_substrate), fresnel_lanes::wavelengths_nm(w));
    return fresnel_lanes::unpolarised(f);
  }

  // eval_lanes at several thicknesses (airy_film_lanes_thicknesses), into out[j].
  static void eval_lanes_thicknesses(float cos_theta_i, const SampledSpectrum& n_substrate,
                                     const SampledSpectrum& k_substrate, const SampledWavelengths& w,
                                     const LaneInputs& in, const double* thickness_nm, int count,
                                     PolarizedRTLanes* out) {
    using lanes::broadcast;
    const lanes::D4 n_sub = widen(n_substrate);
    const bool from_substrate = cos_theta_i < 0;
    airy_film_lanes_thicknesses(broadcast(std::fabs(double(cos_theta_i))), from_substrate ? n_sub : in.n_ext,
                                in.n_film, in.k_film, from_substrate ? in.n_ext : n_sub,
                                from_substrate ? broadcast(0.0) : widen(k_substrate), fresnel_lanes::wavelengths_nm(w),
                                thickness_nm, count, out);
  }

  // Plain films that differ only in thickness (prepare_for_each): eval_for_each's fast path with
  // the inputs and thicknesses read once.
  class Thicknesses final : public FresnelPoints {
   public:
    Thicknesses(const ThinFilmTerm& lead, std::vector<double> thickness_nm)
        : FresnelPoints(int(thickness_nm.size())),
          shared_{lanes::broadcast(lead.constant_ext_d_), lanes::broadcast(lead.constant_film_d_),
                  lanes::broadcast(0.0), lead.thickness_nm_d_},
          thickness_nm_(std::move(thickness_nm)) {}
    void eval(float cos_theta_i, const SampledSpectrum& n_substrate, const SampledSpectrum& k_substrate,
              const SampledWavelengths& w, const SurfaceInteraction&, FresnelRT* out) const override {
      constexpr int kChunk = 32;
      PolarizedRTLanes rt[kChunk];
      for (int start = 0; start < count(); start += kChunk) {
        const int m = std::min(kChunk, count() - start);
        eval_lanes_thicknesses(cos_theta_i, n_substrate, k_substrate, w, shared_, &thickness_nm_[size_t(start)], m, rt);
        for (int j = 0; j < m; ++j) out[start + j] = fresnel_lanes::unpolarised(rt[j]);
      }
    }

   private:
    LaneInputs shared_;
    std::vector<double> thickness_nm_;
  };

  std::shared_ptr<const IorSpectrum> ext_, film_;
  std::shared_ptr<Spectrum> film_k_;
  float thickness_nm_;
  std::shared_ptr<const Texture> thickness_;  // null: the constant thickness_nm_
  float constant_ext_ = 1.0f, constant_film_ = 1.0f;
  // The same, widened once: no per-sample conversion or virtual call.
  double constant_ext_d_ = 1.0, constant_film_d_ = 1.0, thickness_nm_d_ = 0.0;
  bool ext_dispersive_, film_dispersive_;
  bool film_k_zero_ = false;
  bool constant_ = false;  // constant indices, k = 0 and no thickness texture: eval's fast path
};

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_thickness(float thickness_nm) {
  if (!(thickness_nm >= 0.0f && thickness_nm <= kMaxThicknessNm))
    throw std::invalid_argument("parameter 'thickness': a film thickness must lie in [0, " +
                                format_number(kMaxThicknessNm) + "] nm, got " + format_number(thickness_nm));
}

void check_film_k(const Spectrum& k) {
  for (float l = kLambdaMinNm; l <= kLambdaMaxNm; l += 1.0f) {
    const float v = k.eval(l);
    if (!(v >= 0) || !std::isfinite(v))
      throw std::invalid_argument("parameter 'film_k': the extinction coefficient must be finite and >= 0 over "
                                  "360-830 nm, got " + format_number(v) + " at " + format_number(l) + " nm");
  }
}

}  // namespace

std::shared_ptr<const FresnelTerm> make_thin_film_term(std::shared_ptr<const IorSpectrum> ext_ior,
                                                       std::shared_ptr<const IorSpectrum> film_ior,
                                                       std::shared_ptr<Spectrum> film_k, float thickness_nm,
                                                       std::shared_ptr<const Texture> thickness_texture) {
  if (!ext_ior || !film_ior) throw std::invalid_argument("thinfilm: ext_ior and film_ior are required");
  if (!film_k) film_k = make_uniform_spectrum(0.0f);
  check_film_k(*film_k);
  if (thickness_texture) {
    if (!(thickness_texture->min_value() >= 0.0f && thickness_texture->max_value() <= kMaxThicknessNm))
      throw std::invalid_argument("parameter 'thickness': the texture " + thickness_texture->to_string() +
                                  " ranges over [" + format_number(thickness_texture->min_value()) + ", " +
                                  format_number(thickness_texture->max_value()) + "] nm, outside [0, " +
                                  format_number(kMaxThicknessNm) + "] nm");
  } else {
    check_thickness(thickness_nm);
  }
  return std::make_shared<ThinFilmTerm>(std::move(ext_ior), std::move(film_ior), std::move(film_k), thickness_nm,
                                        std::move(thickness_texture));
}

std::unique_ptr<Bsdf> build_thinfilm_bsdf(const SceneNode& node) {
  if (!node.has("thickness") && !node.child_named("thickness"))
    node.fail("", "missing parameter 'thickness' (the film thickness in nm, a float or a texture)");
  const Property* thickness_p = node.find("thickness");
  float thickness_nm = 0.0f;
  std::shared_ptr<const Texture> thickness_texture;
  if (thickness_p && (thickness_p->type == PropertyType::Float || thickness_p->type == PropertyType::Integer)) {
    // A plain number stays a number: no texture lookup per sample. NaN cannot get here (the
    // parser reads numbers strictly); the range is checked by make_thin_film_term.
    thickness_nm = float(node.get_float("thickness"));
  } else {
    thickness_texture = float_texture(node, "thickness", 0.0f, 0.0f, kMaxThicknessNm);
  }
  auto film_ior = ior_parameter(node, "film_ior", 1.33);
  auto ext_ior = ior_parameter(node, "ext_ior", 1.0);
  std::shared_ptr<Spectrum> film_k = unbounded_property(node, "film_k", 0.0f);
  node.with_parameter("film_k", [&] { check_film_k(*film_k); });
  std::shared_ptr<const FresnelTerm> term = node.with_parameter(
      "thickness", [&] { return make_thin_film_term(ext_ior, film_ior, film_k, thickness_nm, thickness_texture); });
  return build_coated_base(node, node.children_of("bsdf"), std::move(term), "thinfilm");
}

Plugin<BsdfFactory> thinfilm_plugin() {
  return {"thinfilm",
          [](const SceneNode& node, BuildContext&) -> std::shared_ptr<const Bsdf> {
            return build_thinfilm_bsdf(node);
          },
          "A thin film (exact Airy sum) over a dielectric or conductor base, or free-standing (a soap bubble).",
          {{"thickness", "float or texture", "required", "film thickness in nm, in [0, 20000]; a texture gives it per point"},
           {"film_ior", "float, string", "1.33", "film index: " + ior_forms()},
           {"film_k", "float or spectrum", "0", "film extinction coefficient k ≥ 0 (absorbing film)"},
           {"ext_ior", "float, string", "1", "exterior index, same forms as film_ior"},
           {"thin_walled", "boolean", "false", "free-standing film with ext_ior on both sides (no base)"},
           {"(child)", "bsdf", "none", "the base: " + coated_base_plugins().supported()}}};
}

}  // namespace spectra
