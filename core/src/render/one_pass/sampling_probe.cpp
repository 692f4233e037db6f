#include "render/one_pass/sampling_probe.h"

#include <cmath>

#include "render/integrators/path_terms.h"

namespace spectra {

namespace {

bool same_direction(Vec3 a, Vec3 b) { return dot(a, b) > 1.0f - 1e-5f; }

bool close(float a, float b) { return std::fabs(a - b) <= 1e-4f * std::max(std::fabs(a), std::fabs(b)); }

// Incident directions above and below the surface, and wavelength draws across the spectrum.
constexpr float kProbeCosines[] = {0.95f, 0.6f, 0.2f, -0.3f, -0.8f};
constexpr float kProbeWavelengths[] = {0.05f, 0.37f, 0.71f};

}  // namespace

std::string bsdf_sampling_difference(const SweepPoints& points, int shape) {
  const Bsdf& ref = points.bsdf(0, shape);
  for (int k = 1; k < points.count(); ++k) {
    const Bsdf& b = points.bsdf(k, shape);
    if (b.flags() != ref.flags() || b.split_delta_lobes() != ref.split_delta_lobes() ||
        (b.interior_sigma_a() != nullptr) != (ref.interior_sigma_a() != nullptr))
      return "its set of lobes changes between points (point " + std::to_string(k) + ": " + b.to_string() +
             ", point 0: " + ref.to_string() + ")";
  }
  if (!(ref.flags() & kBsdfDelta)) return {};
  SurfaceInteraction si;
  si.uv = Vec2(0.5f, 0.5f);
  for (float c : kProbeCosines) {
    const Vec3 wi(std::sqrt(1 - c * c), 0.0f, c);
    for (float u_w : kProbeWavelengths) {
      for (const unsigned lobe : {unsigned(kBsdfDeltaReflection), unsigned(kBsdfDeltaTransmission)}) {
        if (!(ref.flags() & lobe)) continue;
        bool have = false;
        Vec3 wo;
        bool terminated = false;
        for (int k = 0; k < points.count(); ++k) {
          SampledWavelengths w = SampledWavelengths::sample(u_w);
          const auto bs = points.bsdf(k, shape).sample(si, wi, delta_lobe_u(lobe), Vec2(0.5f, 0.5f), w);
          if (!bs || bs->lobe != lobe || !(bs->pdf > 0)) continue;
          if (!have) {
            have = true, wo = bs->wo, terminated = w.secondary_terminated();
          } else if (!same_direction(wo, bs->wo) || terminated != w.secondary_terminated()) {
            return "the directions of its delta lobes change between points (a swept index of refraction "
                   "bends light differently at each)";
          }
        }
      }
    }
  }
  return {};
}

std::string emitter_sampling_difference(const SweepPoints& points, const RenderScene& scene, int emitter) {
  const Emitter& ref = points.emitter(0, emitter);
  // Reference points: the centres of the first shapes' bounds, offset off their surfaces.
  std::vector<Vec3> from;
  for (size_t i = 0; i < scene.shapes().size() && from.size() < 6; ++i) {
    const Bounds3 b = scene.shapes()[i]->bounds();
    const Vec3 c = (b.lo + b.hi) * 0.5f, d = b.hi - b.lo;
    from.push_back(c + Vec3(0.13f, 0.29f, 0.41f) * (0.5f * norm(d) + 1e-3f));
  }
  if (from.empty()) from.push_back(Vec3(0.0f, 0.0f, 0.0f));
  const SampledWavelengths w = SampledWavelengths::sample(0.5f);
  for (int k = 1; k < points.count(); ++k) {
    const Emitter& e = points.emitter(k, emitter);
    if (e.is_environment() != ref.is_environment()) return "it changes kind between points";
    for (Vec3 p : from)
      for (const Vec2 u : {Vec2(0.1f, 0.2f), Vec2(0.5f, 0.5f), Vec2(0.83f, 0.61f), Vec2(0.97f, 0.03f)}) {
        const auto a = ref.sample(p, u, w), b = e.sample(p, u, w);
        if (bool(a) != bool(b)) return "where it can be sampled changes between points";
        if (!a) continue;
        if (!same_direction(a->wi, b->wi) || a->is_delta != b->is_delta || !close(a->pdf, b->pdf) ||
            !(a->dist == b->dist || close(a->dist, b->dist)))
          return "where it sends light changes between points (its position, shape or image is swept)";
      }
  }
  return {};
}

}  // namespace spectra
