#pragma once
// `diffuse`: an ideal Lambertian reflector, f = ρ/π on the front side, 0 from behind (one-sided,
// as in Mitsuba 3; wrap it in `twosided` for both sides). Sampled cosine-weighted.
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.2, 0.1"/></bsdf>
//   <bsdf type="diffuse">
//     <texture type="bitmap" name="reflectance"><string name="filename" value="wood.png"/></texture>
//   </bsdf>
#include "spectra/bsdfs/bsdf.h"
#include "spectra/color/spectrum.h"
#include "spectra/textures/texture.h"

namespace spectra {

std::unique_ptr<Bsdf> make_diffuse_bsdf(std::shared_ptr<const Texture> reflectance);
// A uniform albedo over the surface.
std::unique_ptr<Bsdf> make_diffuse_bsdf(std::shared_ptr<Spectrum> reflectance);

}  // namespace spectra
