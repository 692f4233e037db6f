#pragma once
// airy_film_lanes (spectra/optics/airy_film.h) with its eight inputs in registers: the entry point of
// the renderer's thinfilm term (core/src/bsdfs/thinfilm.cpp), which has every input in a 4-wide
// register already; writing them to an AiryFilmLanesInput for the callee to load again put a
// store-to-load round trip on the path of every sample. Private to core/src (lanes.h types).
#include "optics/lanes.h"
#include "spectra/optics/airy_film.h"

namespace spectra {

PolarizedRTLanes airy_film_lanes(lanes::D4 cos_theta_i, lanes::D4 eta_ambient, lanes::D4 film_n,
                                 lanes::D4 film_k, lanes::D4 thickness_nm, lanes::D4 substrate_n,
                                 lanes::D4 substrate_k, lanes::D4 wavelength_nm);

// The same four films at `count` thicknesses (thickness_nm[j], the same in every lane) into
// out[j]: what depends on the angle, the indices and the wavelengths (N cosθ in the film and the
// substrate, the cleared Fresnel products) is computed once, and only the phase and the Airy
// sum per thickness. out[j] is bit for bit airy_film_lanes with thickness_nm[j] in every lane:
// both run the same two steps. For the points of a one-pass sweep over a film's thickness, which
// share everything else at a vertex.
void airy_film_lanes_thicknesses(lanes::D4 cos_theta_i, lanes::D4 eta_ambient, lanes::D4 film_n,
                                 lanes::D4 film_k, lanes::D4 substrate_n, lanes::D4 substrate_k,
                                 lanes::D4 wavelength_nm, const double* thickness_nm, int count,
                                 PolarizedRTLanes* out);

}  // namespace spectra
