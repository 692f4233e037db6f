// The sampler plugins: `independent`, and `sobol` for every low-discrepancy sampler of Mitsuba
// (sampler.h: SamplerSettings).
#include <cstdint>
#include <string>

#include "spectra/scene/plugin_registry.h"
#include "spectra/render/sampler.h"
#include "spectra/render/render_scene.h"

namespace spectra {

namespace {

constexpr int64_t kMaxSampleCount = int64_t(1) << 24;

SamplerSettings read_sample_count_and_seed(const SceneNode& node) {
  const int64_t count = node.get_int("sample_count", 4);
  if (count <= 0 || count > kMaxSampleCount)
    node.fail("sample_count", "must lie in [1, " + std::to_string(kMaxSampleCount) + "]");
  const int64_t seed = node.get_int("seed", 0);
  // The seed is unsigned: -1 would wrap to 2^64 - 1, a different seed from the one written.
  if (seed < 0) node.fail("seed", "must be >= 0, got " + std::to_string(seed));
  SamplerSettings s;
  s.sample_count = uint32_t(count);
  s.seed = uint64_t(seed);
  return s;
}

const std::vector<ParameterDoc> kCommonParameters = {
    {"sample_count", "integer", "4", "samples per pixel, in [1, 2^24]"},
    {"seed", "integer", "0", "picks another, equally deterministic, image; ≥ 0"}};

}  // namespace

Plugin<SamplerFactory> independent_sampler_plugin() {
  return {"independent", [](const SceneNode& node, BuildContext&) { return read_sample_count_and_seed(node); },
          "Independent uniform random numbers per pixel, sample and dimension.", kCommonParameters};
}

Plugin<SamplerFactory> sobol_sampler_plugin() {
  std::vector<ParameterDoc> parameters = kCommonParameters;
  parameters.push_back({"jitter", "boolean", "true",
                        "true only: the scrambled points are already randomised within their strata"});
  parameters.push_back({"dimension", "integer", "—", "Mitsuba's ldsampler option: ignored, with a warning "
                                                      "(every dimension gets its own padded scramble)"});
  return {"sobol",
          [](const SceneNode& node, BuildContext& context) {
            SamplerSettings s = read_sample_count_and_seed(node);
            s.kind = SamplerSettings::Kind::Sobol;
            if (!node.get_bool("jitter", true))
              node.fail("jitter", "false (points at stratum centres) is not supported: the Owen-scrambled Sobol "
                                  "points are randomised within their strata");
            if (const Property* p = node.find("dimension")) {
              node.get_int("dimension", 0);
              context.warn(p->loc.to_string() + ": " + node.describe() +
                           ": parameter 'dimension' is ignored (every dimension gets its own padded scramble of the Sobol points)");
            }
            return s;
          },
          "Owen-scrambled Sobol points (Burley 2020), for every low-discrepancy sampler Mitsuba names.",
          parameters,
          {"ldsampler", "stratified", "multijitter", "orthogonal"}};
}

}  // namespace spectra
