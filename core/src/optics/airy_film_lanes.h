#pragma once
// airy_film_lanes (spectra/thin_film.h) with its eight inputs in registers: the entry point of
// the renderer's thinfilm term (core/src/bsdfs/thinfilm.cpp), which has every input in a 4-wide
// register already; writing them to an AiryFilmLanesInput for the callee to load again put a
// store-to-load round trip on the path of every sample. Private to core/src (lanes.h types).
#include "optics/lanes.h"
#include "spectra/thin_film.h"

namespace spectra {

PolarizedRTLanes airy_film_lanes(lanes::D4 cos_theta_i, lanes::D4 eta_ambient, lanes::D4 film_n,
                                 lanes::D4 film_k, lanes::D4 thickness_nm, lanes::D4 substrate_n,
                                 lanes::D4 substrate_k, lanes::D4 wavelength_nm);

}  // namespace spectra
