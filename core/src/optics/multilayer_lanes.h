#pragma once
// multilayer_lanes (spectra/optics/transfer_matrix_stack.h) with its per-lane scalars in registers: the entry point
// of the renderer's multilayer term (core/src/bsdfs/multilayer.cpp), which has them in 4-wide
// registers already (as airy_film_lanes.h does for the thin film). The layers stay in memory,
// layer-major. Private to core/src (lanes.h types).
#include <cstddef>

#include "optics/lanes.h"
#include "spectra/optics/transfer_matrix_stack.h"

namespace spectra {

PolarizedRTLanes multilayer_lanes(lanes::D4 cos_theta_i, lanes::D4 eta_ambient,
                                  const MultilayerLanesLayer* layers, std::size_t count,
                                  lanes::D4 substrate_n, lanes::D4 substrate_k,
                                  lanes::D4 wavelength_nm);

}  // namespace spectra
