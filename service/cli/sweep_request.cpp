#include "sweep_request.h"

namespace spectra::cli {

bool read_sweep_request_arg(const std::string& a, ArgReader& args, SweepRequest& r) {
  if (a == "--sweep") r.sweep.push_back(parse_sweep_arg(args.value_of(a)));
  else if (a == "--zip") r.zip = true;
  else if (a == "--spp") r.spp = uint32_t(parse_integer(a, args.value_of(a), 1, 1 << 24));
  else if (a == "--seed") r.seed = uint64_t(parse_integer(a, args.value_of(a), 0, (1LL << 62)));
  else if (a == "--exposure") r.exposure = parse_number(a, args.value_of(a), -64, 64);
  else if (a == "--point-by-point") r.point_by_point = true;
  else if (a == "--root") r.root = args.value_of(a);
  else if (!a.empty() && a[0] == '-') return false;
  else if (r.scene.empty()) r.scene = a;
  else throw UsageError("more than one scene given ('" + r.scene + "', '" + a + "')");
  return true;
}

void check_sweep_request(const SweepRequest& r) {
  if (r.scene.empty()) throw UsageError("no scene file given");
  for (size_t i = 0; i < r.sweep.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (r.sweep[i].parameter == r.sweep[j].parameter)
        throw UsageError("--sweep names '" + r.sweep[i].parameter + "' twice");
}

v1::RenderSettings render_settings(const SweepRequest& r) {
  v1::RenderSettings settings;
  settings.set_spp(r.spp);
  if (r.seed) settings.set_seed(*r.seed);
  settings.add_outputs(v1::RGB_EXR);
  settings.add_outputs(v1::PNG_PREVIEW);
  settings.set_exposure_stops(float(r.exposure));
  settings.set_point_by_point(r.point_by_point);
  return settings;
}

}  // namespace spectra::cli
