#pragma once
// `checkerboard`: two textures in alternating squares of the (transformed) uv plane, as Mitsuba
// 3's plugin. With (u', v') = to_uv(u, v), color0 shows where the fractional parts of u' and v'
// lie on the same side of ½ (both ≤ ½ or both > ½) and color1 elsewhere, so the untransformed
// unit square holds 2 × 2 squares.
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
// The colours take the role of the parameter the checkerboard is given to (a reflectance is
// bounded to [0, 1], a float parameter reads their scalar value). Given to a float parameter
// (`float_squares_swapped`), the squares swap: Mitsuba 3's scalar lookup (eval_1) puts color0
// where its spectral one (eval) puts color1, and scenes written for it render so (a blendbsdf
// weight or a roughness; peer_image_test's blendbsdf_spheres shows the difference).
//
//   <texture type="checkerboard" name="reflectance">
//     <rgb name="color0" value="0.4"/><rgb name="color1" value="0.2"/>
//     <transform name="to_uv"><scale x="8" y="8"/></transform>
//   </texture>
#include <memory>

#include "spectra/textures/texture.h"

namespace spectra {

std::shared_ptr<const Texture> make_checkerboard_texture(std::shared_ptr<const Texture> color0,
                                                         std::shared_ptr<const Texture> color1,
                                                         UvTransform to_uv, bool float_squares_swapped = false);

}  // namespace spectra
