#include "render/one_pass/sweep_points.h"

#include <stdexcept>

namespace spectra {

namespace {

template <class T>
bool any_differs(const std::vector<PointMaterials>& points, size_t i,
                 const std::vector<std::shared_ptr<T>> PointMaterials::*member) {
  for (const PointMaterials& p : points)
    if ((p.*member)[i] != (points[0].*member)[i]) return true;
  return false;
}

}  // namespace

SweepPoints::SweepPoints(const RenderScene& scene, std::vector<PointMaterials> points) : points_(std::move(points)) {
  if (points_.empty()) throw std::invalid_argument("SweepPoints: no points");
  const size_t shapes = scene.shapes().size(), emitters = scene.emitters().size();
  for (const PointMaterials& p : points_)
    if (p.shape_bsdfs.size() != shapes || p.shape_emitters.size() != shapes || p.emitters.size() != emitters)
      throw std::invalid_argument("SweepPoints: a point's materials do not match the scene's shapes and emitters");
  for (size_t i = 0; i < shapes; ++i) {
    shape_index_[scene.shapes()[i].get()] = int(i);
    shape_bsdfs_.emplace_back();
    for (const PointMaterials& p : points_) shape_bsdfs_.back().push_back(p.shape_bsdfs[i].get());
    // A point shares an object with point 0 where its material is the same (OnePassSweep).
    bsdf_varies_.push_back(any_differs(points_, i, &PointMaterials::shape_bsdfs));
    shape_emitter_varies_.push_back(any_differs(points_, i, &PointMaterials::shape_emitters));
  }
  // After the loop above: shape_bsdfs_ no longer moves, so the arrays the preparations keep stay put.
  for (size_t i = 0; i < shapes; ++i)
    bsdf_points_.push_back(bsdf_varies_[i] ? shape_bsdfs_[i][0]->prepare_for_each(shape_bsdfs_[i].data(), count())
                                           : nullptr);
  for (size_t e = 0; e < emitters; ++e) {
    emitter_index_[scene.emitters()[e].get()] = int(e);
    emitter_varies_.push_back(any_differs(points_, e, &PointMaterials::emitters));
  }
  for (bool v : bsdf_varies_) any_varies_ |= v;
  for (bool v : shape_emitter_varies_) any_varies_ |= v;
  for (bool v : emitter_varies_) any_varies_ |= v;
}

}  // namespace spectra
