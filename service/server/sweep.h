#pragma once
// Sweep expansion: the axes of a SubmitSweep request (value lists or start/stop/step ranges over
// `$name` scene parameters) into the list of points to render, combined as a grid (Cartesian
// product, last axis fastest) or zipped (i-th value of every axis).
//
// Refused with INVALID_ARGUMENT: an axis without a parameter name, a parameter named twice, an
// empty value list or range (an empty sweep), a non-finite number (NaN, Inf) in a list or range,
// a zero step or one pointing away from `stop`, zipped axes of different lengths. Refused with
// RESOURCE_EXHAUSTED: more points than `max_points` (checked before anything is allocated).
// Whether each parameter exists in the scene is checked when the scene is loaded.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "spectra/v1/render.pb.h"

namespace spectra::service {

// One point: (parameter, value text) pairs, in axis order.
using SweepPoint = std::vector<std::pair<std::string, std::string>>;

std::vector<SweepPoint> expand_sweep(const v1::Sweep& sweep, uint32_t max_points);

// The values of one axis (the `i`-th, for messages) as the text substituted for `$name`; the
// same refusals as expand_sweep for that axis.
std::vector<std::string> sweep_axis_values(const v1::SweepAxis& axis, size_t i, uint32_t max_points);

// Shortest text that reads back as `v` (for range values: 0.1 + 2*0.1 prints as 0.3).
std::string format_sweep_value(double v);

}  // namespace spectra::service
