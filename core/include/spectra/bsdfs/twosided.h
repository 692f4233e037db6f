#pragma once
// `twosided`: makes a one-sided BSDF act the same on both sides by mirroring the directions to
// the front when seen from behind. With two children, the second is used for the back side.
//
// | child | meaning                               |
// |-------|---------------------------------------|
// | bsdf  | front (and back, if only one is given) |
// | bsdf  | optional back-side BSDF                |
//
//   <bsdf type="twosided"><bsdf type="diffuse"/></bsdf>
#include "spectra/bsdfs/bsdf.h"

namespace spectra {

std::unique_ptr<Bsdf> make_twosided_bsdf(std::shared_ptr<const Bsdf> front,
                                         std::shared_ptr<const Bsdf> back);

}  // namespace spectra
