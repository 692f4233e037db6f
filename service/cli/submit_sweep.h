#pragma once
// The `--sweep` arguments of `spectra submit`: "name=v1,v2,..." (a value list, substituted as
// text for `$name`) or "name=start:stop:step" (a numeric range including `stop`, as
// spectra.v1.Range defines it). The server validates the values (unknown parameter, NaN,
// negative thickness); here only the syntax is checked.
#include <map>
#include <string>
#include <vector>

#include "spectra/v1/render.pb.h"

namespace spectra::cli {

struct SweepArg {
  std::string parameter;
  bool is_range = false;
  std::vector<std::string> values;  // a value list
  double start = 0, stop = 0, step = 0;  // a range
};

// UsageError (exit 2) for a missing '=', an empty name or value, or a range whose three parts
// are not finite numbers.
SweepArg parse_sweep_arg(const std::string& text);

// The values of `arg` as text, as the server will substitute them (the server's own expansion,
// server/sweep.h). Empty when the axis is invalid (zero step, wrong direction, a non-finite
// value) or would exceed `limit` values: the server then reports it.
std::vector<std::string> sweep_values(const SweepArg& arg, size_t limit);

// Parameter overrides under which to look for the files a scene references: the first value of
// every axis, then each further value of one axis at a time (at most `limit` sets). Files named
// through a swept `$name` (a mesh per point) are then found without expanding the whole grid.
std::vector<std::map<std::string, std::string>> asset_override_sets(
    const std::vector<SweepArg>& axes, size_t limit);

// The request's sweep: one axis per argument, in order, combined as a grid or zipped.
v1::Sweep sweep_message(const std::vector<SweepArg>& axes, bool zip);

}  // namespace spectra::cli
