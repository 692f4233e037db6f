#pragma once
// RenderScene: what a render needs, built from a SceneDescription by scene_builder.h. Geometry lives in
// one Embree 3 BVH (triangle meshes natively, analytic shapes as user geometry); Embree is an
// implementation detail and does not appear in this header.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/render/camera.h"
#include "spectra/scene/cancel_token.h"
#include "spectra/emitters/emitter.h"
#include "spectra/render/film.h"
#include "spectra/render/sampler.h"
#include "spectra/shapes/shape.h"

namespace spectra {

class Integrator;

// The scene's sampler plugin; render() instantiates it with the seed in effect.
struct SamplerSettings {
  enum class Kind { Independent, Sobol } kind = Kind::Independent;
  uint32_t sample_count = 4;
  uint64_t seed = 0;
};
std::unique_ptr<Sampler> make_sampler(const SamplerSettings& settings);

class RenderScene {
 public:
  RenderScene();
  ~RenderScene();
  RenderScene(const RenderScene&) = delete;
  RenderScene& operator=(const RenderScene&) = delete;

  // Adds a shape (and its area emitter, if any). Call commit() after the last one.
  void add_shape(std::shared_ptr<Shape> shape);
  void add_emitter(std::shared_ptr<Emitter> emitter);  // environment or other non-shape lights
  // Builds the BVH. Throws std::runtime_error with Embree's message on failure, and Cancelled
  // (cancel_token.h) when `cancel` is raised during the build, which Embree then stops.
  void commit(const CancelToken* cancel = nullptr);
  // Swaps in new materials and lights, keeping the geometry and BVH (rebuild_materials in
  // scene_builder.h): `bsdfs[i]` and `area_emitters[i]` (may be null) go to shapes()[i];
  // `emitters` becomes emitters(), in document order, including the area emitters.
  void replace_materials(std::vector<std::shared_ptr<const Bsdf>> bsdfs,
                         std::vector<std::shared_ptr<const Emitter>> area_emitters,
                         std::vector<std::shared_ptr<const Emitter>> emitters);

  std::optional<SurfaceInteraction> intersect(const Ray& ray) const;
  bool occluded(const Ray& ray) const;
  // The same for up to kRayPacketSize rays at once (Embree's packet traversal, which shares the
  // BVH walk between rays: 1.6x the rays/s of single rays on the Cornell box, see
  // bench/embree_rays_bench). Lanes whose `active` is false are skipped and their output left
  // unset; each hit equals what intersect() returns for the same ray up to Embree's rounding.
  void intersect_packet(const Ray* rays, const bool* active, std::optional<SurfaceInteraction>* hits) const;
  void occluded_packet(const Ray* rays, const bool* active, bool* occluded) const;

  const std::vector<std::shared_ptr<Shape>>& shapes() const { return shapes_; }
  const std::vector<std::shared_ptr<const Emitter>>& emitters() const { return emitters_; }
  const std::vector<const Emitter*>& environment_emitters() const { return environment_; }
  size_t triangle_count() const;

  std::unique_ptr<Camera> camera;
  FilmSettings film;
  SamplerSettings sampler;
  std::unique_ptr<Integrator> integrator;
  // Accepted-but-ignored input found while building, each naming its file:line.
  std::vector<std::string> warnings;
  // Seconds spent in commit(), for render statistics.
  double bvh_build_seconds = 0;
  // geometry_key() of the description this scene was built from (scene_builder.h).
  std::string geometry_key;

 private:
  void complete_hit(const Ray& ray, float t, unsigned inst_id, unsigned geom_id, unsigned prim, Vec2 uv,
                    SurfaceInteraction& si) const;

  struct EmbreeState;
  std::unique_ptr<EmbreeState> embree_;
  std::vector<std::shared_ptr<Shape>> shapes_;
  std::vector<std::shared_ptr<const Emitter>> emitters_;
  std::vector<const Emitter*> environment_;
};

}  // namespace spectra
