#pragma once
// The BSDF of one <bsdf> written inline, built by its plugin's builder (not the scene builder),
// for the benchmarks that time BSDFs side by side.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/bsdfs/conductor.h"
#include "spectra/bsdfs/dielectric.h"
#include "spectra/bsdfs/multilayer.h"
#include "spectra/bsdfs/roughconductor.h"
#include "spectra/bsdfs/roughdielectric.h"
#include "spectra/bsdfs/thinfilm.h"
#include "spectra/scene/scene_description.h"

namespace spectra::bench {

// `xml` is parsed as the body of a scene named bench.xml; its description is appended to `keep`,
// which must outlive the BSDF (the nodes live as long as their description). A builder's
// SceneError passes through (rough_base_bench prints "n/a" for a case the build cannot make).
inline std::unique_ptr<Bsdf> bsdf_from(const std::string& xml, std::vector<SceneDescription>& keep) {
  keep.push_back(parse_scene_description("<scene version=\"3.0.0\">" + xml + "</scene>", "bench.xml"));
  const SceneNode& node = *keep.back().root->children.at(0);
  if (node.type == "thinfilm") return build_thinfilm_bsdf(node);
  if (node.type == "multilayer") return build_multilayer_bsdf(node);
  if (node.type == "conductor") return build_conductor_bsdf(node);
  if (node.type == "dielectric") return build_dielectric_bsdf(node);
  if (node.type == "roughconductor") return build_roughconductor_bsdf(node);
  if (node.type == "roughdielectric") return build_roughdielectric_bsdf(node);
  throw std::invalid_argument("bsdf_from: no builder for bsdf type '" + node.type + "'");
}

}  // namespace spectra::bench
