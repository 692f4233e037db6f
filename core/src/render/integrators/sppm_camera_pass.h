#pragma once
// One camera path of `sppm`'s camera pass (Hachisuka & Jensen 2009 §4.1; pbrt-v4's
// SPPMIntegrator::Render, "Generate SPPM visible points"): from a film position through the
// delta surfaces (mirrors, glass, smooth thin films) and the glossy-only ones, as the path
// integrator traces them (next-event estimation with MIS at glossy vertices), to the first
// surface with a diffuse lobe. There it takes one light sample at full weight (nothing else
// will find that light: the path stops) and leaves the visible point where photons will be
// gathered. Emission it finds after delta vertices counts at full weight, after glossy ones
// with its MIS weight; it all goes to pixel.ld_pass.
//
// Path lengths count segments from the pinhole, as `path`'s max_depth: a visible point at
// depth d is made only when d + 2 ≤ max_depth (a photon's first segment is direct light, which
// the light sample already has).
#include "render/integrators/sppm_pixel.h"
#include "spectra/color/sampled_wavelengths.h"
#include "spectra/render/integrator.h"
#include "spectra/render/render_scene.h"
#include "spectra/render/sampler.h"

namespace spectra {

// Traces the camera ray through film_pos (pixels) at the pass's wavelengths, setting pixel.vp
// (or clearing it) and adding to pixel.ld_pass, or counting in pixel.invalid a colour that is
// not finite.
void trace_camera_path(const RenderScene& scene, const SppmParameters& params, Vec2 film_pos,
                       const SampledWavelengths& pass, Sampler& sampler, SppmPixel& pixel, PathStats& stats);

}  // namespace spectra
