#include "server/sweep.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "server/service_error.h"

namespace spectra::service {

namespace {

std::string axis_name(const v1::SweepAxis& axis, size_t i) {
  return "sweep axis " + std::to_string(i) + " ('" + axis.parameter() + "')";
}

// A value that reads as a number must be a finite one ("nan", "inf", "1e999" are refused).
void check_value(const std::string& value, const std::string& where) {
  if (value.empty()) throw invalid_argument(where + ": empty value");
  const char* begin = value.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end != begin && *end == '\0' && !std::isfinite(v))
    throw invalid_argument(where + ": value '" + value + "' is not a finite number");
}

}  // namespace

std::vector<std::string> sweep_axis_values(const v1::SweepAxis& axis, size_t i, uint32_t max_points) {
  const std::string where = axis_name(axis, i);
  std::vector<std::string> values;
  if (axis.has_list()) {
    if (axis.list().values_size() == 0) throw invalid_argument(where + ": empty sweep (no values)");
    if (uint32_t(axis.list().values_size()) > max_points)
      throw resource_exhausted(where + ": " + std::to_string(axis.list().values_size()) +
                               " values exceed the limit of " + std::to_string(max_points) +
                               " sweep points (--max-points)");
    for (const std::string& v : axis.list().values()) {
      check_value(v, where);
      values.push_back(v);
    }
    return values;
  }
  if (!axis.has_range()) throw invalid_argument(where + ": empty sweep (neither a list nor a range)");
  const double start = axis.range().start(), stop = axis.range().stop(), step = axis.range().step();
  if (!std::isfinite(start) || !std::isfinite(stop) || !std::isfinite(step))
    throw invalid_argument(where + ": range start, stop and step must be finite numbers");
  if (start == stop) return {format_sweep_value(start)};
  if (step == 0 || (stop - start) / step < 0)
    throw invalid_argument(where + ": empty sweep (step " + format_sweep_value(step) +
                           " does not lead from " + format_sweep_value(start) + " to " +
                           format_sweep_value(stop) + ")");
  // Inclusive of `stop` up to rounding of the step count.
  const double steps = std::floor((stop - start) / step + 1e-9);
  if (!(steps + 1 <= double(max_points)))
    throw resource_exhausted(where + ": the range has " + format_sweep_value(steps + 1) +
                             " values, over the limit of " + std::to_string(max_points) +
                             " sweep points (--max-points)");
  for (int64_t k = 0; k <= int64_t(steps); ++k)
    values.push_back(format_sweep_value(start + double(k) * step));
  return values;
}

std::string format_sweep_value(double v) {
  if (v == 0) return "0";  // also for -0
  char buf[40];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    // Rounded to 12 significant digits, which hides the step's accumulated error.
    if (std::fabs(std::strtod(buf, nullptr) - v) <= 1e-12 * std::fabs(v)) break;
  }
  return buf;
}

std::vector<SweepPoint> expand_sweep(const v1::Sweep& sweep, uint32_t max_points) {
  if (sweep.axes_size() == 0) return {SweepPoint{}};  // one point at the scene's defaults
  std::set<std::string> names;
  std::vector<std::vector<std::string>> axes;
  for (int i = 0; i < sweep.axes_size(); ++i) {
    const v1::SweepAxis& axis = sweep.axes(i);
    if (axis.parameter().empty()) throw invalid_argument(axis_name(axis, size_t(i)) + ": no parameter name");
    if (!names.insert(axis.parameter()).second)
      throw invalid_argument(axis_name(axis, size_t(i)) + ": parameter '" + axis.parameter() +
                             "' is swept by more than one axis");
    axes.push_back(sweep_axis_values(axis, size_t(i), max_points));
  }
  if (!v1::Combine_IsValid(sweep.combine()))
    throw invalid_argument("sweep.combine: " + std::to_string(sweep.combine()) +
                           " is not a Combine value (GRID = 1, ZIP = 2)");
  std::vector<SweepPoint> points;
  if (sweep.combine() == v1::ZIP) {
    for (size_t i = 1; i < axes.size(); ++i)
      if (axes[i].size() != axes[0].size())
        throw invalid_argument("zipped sweep: axis '" + sweep.axes(int(i)).parameter() + "' has " +
                               std::to_string(axes[i].size()) + " values but axis '" +
                               sweep.axes(0).parameter() + "' has " + std::to_string(axes[0].size()));
    for (size_t k = 0; k < axes[0].size(); ++k) {
      SweepPoint p;
      for (size_t i = 0; i < axes.size(); ++i) p.emplace_back(sweep.axes(int(i)).parameter(), axes[i][k]);
      points.push_back(std::move(p));
    }
    return points;
  }
  uint64_t total = 1;
  for (const auto& a : axes) {
    total *= a.size();
    if (total > max_points)
      throw resource_exhausted("the sweep grid has more than " + std::to_string(max_points) +
                               " points, the limit (--max-points)");
  }
  std::vector<size_t> index(axes.size(), 0);
  for (uint64_t n = 0; n < total; ++n) {
    SweepPoint p;
    for (size_t i = 0; i < axes.size(); ++i)
      p.emplace_back(sweep.axes(int(i)).parameter(), axes[i][index[i]]);
    points.push_back(std::move(p));
    for (size_t i = axes.size(); i-- > 0;) {  // last axis fastest
      if (++index[i] < axes[i].size()) break;
      index[i] = 0;
    }
  }
  return points;
}

}  // namespace spectra::service
