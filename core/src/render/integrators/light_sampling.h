#pragma once
// Emitter choice and MIS helpers shared by the integrators.
#include <optional>

#include "spectra/emitters/emitter.h"
#include "spectra/render/render_scene.h"

namespace spectra {

// Power heuristic with β = 2 (Veach 1997, §9.2.4), written to stay finite for huge pdfs.
inline float power_heuristic(float pdf_a, float pdf_b) {
  if (pdf_a == 0) return 0.0f;
  const float r = pdf_b / pdf_a;
  return 1.0f / (1.0f + r * r);
}

struct ChosenEmitterSample {
  EmitterSample sample;
  float pdf;     // solid angle, including the probability of choosing the emitter
  size_t index;  // of the emitter in RenderScene::emitters()
};

// One emitter chosen uniformly, as Mitsuba 3 does, and sampled from `ref`.
inline std::optional<ChosenEmitterSample> sample_one_emitter(const RenderScene& scene, Vec3 ref, float u_choice,
                                                             Vec2 u, const SampledWavelengths& w) {
  const auto& emitters = scene.emitters();
  if (emitters.empty()) return std::nullopt;
  const size_t n = emitters.size();
  const size_t i = std::min(size_t(u_choice * n), n - 1);
  auto s = emitters[i]->sample(ref, u, w);
  if (!s || !(s->pdf > 0)) return std::nullopt;
  return ChosenEmitterSample{*s, s->pdf / float(n), i};
}

inline float emitter_choice_pdf(const RenderScene& scene) {
  return scene.emitters().empty() ? 0.0f : 1.0f / float(scene.emitters().size());
}

inline Ray shadow_ray(const SurfaceInteraction& si, const EmitterSample& s) {
  if (std::isinf(s.dist)) return si.spawn(s.wi);
  return si.spawn_to(s.p);
}

}  // namespace spectra
