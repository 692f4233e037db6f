#include "submit_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "cli_args.h"
#include "server/service_error.h"
#include "server/sweep.h"

namespace spectra::cli {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == sep) {
      parts.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return parts;
}

}  // namespace

SweepArg parse_sweep_arg(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw UsageError("--sweep '" + text + "': expected name=v1,v2,... or name=start:stop:step");
  SweepArg arg;
  arg.parameter = text.substr(0, eq);
  if (!arg.parameter.empty() && arg.parameter[0] == '$') arg.parameter.erase(0, 1);
  if (arg.parameter.empty()) throw UsageError("--sweep '" + text + "': no parameter name");
  const std::string rhs = text.substr(eq + 1);
  if (rhs.empty()) throw UsageError("--sweep '" + text + "': no values");
  const std::vector<std::string> colon = split(rhs, ':');
  if (colon.size() == 3) {
    arg.is_range = true;
    const std::string flag = "--sweep " + arg.parameter;
    arg.start = parse_number(flag + " start", colon[0], -HUGE_VAL, HUGE_VAL);
    arg.stop = parse_number(flag + " stop", colon[1], -HUGE_VAL, HUGE_VAL);
    arg.step = parse_number(flag + " step", colon[2], -HUGE_VAL, HUGE_VAL);
    return arg;
  }
  if (colon.size() != 1)
    throw UsageError("--sweep '" + text + "': a range is start:stop:step (three numbers)");
  for (const std::string& v : split(rhs, ',')) {
    if (v.empty()) throw UsageError("--sweep '" + text + "': empty value in the list");
    arg.values.push_back(v);
  }
  return arg;
}

std::vector<std::string> sweep_values(const SweepArg& arg, size_t limit) {
  try {
    return service::sweep_axis_values(sweep_message({arg}, false).axes(0), 0,
                                      uint32_t(std::min<size_t>(limit, UINT32_MAX)));
  } catch (const service::ServiceError&) {
    return {};  // the server refuses the sweep and says why
  }
}

std::vector<std::map<std::string, std::string>> asset_override_sets(
    const std::vector<SweepArg>& axes, size_t limit) {
  std::vector<std::vector<std::string>> values;
  std::map<std::string, std::string> base;
  for (const SweepArg& a : axes) {
    values.push_back(sweep_values(a, limit));
    if (!values.back().empty()) base[a.parameter] = values.back()[0];
  }
  std::vector<std::map<std::string, std::string>> sets = {base};
  for (size_t i = 0; i < axes.size(); ++i)
    for (size_t k = 1; k < values[i].size() && sets.size() < limit; ++k) {
      std::map<std::string, std::string> s = base;
      s[axes[i].parameter] = values[i][k];
      sets.push_back(std::move(s));
    }
  return sets;
}

v1::Sweep sweep_message(const std::vector<SweepArg>& axes, bool zip) {
  v1::Sweep sweep;
  for (const SweepArg& s : axes) {
    v1::SweepAxis* axis = sweep.add_axes();
    axis->set_parameter(s.parameter);
    if (s.is_range) {
      axis->mutable_range()->set_start(s.start);
      axis->mutable_range()->set_stop(s.stop);
      axis->mutable_range()->set_step(s.step);
    } else {
      for (const std::string& v : s.values) axis->mutable_list()->add_values(v);
    }
  }
  sweep.set_combine(zip ? v1::ZIP : v1::GRID);
  return sweep;
}

}  // namespace spectra::cli
