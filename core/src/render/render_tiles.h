#pragma once
// The tile loop that render() and the one-pass sweep share: tiles on TBB worker threads, each
// sample's numbers from the scene's sampler keyed by (pixel, sample index, seed), samples handed
// to the integrator kRayPacketSize at a time in the order (y, x, s), and their radiance given
// to one film or to each of several (one per sweep point) in that same order. So every film is
// bit-identical for any thread count, tile order or packet size.
#include <deque>
#include <functional>
#include <vector>

#include "spectra/render/film.h"
#include "spectra/render/integrator.h"
#include "spectra/render/render.h"

namespace spectra {

// Radiance for `count` camera rays, into L[i * films + k] for ray i and film k. With several
// films, same[i] may be set true when ray i's radiance is the same for every film (the path met
// nothing that differs between them): L[i * films] alone is then read.
using PacketIntegrand = std::function<void(const Ray* rays, SampledWavelengths* w, Sampler* const* samplers,
                                           int count, SampledSpectrum* L, bool* same, PathStats& stats)>;

// Renders into every film of `films` (all made from scene.film; a deque, as films do not move).
// A sample that is the same for every film goes once to `shared` when given, which each film
// then adds (Film::add_shared). Returns the statistics but the films' invalid sample counts,
// which develop_result() adds.
RenderStats render_tiles(const RenderScene& scene, const RenderSettings& settings, std::deque<Film>& films,
                         Film* shared, const PacketIntegrand& integrand, const ProgressCallback& progress,
                         const CancelToken* cancel);

// The image (and spectral bins, when the film has them) of `film`, with `stats` and its invalid samples.
RenderResult develop_result(const Film& film, const RenderStats& stats);

}  // namespace spectra
