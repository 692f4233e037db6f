#include "bsdfs/coated_base.h"

#include <algorithm>
#include <cmath>
#include <typeinfo>

#include "bsdfs/fresnel_for_each.h"
#include "bsdfs/ior_parameter.h"
#include "spectra/scene/plugin_registry.h"
#include "spectra/scene/scene_error.h"

namespace spectra {

namespace {

class ThinWalledBsdf final : public Bsdf {
 public:
  ThinWalledBsdf(std::shared_ptr<const FresnelTerm> term, std::string label)
      : term_(std::move(term)), ambient_(term_->ambient_ior()), label_(std::move(label)) {
    // Any wavelength will do for a constant index; 550 nm is inside every validated range.
    if (!ambient_->dispersive()) constant_ambient_ = float(ambient_->eta(550.0));
  }
  unsigned flags() const override { return kBsdfDeltaReflection | kBsdfDeltaTransmission; }
  bool split_delta_lobes() const override { return true; }

  // Delta lobes have no density with respect to solid angle.
  SampledSpectrum eval(const SurfaceInteraction&, Vec3, Vec3, SampledWavelengths&) const override { return {}; }
  float pdf(const SurfaceInteraction&, Vec3, Vec3, const SampledWavelengths&) const override { return 0.0f; }

  std::optional<BsdfSample> sample(const SurfaceInteraction& si, Vec3 wi, float u1, Vec2,
                                   SampledWavelengths& w) const override {
    const auto f = film_at(si, wi, w);
    if (!f) return std::nullopt;
    return lobe(wi, *f, u1);
  }

  // One evaluation of the film for both lobes.
  DeltaLobes sample_delta_lobes(const SurfaceInteraction& si, Vec3 wi, Vec2, const SampledWavelengths& w) const override {
    DeltaLobes d;
    d.reflection_w = d.transmission_w = w;
    const auto f = film_at(si, wi, d.reflection_w);
    d.transmission_w = d.reflection_w;
    if (!f) return d;
    d.reflection = lobe(wi, *f, DeltaLobes::kReflectionU);
    d.transmission = lobe(wi, *f, DeltaLobes::kTransmissionU);
    return d;
  }

  // The points that are thin-walled films evaluate their terms together (for_each_fresnel).
  void sample_for_each(const Bsdf* const* points, int n, const SurfaceInteraction& si, Vec3 wi, float u1, Vec2 u2,
                       const SampledWavelengths& w, std::optional<BsdfSample>* out,
                       SampledWavelengths* out_w) const override {
    films_for_each(points, n, si, wi, w, [&](int k, const Film* film) {
      out_w[k] = w;
      out[k] = film ? lobe(wi, *film, u1) : std::nullopt;
    }, [&](int k) {
      out_w[k] = w;
      out[k] = points[k]->sample(si, wi, u1, u2, out_w[k]);
    });
  }

  void sample_delta_lobes_for_each(const Bsdf* const* points, int n, const SurfaceInteraction& si, Vec3 wi, Vec2 u2,
                                   const SampledWavelengths& w, DeltaLobes* out) const override {
    films_for_each(points, n, si, wi, w, [&](int k, const Film* film) {
      DeltaLobes& d = out[k];
      d.reflection_w = d.transmission_w = w;
      d.reflection = film ? lobe(wi, *film, DeltaLobes::kReflectionU) : std::nullopt;
      d.transmission = film ? lobe(wi, *film, DeltaLobes::kTransmissionU) : std::nullopt;
    }, [&](int k) { out[k] = points[k]->sample_delta_lobes(si, wi, u2, w); });
  }

  // Points that are all thin-walled films in one non-dispersive ambient: their terms are
  // gathered once (FresnelTerm::prepare_for_each), and each vertex makes one batched call.
  std::unique_ptr<BsdfPoints> prepare_for_each(const Bsdf* const* points, int n) const override {
    if (!same_constant_ambient(points, n)) return Bsdf::prepare_for_each(points, n);
    std::vector<const FresnelTerm*> terms(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) terms[size_t(k)] = static_cast<const ThinWalledBsdf*>(points[k])->term_.get();
    const auto& lead = static_cast<const ThinWalledBsdf&>(*points[0]);
    return std::make_unique<Films>(points, lead.constant_ambient_, lead.term_->prepare_for_each(terms.data(), n));
  }

  std::string to_string() const override { return label_ + "(thin_walled, " + term_->to_string() + ")"; }

 private:
  struct Film {
    FresnelRT f;
    float p_reflect;
  };

  // Signed: from behind, the term sees its stack in reverse order (ambient on both sides).
  static float signed_cos(Vec3 wi) { return std::clamp(cos_theta(wi), -1.0f, 1.0f); }

  SampledSpectrum ambient_eta(const SampledWavelengths& w) const {
    return ambient_->dispersive() ? sample_eta(*ambient_, w) : SampledSpectrum(constant_ambient_);
  }

  // The film's R and T at `wi`, and the probability of sampling reflection; none where wi is not
  // a direction.
  std::optional<Film> film_at(const SurfaceInteraction& si, Vec3 wi, SampledWavelengths& w) const {
    const float cos_i = signed_cos(wi);
    if (!std::isfinite(cos_i)) return std::nullopt;
    return film_of(term_->eval(cos_i, ambient_eta(w), SampledSpectrum(0.0f), w, si), w);
  }

  static std::optional<Film> film_of(const FresnelRT& f, const SampledWavelengths& w) {
    Film film{f, reflect_probability(f, w)};
    if (film.p_reflect < 0) return std::nullopt;
    return film;
  }

  // True when every point is a thin-walled film in the same non-dispersive ambient.
  static bool same_constant_ambient(const Bsdf* const* points, int n) {
    for (int k = 0; k < n; ++k) {
      if (typeid(*points[k]) != typeid(ThinWalledBsdf)) return false;
      const auto& b = static_cast<const ThinWalledBsdf&>(*points[k]);
      const auto& lead = static_cast<const ThinWalledBsdf&>(*points[0]);
      if (b.ambient_->dispersive() || b.constant_ambient_ != lead.constant_ambient_) return false;
    }
    return true;
  }

  // film_at of every point that is a thin-walled film, all terms at once: visit(k, film) with
  // null where there is none; other(k) for the points of another class.
  template <class Visit, class Other>
  static void films_for_each(const Bsdf* const* points, int n, const SurfaceInteraction& si, Vec3 wi,
                             const SampledWavelengths& w, Visit&& visit, Other&& other) {
    const float cos_i = signed_cos(wi);
    if (std::isfinite(cos_i) && same_constant_ambient(points, n)) {
      // The sweep's usual case: all the terms go to the first one's eval_for_each as they are.
      const ThinWalledBsdf& lead = static_cast<const ThinWalledBsdf&>(*points[0]);
      const SampledSpectrum n_ambient(lead.constant_ambient_);
      constexpr int kChunk = 32;
      const FresnelTerm* terms[kChunk];
      FresnelRT rt[kChunk];
      for (int start = 0; start < n; start += kChunk) {
        const int m = std::min(kChunk, n - start);
        for (int j = 0; j < m; ++j) terms[j] = static_cast<const ThinWalledBsdf*>(points[start + j])->term_.get();
        lead.term_->eval_for_each(terms, m, cos_i, n_ambient, SampledSpectrum(0.0f), w, si, rt);
        for (int j = 0; j < m; ++j) {
          const std::optional<Film> film = film_of(rt[j], w);
          visit(start + j, film ? &*film : nullptr);
        }
      }
      return;
    }
    const auto film_point = [&](int k) { return typeid(*points[k]) == typeid(ThinWalledBsdf); };
    for_each_fresnel(
        n, si,
        [&](int k, FresnelQuery& q) {
          if (!std::isfinite(cos_i) || !film_point(k)) return false;
          const auto& b = static_cast<const ThinWalledBsdf&>(*points[k]);
          q.term = b.term_.get();
          q.cos_theta_i = cos_i;
          q.n_substrate = b.ambient_eta(w);
          q.k_substrate = SampledSpectrum(0.0f);
          q.w = w;
          return true;
        },
        [&](int k, const FresnelRT* f) {
          if (!film_point(k)) return other(k);
          const std::optional<Film> film = f ? film_of(*f, w) : std::nullopt;
          visit(k, film ? &*film : nullptr);
        });
  }

  // The lobe that u1 picks.
  static std::optional<BsdfSample> lobe(Vec3 wi, const Film& film, float u1) {
    BsdfSample s;
    s.eta = 1.0f;
    if (u1 < film.p_reflect) {
      s.wo = Vec3{-wi.x, -wi.y, wi.z};
      s.pdf = film.p_reflect;
      s.lobe = kBsdfDeltaReflection;
      s.weight = film.f.R * (1.0f / film.p_reflect);
    } else {
      s.wo = -wi;
      s.pdf = 1.0f - film.p_reflect;
      s.lobe = kBsdfDeltaTransmission;
      if (!(s.pdf > 0)) return std::nullopt;
      s.weight = film.f.T * (1.0f / s.pdf);
    }
    return s;
  }

  // Thin-walled films in one constant ambient (prepare_for_each): films_for_each's fast path.
  class Films final : public BsdfPoints {
   public:
    Films(const Bsdf* const* points, float ambient, std::unique_ptr<FresnelPoints> terms)
        : points_(points), ambient_(ambient), terms_(std::move(terms)) {}
    void sample(const SurfaceInteraction& si, Vec3 wi, float u1, Vec2, const SampledWavelengths& w,
                std::optional<BsdfSample>* out, SampledWavelengths* out_w) const override {
      visit(si, wi, w, [&](int k, const Film* film) {
        out_w[k] = w;
        out[k] = film ? lobe(wi, *film, u1) : std::nullopt;
      });
    }
    void sample_delta_lobes(const SurfaceInteraction& si, Vec3 wi, Vec2, const SampledWavelengths& w,
                            DeltaLobes* out) const override {
      visit(si, wi, w, [&](int k, const Film* film) {
        DeltaLobes& d = out[k];
        d.reflection_w = d.transmission_w = w;
        d.reflection = film ? lobe(wi, *film, DeltaLobes::kReflectionU) : std::nullopt;
        d.transmission = film ? lobe(wi, *film, DeltaLobes::kTransmissionU) : std::nullopt;
      });
    }
    void eval_pdf(const SurfaceInteraction& si, Vec3 wi, Vec3 wo, SampledWavelengths& w, SampledSpectrum* f,
                  float* pdf) const override {
      points_[0]->eval_pdf_for_each(points_, terms_->count(), si, wi, wo, w, f, pdf);
    }

   private:
    template <class Visit>
    void visit(const SurfaceInteraction& si, Vec3 wi, const SampledWavelengths& w, Visit&& visit) const {
      const int n = terms_->count();
      const float cos_i = signed_cos(wi);
      if (!std::isfinite(cos_i)) {
        for (int k = 0; k < n; ++k) visit(k, nullptr);
        return;
      }
      thread_local std::vector<FresnelRT> rt;  // per thread, reused from vertex to vertex
      rt.resize(size_t(n));
      terms_->eval(cos_i, SampledSpectrum(ambient_), SampledSpectrum(0.0f), w, si, rt.data());
      for (int k = 0; k < n; ++k) {
        const std::optional<Film> film = film_of(rt[size_t(k)], w);
        visit(k, film ? &*film : nullptr);
      }
    }

    const Bsdf* const* points_;
    float ambient_;
    std::unique_ptr<FresnelPoints> terms_;
  };

  std::shared_ptr<const FresnelTerm> term_;
  std::shared_ptr<const IorSpectrum> ambient_;
  std::string label_;
  float constant_ambient_ = 1.0f;
};

}  // namespace

std::unique_ptr<Bsdf> make_thin_walled_bsdf(std::shared_ptr<const FresnelTerm> term, std::string label) {
  if (!term) throw std::invalid_argument(label + ": a thin-walled coating needs its Fresnel term");
  return std::make_unique<ThinWalledBsdf>(std::move(term), std::move(label));
}

std::unique_ptr<Bsdf> build_coated_base(const SceneNode& node, const std::vector<std::shared_ptr<SceneNode>>& bases,
                                        std::shared_ptr<const FresnelTerm> term, const std::string& label) {
  const Property* thin_walled_p = node.find("thin_walled");
  const bool thin_walled = node.get_bool("thin_walled", false);
  const std::string supported_bases = coated_base_plugins().supported();
  if (thin_walled) {
    if (!bases.empty())
      throw SceneError(bases.front()->loc, node.describe() + ": parameter 'thin_walled' is true (at " +
                                               thin_walled_p->loc.to_string() +
                                               "), so it takes no base bsdf: give one or the other");
    return make_thin_walled_bsdf(std::move(term), label);
  }
  if (bases.empty())
    throw SceneError(node.loc, node.describe() + ": missing base: nest a " + supported_bases +
                                   " bsdf, or set the boolean 'thin_walled' to true for a free-standing film");
  if (bases.size() > 1)
    throw SceneError(bases[1]->loc, node.describe() + ": takes one base bsdf, got a second one");
  const SceneNode& base = *bases.front();
  if (!coated_base_plugins().find(base.type))
    throw SceneError(base.loc, node.describe() + ": the base bsdf '" + base.type + "' cannot take a coating (use " +
                                   supported_bases + ")");
  return coated_base_plugins().build(base, std::move(term));
}

}  // namespace spectra
