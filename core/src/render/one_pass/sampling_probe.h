#pragma once
// Checks that the one-pass integrator's assumptions hold for the materials and lights that vary
// between sweep points, by asking each point's objects the same questions at probe directions
// and wavelengths: a varying BSDF keeps its lobes (flags, the split at coatings, interior
// absorption) and the directions of its delta lobes; a varying emitter samples the same
// directions with the same densities. Each returns an empty string when they hold, else the
// reason in a sentence.
#include <string>

#include "render/one_pass/sweep_points.h"

namespace spectra {

std::string bsdf_sampling_difference(const SweepPoints& points, int shape);
std::string emitter_sampling_difference(const SweepPoints& points, const RenderScene& scene, int emitter);

}  // namespace spectra
