#pragma once
// A stack of any number of homogeneous layers between a real ambient medium and a substrate, by
// the transfer (characteristic) matrix method (Born & Wolf, Principles of Optics, 7th ed., §1.6.2
// and §1.6.3; §14.4 for absorbing layers; Byrnes, arXiv:1603.02720, §3). Dichroic filters, Bragg
// mirrors, anti-reflection coatings and the lamellae of structural colour are such stacks; one
// layer is the thin film of airy_film.h (the tests hold the two to 1e-12 in double).
//
// Each layer j has the characteristic matrix
//   M_j = [[cos δ_j, −i sin δ_j / Y_j], [−i Y_j sin δ_j, cos δ_j]],  δ_j = 2π d_j N_jcosθ_j / λ,
// with the tilted admittance Y_j = N_jcosθ_j for s and N_jcosθ_j / N_j² (= cosθ_j / N_j) for p,
// the conventions of complex_fresnel.h (e^{-iωt}, k ≥ 0, Im N cosθ ≥ 0). With [B, C] = Π M_j ·
// [1, Y_sub]: r = (Y₀B − C)/(Y₀B + C), t = 2Y₀/(Y₀B + C) (the p coefficient converted from the
// magnetic to the electric field), R = |r|², T = 4Y₀ Re(Y_sub)/|Y₀B + C|².
//
// Why it is finite on the hard cases: each matrix is multiplied by e^{iδ_j} (|e^{iδ_j}| ≤ 1 since
// Im δ_j ≥ 0), which leaves r unchanged and is put back into t, so entries are (1 + e^{2iδ})/2
// and never overflow for thick or absorbing layers (cos δ of a 20 µm metal layer would); and
// sin δ / Y is evaluated as k₀d·(e^{2iδ} − 1)/(2iδ), finite at a layer's critical angle, where
// Y = 0. The bare interface (count 0, or all thicknesses 0) is the ordinary Fresnel interface.
//
// Layers are listed from the ambient side. Same units and preconditions as complex_fresnel.h,
// plus thickness_nm ≥ 0 finite and wavelength_nm > 0.
#include <complex>
#include <cstddef>
#include <vector>

#include "spectra/optics/complex_fresnel.h"
#include "spectra/optics/airy_film.h"  // PolarizedRTLanes, kAiryLanes

namespace spectra {

template <typename Float>
struct OpticalLayer {
  std::complex<Float> ior;  // n + ik, k ≥ 0
  Float thickness_nm;       // geometric thickness, ≥ 0
};

// The stack with its angle- and index-dependent part (N cosθ and the s and p admittances of every
// layer and of the substrate) computed once, for evaluating several wavelengths: a BSDF's hero
// wavelengths when the indices do not depend on the wavelength. Results are those of
// multilayer() (same code). Holds a copy of the layers.
template <typename Float>
class TransferMatrixStack {
 public:
  using Complex = std::complex<Float>;
  TransferMatrixStack(Float cos_theta_i, Float eta_ambient, const OpticalLayer<Float>* layers,
                      std::size_t count, Complex substrate_ior);
  PolarizedRT<Float> operator()(Float wavelength_nm) const;
  PolarizedAmplitudes<Float> amplitudes(Float wavelength_nm) const;

  struct Prepared {
    Complex y_s;  // N cosθ
    Complex y_p;  // N cosθ / N²
    Complex n2;   // N²
    Float thickness_nm;
  };

 private:
  std::vector<Prepared> layers_;
  Float y0_s_ = 0, y0_p_ = 0;
  Complex y_sub_s_, y_sub_p_, t_p_to_electric_;
};

extern template class TransferMatrixStack<float>;
extern template class TransferMatrixStack<double>;
extern template class TransferMatrixStack<long double>;

PolarizedRT<float> multilayer(float cos_theta_i, float eta_ambient, const OpticalLayer<float>* layers,
                              std::size_t count, std::complex<float> substrate_ior,
                              float wavelength_nm);
PolarizedRT<double> multilayer(double cos_theta_i, double eta_ambient,
                               const OpticalLayer<double>* layers, std::size_t count,
                               std::complex<double> substrate_ior, double wavelength_nm);
PolarizedRT<long double> multilayer(long double cos_theta_i, long double eta_ambient,
                                    const OpticalLayer<long double>* layers, std::size_t count,
                                    std::complex<long double> substrate_ior,
                                    long double wavelength_nm);

PolarizedAmplitudes<float> multilayer_amplitudes(float cos_theta_i, float eta_ambient,
                                                 const OpticalLayer<float>* layers, std::size_t count,
                                                 std::complex<float> substrate_ior,
                                                 float wavelength_nm);
PolarizedAmplitudes<double> multilayer_amplitudes(double cos_theta_i, double eta_ambient,
                                                  const OpticalLayer<double>* layers,
                                                  std::size_t count,
                                                  std::complex<double> substrate_ior,
                                                  double wavelength_nm);
PolarizedAmplitudes<long double> multilayer_amplitudes(long double cos_theta_i,
                                                       long double eta_ambient,
                                                       const OpticalLayer<long double>* layers,
                                                       std::size_t count,
                                                       std::complex<long double> substrate_ior,
                                                       long double wavelength_nm);

// ---- four lanes -------------------------------------------------------------------------
// Four stacks evaluated together, one per SIMD lane: the renderer's four hero wavelengths, each
// with its own indices in every layer (dispersive layers), its own ambient and substrate index,
// angle and wavelength; the lanes share the layer count. The transfer-matrix method of
// TransferMatrixStack<double> with the same hard cases (multilayer_lanes.cpp):
// - the characteristic vector [B, C] = M₁(M₂(…(M_n [1, Y_sub]))) is built from the substrate
//   side, four complex products per layer and polarisation instead of a matrix product's eight;
// - each layer's phase is computed in quarter turns, δ/(π/2) = 4 (d/λ) Re(N cosθ), and its sine
//   and cosine by lanes::sincos_quarter_turns (exact reduction), e^{−Im δ} by
//   lanes::exp_nonpositive;
// - a layer that is lossless and propagating in every lane (k = 0, N² > n₀² sin²θ₀) has a real
//   admittance and a real phase: its unscaled matrix [[cos δ, −i sin δ/Y], [−i Y sin δ, cos δ]]
//   is applied in real arithmetic (|e^{iδ}| = 1, so the scaling is not needed; sin δ/Y ≤ k₀d);
// - any other layer (absorbing, evanescent: total internal reflection, frustrated TIR, exactly
//   the critical angle) takes the scaled complex matrix of TransferMatrixStack in all four
//   lanes, with sin δ/Y = k₀d·(e^{2iδ} − 1)/(2iδ) and k₀d where 2iδ = 0, and its |e^{iδ}|² put
//   back into T. The substrate may absorb or reflect totally in any case.
// Agrees with TransferMatrixStack<double> to 1e-12, plus what a few ulp of phase rounding move
// in thick stacks seen at grazing angles and the √ε of a critical angle (multilayer_lanes_test).
// Layers are listed from the ambient side; count may be 0 (the bare interface).
//
// Its precision and cost against multilayer<long double>, float and TransferMatrixStack<double>
// are measured by bench/optics_precision_bench.cpp (figures in bench/README.md): it is as
// accurate as the double evaluations and costs less than four float ones, so the multilayer BSDF
// uses it for all four hero wavelengths (core/src/bsdfs/multilayer.cpp).
struct alignas(32) MultilayerLanesLayer {
  double n[kAiryLanes], k[kAiryLanes];  // layer index n + ik per lane, k ≥ 0
  double thickness_nm[kAiryLanes];      // ≥ 0
};
struct alignas(32) MultilayerLanesInput {
  double cos_theta_i[kAiryLanes];    // cosine of the incidence angle in the ambient, [0, 1]
  double eta_ambient[kAiryLanes];    // real ambient index (> 0)
  double substrate_n[kAiryLanes], substrate_k[kAiryLanes];  // substrate index n + ik
  double wavelength_nm[kAiryLanes];  // vacuum wavelength (> 0)
};
PolarizedRTLanes multilayer_lanes(const MultilayerLanesInput& in,
                                  const MultilayerLanesLayer* layers, std::size_t count);

}  // namespace spectra
