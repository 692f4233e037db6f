#pragma once
// `morpho`: the structural blue of Morpho butterfly wings, after the anisotropic iridescence model
// of Sadeghi ("A Physically Based Anisotropic Iridescence Model for Rendering Morpho Butterflies
// Photo-realistically", UCSD CSE 272 report with H. W. Jensen). That model combines
//   (a) the multilayer thin-film model of the scale lamellae (Sun 2006, "Rendering biological
//       iridescences with RGB-based renderers", ACM TOG 25(1)): each ridge of a cover scale
//       carries a stack of cuticle lamellae separated by air, whose interference selects blue;
//   (b) the separated-lamellae model (Kinoshita, Yoshioka & Kawagoe 2002, Proc. R. Soc. B 269,
//       1417; Kinoshita et al. 2002, Forma 17, 103): the lamellae are narrow across the ridge and
//       stand at irregular heights, so light diffracted by neighbouring ridges adds incoherently
//       and the reflection spreads widely in the plane across the ridges, while along a ridge
//       the lamellae are long and the reflection stays close to specular;
// and interpolates between the two isotropic models by the azimuth relative to the ridges,
// which makes the appearance anisotropic. A dark melanin base under the scales absorbs the light
// the stack transmits (Kinoshita et al. 2002, Forma: the pigment beneath the iridescent scales
// removes the background light and deepens the blue).
//
// What is implemented (local frame: z the wing normal, x = s = the ridge direction, which is
// the shading tangent ∂p/∂u of the mesh, y = t across the ridges):
//
//   f(ωi, ωo) = R_ml(λ, |ωi·h|) D(h) G₂(ωi, ωo) / (4 cosθi cosθo)            (1) lamellae
//             + ρ_pigment(λ)/π · T_ml(λ, cosθi) · T_ml(λ, cosθo)               (2) pigment
//
// (1) R_ml is the unpolarised reflectance of the stack air | cuticle | air | … | cuticle | air
//     (`lamellae` cuticle layers of thickness `cuticle_thickness_nm` and index
//     `cuticle_ior` + i`cuticle_k`, with air gaps of `air_thickness_nm`), by the transfer-matrix
//     method of transfer_matrix_stack.h at the local incidence angle on a lamella of orientation h (the
//     half vector). R_ml and T_ml are tabulated when the BSDF is built (double precision, 2 nm ×
//     1/128 in cosθ, bilinear; |ΔR| ≤ 8e-4 against direct evaluation in the tests), since one
//     evaluation needs three per hero wavelength. The stack's first-order peak is the Bragg condition,
//       λ_peak ≈ 2 (d_c √(n_c² − sin²θ) + d_a cosθ),                           (3)
//     ≈ 490 nm at normal incidence for 80/120 nm (466 nm with the cuticle's absorption), moving
//     to shorter wavelengths as θ grows: the iridescence of the blue.
//     D is the spread of the separated lamellae: an anisotropic Gaussian of the lamella slopes,
//       D(h) = exp(−(h_x²/α_along² + h_y²/α_across²)/h_z²) / (π α_along α_across h_z⁴),   (4)
//     the Beckmann form (Walter et al. 2007, "Microfacet models for refraction through rough
//     surfaces", eq. 25) with anisotropic slopes (Heitz 2014, "Understanding the
//     masking-shadowing function in microfacet-based BRDFs", JCGT 3(2), the anisotropic
//     Beckmann distribution). A Gaussian is the small-angle approximation of the sinc²
//     diffraction pattern of a narrow lamella (sinc²x ≈ e^{−x²/3}); it is used rather than GGX
//     (the rough BSDFs' distribution) on purpose, since GGX's long tails would spread the
//     narrow lobe along the ridges far beyond the ~15° measured for Morpho scales.
//     In the plane along the ridges (φ = 0) D is the narrow lobe of the multilayer model, across
//     them (φ = 90°) the wide lobe of the separated-lamellae model, and in between the slope
//     variance interpolates as 1/α(φ)² = cos²φ/α_along² + sin²φ/α_across². G₂ is Smith's
//     height-correlated masking-shadowing for this D (Heitz 2014), G₂ = 1/(1 + Λ(ωi) + Λ(ωo))
//     with Λ(a) = (erf(a) − 1)/2 + e^{−a²}/(2a√π), a = 1/(α(φ) tanθ) (Walter et al. 2007,
//     eq. 26 written with Λ), evaluated with std::erf.
// (2) Light that crosses the stack (T_ml, the power leaving it into the air below, from the same
//     transfer-matrix call) reaches the pigment, is scattered diffusely with albedo ρ_pigment and
//     crosses the stack again. The product form is symmetric, so f is reciprocal.
// Energy: every lamella conserves energy (R_ml + T_ml + A_ml = 1, A_ml > 0 for k > 0), and the
// pigment term is at most ρ_pigment·T_ml(cosθi) ≤ ρ_pigment. The test suite integrates the
// albedo numerically (≤ 1 at every angle tested, also with k = 0 and a white pigment).
//
// Sampling: with probability p_pigment = ρ_max / (ρ_max + 0.5) the pigment term (cosine
// weighted), otherwise a lamella orientation h from D(h) cosθh (its slopes are a 2D Gaussian,
// sampled by Box–Muller) and ωo = reflect(ωi, h); the pdf is the mixture. 0.5 stands for the
// stack's reflectance in its band, so both lobes get samples in proportion to their weight.
//
// Parameter defaults are literature values: the cuticle index n = 1.56 and k = 0.06 measured by
// Vukusic, Sambles, Lawrence & Wootton 1999 (Proc. R. Soc. B 266, 1403) in Morpho scales; the
// spread widths from their measured angular ranges of the blue reflection, more than 100° in the
// plane across the ridges and about 15° along them: a facet tilt of a quarter of the range,
// α = tan 25° ≈ 0.47 and tan 3.75° ≈ 0.065. The thicknesses (80 nm cuticle, 120 nm air) and the
// lamella count (6) are the values commonly quoted for Morpho cover-scale ridges.
//
// What could not be verified: the body of Sadeghi's report (its equations, and how exactly it
// interpolates between the two models) was not retrievable; only its abstract was. Equation (1)
// is our physically based reading of it: a multilayer reflectance times an anisotropic spread
// whose widths come from measurement. Likewise the lamella thicknesses and count above are not
// checked against the primary measurements (Vukusic et al. 1999, Kinoshita et al. 2002).
//
// One-sided, as Mitsuba 3's conductor: 0 from below (wrap it in `twosided` with a brown
// `diffuse` for the ventral side of a wing).
//
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
//   <bsdf type="morpho"/>
//   <bsdf type="morpho">
//     <float name="cuticle_thickness_nm" value="70"/><float name="air_thickness_nm" value="130"/>
//     <integer name="lamellae" value="8"/><float name="alpha_across" value="0.6"/>
//     <rgb name="pigment_reflectance" value="0.05, 0.035, 0.02"/>
//   </bsdf>
#include <memory>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/scene/scene_description.h"
#include "spectra/color/spectrum.h"

namespace spectra {

struct MorphoParameters {
  float cuticle_ior = 1.56f;
  float cuticle_k = 0.06f;
  float cuticle_thickness_nm = 80.0f;
  float air_thickness_nm = 120.0f;
  int lamellae = 6;
  float alpha_along = 0.065f;
  float alpha_across = 0.47f;
  std::shared_ptr<Spectrum> pigment_reflectance;  // null: uniform 0.05
};

// std::invalid_argument naming the parameter when a value is out of its range.
std::unique_ptr<Bsdf> make_morpho_bsdf(const MorphoParameters& parameters);

// Builds the plugin from its scene node; SceneError at the node's file:line naming the parameter.
std::unique_ptr<Bsdf> build_morpho_bsdf(const SceneNode& node);

}  // namespace spectra
