#pragma once
// Emitters. `area` lights live on shapes; `constant` and `envmap` lights surround the
// scene and are seen by rays that escape. Integrators pick one emitter uniformly for next-event
// estimation (as Mitsuba 3 does) and combine it with BSDF sampling by multiple importance.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spectra/emitters/emitted_ray.h"
#include "spectra/math/ray.h"
#include "spectra/color/sampled_spectrum.h"
#include "spectra/color/sampled_wavelengths.h"
#include "spectra/shapes/shape.h"
#include "spectra/color/spectrum.h"
#include "spectra/math/transform.h"

namespace spectra {

class Texture;

struct EmitterSample {
  Vec3 wi;               // unit direction from the reference point to the light
  Vec3 p;                // point on the light (for environment lights: far away along wi)
  float dist = 0;        // distance to p (infinity for environment lights)
  float pdf = 0;         // solid angle density of wi (excluding the choice of emitter)
  bool is_delta = false; // a point light: no MIS with BSDF sampling
  SampledSpectrum radiance;
};

class Emitter {
 public:
  virtual ~Emitter() = default;
  virtual bool is_environment() const { return false; }
  // Radiance leaving the light at `si` towards `w_out` (world, unit). Area lights.
  virtual SampledSpectrum eval_surface(const SurfaceInteraction&, Vec3 /*w_out*/,
                                       const SampledWavelengths&) const {
    return {};
  }
  // Radiance arriving along a ray that escapes in direction `d`. Environment lights.
  virtual SampledSpectrum eval_environment(Vec3 /*d*/, const SampledWavelengths&) const { return {}; }
  virtual std::optional<EmitterSample> sample(Vec3 ref, Vec2 u, const SampledWavelengths& w) const = 0;
  // Solid-angle density of sample() producing the direction towards `on_light` (area lights)
  // or the direction `d` (environment lights, `on_light` unused).
  virtual float pdf(Vec3 ref, const SurfaceInteraction* on_light, Vec3 d) const = 0;
  // The radiance the emitter sends wherever it emits at all, when that is one spectrum (a uniform
  // area light, a constant sky): the points of a one-pass sweep evaluate it once per path. None
  // when it varies over the emitter.
  virtual std::optional<SampledSpectrum> uniform_radiance(const SampledWavelengths& /*w*/) const { return std::nullopt; }
  // Whether sample_emission() can start particles here; the particle tracer refuses a scene with
  // an emitter that cannot (SceneError naming it).
  virtual bool emits_particles() const { return false; }
  // A particle leaving the emitter (emitted_ray.h), from two pairs of uniform numbers: u_pos
  // places it, u_dir aims it. `scene` bounds the geometry, for environment emitters. None when
  // the draw emits nothing.
  virtual std::optional<EmittedRay> sample_emission(Vec2 /*u_pos*/, Vec2 /*u_dir*/, const SampledWavelengths&,
                                                    const BoundingSphere& /*scene*/) const {
    return std::nullopt;
  }
  virtual std::string to_string() const = 0;
};

// `area`: uniform radiance from the front side of its shape.
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
std::shared_ptr<Emitter> make_area_emitter(std::shared_ptr<Spectrum> radiance, const Shape* shape);
// Radiance from a texture looked up at the uv of each point hit or drawn (Shape::surface_at).
std::shared_ptr<Emitter> make_textured_area_emitter(std::shared_ptr<const Texture> radiance, const Shape* shape);

// `constant`: uniform radiance from every direction. Sampled uniformly over the sphere.
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
std::shared_ptr<Emitter> make_constant_emitter(std::shared_ptr<Spectrum> radiance);

// `point`: an isotropic point light (Mitsuba 3's parameters).
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
std::shared_ptr<Emitter> make_point_emitter(std::shared_ptr<Spectrum> intensity, Vec3 position);

// `directional`: irradiance E (W·m⁻²·nm⁻¹) travelling along `direction` (any nonzero length)
// from infinitely far away. Parameters: docs/plugins.md.
std::shared_ptr<Emitter> make_directional_emitter(std::shared_ptr<Spectrum> irradiance, Vec3 direction);

// `envmap`: an environment map in latitude–longitude layout (Mitsuba 3's plugin and conventions),
// importance sampled; see core/src/emitters/envmap.cpp for the mapping and the sampling.
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <emitter type="envmap"><string name="filename" value="sky.exr"/><float name="scale" value="2"/></emitter>
//
// `image` is RGB (linear sRGB, each texel an illuminant: upsampled rgb × D65, as the other rgb
// emitters) or grey. Throws std::invalid_argument naming the texel for a negative or non-finite
// one, and for an image smaller than 2 × 3 or a to_world that is not a rotation.
struct BitmapData;
std::shared_ptr<Emitter> make_envmap_emitter(const BitmapData& image, float scale, const Transform& to_world,
                                             const std::string& name);
// Builds the plugin from its scene node: SceneError naming file:line and the parameter (and the
// texel) on bad input. A map that is not 2:1 adds a warning (Mitsuba uses it as well).
struct SceneNode;
std::shared_ptr<Emitter> build_envmap_emitter(const SceneNode& node, std::vector<std::string>& warnings);
// The largest map loaded is InputLimits::max_image_texels of the scene (input_limits.h); an
// envmap keeps 24 bytes per texel (the upsampled spectrum and the sampling tables).

}  // namespace spectra
