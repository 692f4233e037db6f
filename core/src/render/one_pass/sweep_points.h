#pragma once
// The materials and lights of every point of a one-pass sweep, indexed as the reference scene's
// shapes and emitters are (RenderScene::shapes(), RenderScene::emitters()), and which of them vary between
// points. Point 0 holds the reference scene's own objects.
#include <memory>
#include <unordered_map>
#include <vector>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/emitters/emitter.h"
#include "spectra/render/render_scene.h"

namespace spectra {

struct PointMaterials {
  std::vector<std::shared_ptr<const Bsdf>> shape_bsdfs;        // by shape index
  std::vector<std::shared_ptr<const Emitter>> shape_emitters;  // by shape index, may be null
  std::vector<std::shared_ptr<const Emitter>> emitters;        // as RenderScene::emitters()
};

class SweepPoints {
 public:
  // `points[0]` must be `scene`'s own materials.
  SweepPoints(const RenderScene& scene, std::vector<PointMaterials> points);

  int count() const { return int(points_.size()); }
  int shape_index(const Shape* shape) const { return shape_index_.at(shape); }
  int emitter_index(const Emitter* emitter) const { return emitter_index_.at(emitter); }

  bool bsdf_varies(int shape) const { return bsdf_varies_[shape]; }
  bool shape_emitter_varies(int shape) const { return shape_emitter_varies_[shape]; }
  bool emitter_varies(int emitter) const { return emitter_varies_[emitter]; }
  bool any_varies() const { return any_varies_; }

  const Bsdf& bsdf(int point, int shape) const { return *points_[point].shape_bsdfs[shape]; }
  // Every point's BSDF of `shape`, by point (for Bsdf's batch calls, sample_for_each and kin).
  const Bsdf* const* bsdfs(int shape) const { return shape_bsdfs_[shape].data(); }
  // The same, prepared for the batch calls (Bsdf::prepare_for_each); only for a shape whose BSDF varies.
  const BsdfPoints& bsdf_points(int shape) const { return *bsdf_points_[shape]; }
  const Emitter& shape_emitter(int point, int shape) const { return *points_[point].shape_emitters[shape]; }
  const Emitter& emitter(int point, int emitter) const { return *points_[point].emitters[emitter]; }

 private:
  std::vector<PointMaterials> points_;
  std::vector<std::vector<const Bsdf*>> shape_bsdfs_;  // [shape][point]
  std::vector<std::unique_ptr<BsdfPoints>> bsdf_points_;  // [shape], null where the BSDF does not vary
  std::unordered_map<const Shape*, int> shape_index_;
  std::unordered_map<const Emitter*, int> emitter_index_;
  std::vector<bool> bsdf_varies_, shape_emitter_varies_, emitter_varies_;
  bool any_varies_ = false;
};

}  // namespace spectra
