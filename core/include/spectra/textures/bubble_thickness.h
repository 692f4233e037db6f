#pragma once
// `bubble_thickness`: the wall thickness (nm) of a soap bubble draining under gravity, with swirls.
// A scalar texture for `thinfilm`'s `thickness`; deterministic and closed form (no random state).
// It is evaluated from the hit's world position, as the polar angle θ of p − center measured from
// `up` (θ = 0 at the top), so it does not depend on the shape's uv layout.
//
// Drainage. A film between two tangentially immobile surfaces drains by Poiseuille flow, with
// flux q = ρ g sinθ h³ / (12 μ) along the meridian (lubrication approximation; the plane vertical
// film gives the classic law h ∝ (μ z / (ρ g t))^½ of Mysels, Shinoda & Frankel, "Soap Films:
// Studies of Their Thinning", 1959). On a sphere of radius a, conservation of volume reads
//   ∂h/∂t + (1 / (a sinθ)) ∂(sinθ q)/∂θ = 0.
// Its late-time similarity solution h = f(θ) t^(−½) (derived here: substitute, integrate
// d(sin²θ f³)/dθ = (6 μ a / ρ g) sinθ f once) is
//   h(θ, t) = h_top(t) · D(θ),   D(θ) = √(4 I(θ) / 3) / sin^(2/3) θ,   I(θ) = ∫₀^θ sin^(1/3) φ dφ,
// with h_top = √(3 μ a / (ρ g t)) the thickness at the top. D(0) = 1, D rises monotonically
// (1.31 at the equator, 2.08 at θ = 135°, 3.94 at 162°) and diverges at the bottom, where the
// drained liquid collects: there the texture is clamped to max_nm. I(θ) has no elementary form
// (it is ½ B(sin²θ; 2/3, ½) below the equator); it is tabulated once, at construction, on 512
// steps of θ by Simpson's rule in u = φ^(1/3), where the integrand is smooth.
//
// Swirls. Marangoni and thermal convection stir the wall into swirls of thicker and thinner film.
// They are modelled as domain-warped gradient noise (Perlin 2002, "Improving Noise", quintic fade
// and 12 edge gradients; the lattice hash is SplitMix64 of the cell and `seed`), on the unit
// direction of p − center, so a bubble of any radius gets the same pattern:
//   n(x) = noise(s x + swirl_warp · (noise(s x + o₁), noise(s x + o₂), noise(s x + o₃))),  s = swirl_scale,
// clamped to [−1, 1]. The thickness is
//   h = clamp(top_nm · D(θ) + swirl_nm · n, min_nm, max_nm),
// so min_value() = min_nm and max_value() = max_nm bound it everywhere.
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <bsdf type="thinfilm"><boolean name="thin_walled" value="true"/>
//     <texture name="thickness" type="bubble_thickness">
//       <float name="top_nm" value="200"/><float name="swirl_nm" value="150"/>
//       <point name="center" x="0" y="1" z="0"/></texture></bsdf>
#include <cstdint>
#include <memory>

#include "spectra/textures/texture.h"
#include "spectra/math/vector.h"

namespace spectra {

struct BubbleThicknessParams {
  float top_nm = 250, min_nm = 10, max_nm = 1500;
  float swirl_nm = 120, swirl_scale = 2.5f, swirl_warp = 1.5f;
  uint64_t seed = 0;
  Vec3 center{0, 0, 0}, up{0, 1, 0};
};

// Throws std::invalid_argument naming the parameter when a value is out of its range above.
std::shared_ptr<const Texture> make_bubble_thickness_texture(const BubbleThicknessParams& params);

// The dimensionless drainage profile D(θ) (θ in radians, [0, π]), from the same table; exposed for
// tests and plots.
double bubble_drainage_profile(double theta);

}  // namespace spectra
