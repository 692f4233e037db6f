#include "spectra/optics/transfer_matrix_stack.h"

#include "optics/stratified.h"

namespace spectra {
namespace {

using optics_detail::Complex;
using optics_detail::Matrix2;

// The angle- and index-dependent part of one layer.
template <typename F>
typename TransferMatrixStack<F>::Prepared prepare_layer(const OpticalLayer<F>& layer, F eta_ambient,
                                                        F n_cos0) {
  const Complex<F> n2 = optics_detail::mul(layer.ior, layer.ior);
  const Complex<F> y_s = optics_detail::n_cos_theta(layer.ior, eta_ambient, n_cos0);
  return {y_s, optics_detail::div(y_s, n2), n2, layer.thickness_nm};
}

// The matrix product over the layers, given layer(j) → Prepared, and r, t, R, T from it.
template <typename F, typename LayerAt>
void evaluate(std::size_t count, LayerAt&& layer, F y0_s, F y0_p, Complex<F> y_sub_s,
              Complex<F> y_sub_p, Complex<F> t_p_to_electric, F wavelength_nm,
              PolarizedAmplitudes<F>& a, PolarizedRT<F>& p) {
  const Complex<F> one(F(1)), zero(F(0));
  Matrix2<F> m_s{one, zero, zero, one}, m_p{one, zero, zero, one};
  Complex<F> phase_product = one;
  const F k0 = optics_detail::kTwoPi<F> / wavelength_nm;
  for (std::size_t j = 0; j < count; ++j) {
    const typename TransferMatrixStack<F>::Prepared l = layer(j);
    const optics_detail::LayerPhase<F> phase = optics_detail::layer_phase(l.y_s, k0 * l.thickness_nm);
    m_s = m_s * optics_detail::layer_matrix(phase, l.y_s, l.y_s, one);
    m_p = m_p * optics_detail::layer_matrix(phase, l.y_p, l.y_s, l.n2);
    phase_product = optics_detail::mul(phase_product, phase.e_i_delta);
  }
  const auto s = optics_detail::channel_from_matrix(m_s, y0_s, y_sub_s, phase_product);
  const auto pp = optics_detail::channel_from_matrix(m_p, y0_p, y_sub_p, phase_product);
  a = {s.r, pp.r, s.t, optics_detail::mul(pp.t, t_p_to_electric)};
  p = {s.R, pp.R, s.T, pp.T};
}

// Ambient and substrate admittances for s and p, and n₀/N_sub for t_p.
template <typename F>
struct Ends {
  F y0_s, y0_p;
  Complex<F> y_sub_s, y_sub_p, t_p_to_electric;
};

template <typename F>
Ends<F> ends(F cos_theta_i, F eta_ambient, Complex<F> substrate_ior) {
  const F c0 = optics_detail::clamp_cos(cos_theta_i);
  const F n_cos0 = eta_ambient * c0;
  const Complex<F> y_sub_s = optics_detail::n_cos_theta(substrate_ior, eta_ambient, n_cos0);
  return {n_cos0, c0 / eta_ambient, y_sub_s,
          optics_detail::div(y_sub_s, optics_detail::mul(substrate_ior, substrate_ior)),
          optics_detail::div(Complex<F>(eta_ambient), substrate_ior)};
}

template <typename F>
void stack(F cos_theta_i, F eta_ambient, const OpticalLayer<F>* layers, std::size_t count,
           Complex<F> substrate_ior, F wavelength_nm, PolarizedAmplitudes<F>& a,
           PolarizedRT<F>& p) {
  const Ends<F> e = ends(cos_theta_i, eta_ambient, substrate_ior);
  evaluate<F>(
      count, [&](std::size_t j) { return prepare_layer(layers[j], eta_ambient, e.y0_s); }, e.y0_s,
      e.y0_p, e.y_sub_s, e.y_sub_p, e.t_p_to_electric, wavelength_nm, a, p);
}

template <typename F>
PolarizedRT<F> powers(F cos_theta_i, F eta_ambient, const OpticalLayer<F>* layers, std::size_t count,
                      Complex<F> substrate_ior, F wavelength_nm) {
  PolarizedAmplitudes<F> a;
  PolarizedRT<F> p;
  stack(cos_theta_i, eta_ambient, layers, count, substrate_ior, wavelength_nm, a, p);
  return p;
}

template <typename F>
PolarizedAmplitudes<F> amplitudes(F cos_theta_i, F eta_ambient, const OpticalLayer<F>* layers,
                                  std::size_t count, Complex<F> substrate_ior, F wavelength_nm) {
  PolarizedAmplitudes<F> a;
  PolarizedRT<F> p;
  stack(cos_theta_i, eta_ambient, layers, count, substrate_ior, wavelength_nm, a, p);
  return a;
}

}  // namespace

template <typename F>
TransferMatrixStack<F>::TransferMatrixStack(F cos_theta_i, F eta_ambient,
                                            const OpticalLayer<F>* layers, std::size_t count,
                                            Complex substrate_ior) {
  const Ends<F> e = ends(cos_theta_i, eta_ambient, substrate_ior);
  y0_s_ = e.y0_s, y0_p_ = e.y0_p;
  y_sub_s_ = e.y_sub_s, y_sub_p_ = e.y_sub_p, t_p_to_electric_ = e.t_p_to_electric;
  layers_.reserve(count);
  for (std::size_t j = 0; j < count; ++j)
    layers_.push_back(prepare_layer(layers[j], eta_ambient, e.y0_s));
}

template <typename F>
PolarizedRT<F> TransferMatrixStack<F>::operator()(F wavelength_nm) const {
  PolarizedAmplitudes<F> a;
  PolarizedRT<F> p;
  evaluate<F>(
      layers_.size(), [&](std::size_t j) { return layers_[j]; }, y0_s_, y0_p_, y_sub_s_, y_sub_p_,
      t_p_to_electric_, wavelength_nm, a, p);
  return p;
}

template <typename F>
PolarizedAmplitudes<F> TransferMatrixStack<F>::amplitudes(F wavelength_nm) const {
  PolarizedAmplitudes<F> a;
  PolarizedRT<F> p;
  evaluate<F>(
      layers_.size(), [&](std::size_t j) { return layers_[j]; }, y0_s_, y0_p_, y_sub_s_, y_sub_p_,
      t_p_to_electric_, wavelength_nm, a, p);
  return a;
}

template class TransferMatrixStack<float>;
template class TransferMatrixStack<double>;
template class TransferMatrixStack<long double>;

PolarizedRT<float> multilayer(float cos_theta_i, float eta_ambient, const OpticalLayer<float>* layers,
                              std::size_t count, std::complex<float> substrate_ior,
                              float wavelength_nm) {
  return powers(cos_theta_i, eta_ambient, layers, count, substrate_ior, wavelength_nm);
}
PolarizedRT<double> multilayer(double cos_theta_i, double eta_ambient,
                               const OpticalLayer<double>* layers, std::size_t count,
                               std::complex<double> substrate_ior, double wavelength_nm) {
  return powers(cos_theta_i, eta_ambient, layers, count, substrate_ior, wavelength_nm);
}
PolarizedRT<long double> multilayer(long double cos_theta_i, long double eta_ambient,
                                    const OpticalLayer<long double>* layers, std::size_t count,
                                    std::complex<long double> substrate_ior,
                                    long double wavelength_nm) {
  return powers(cos_theta_i, eta_ambient, layers, count, substrate_ior, wavelength_nm);
}

PolarizedAmplitudes<float> multilayer_amplitudes(float cos_theta_i, float eta_ambient,
                                                 const OpticalLayer<float>* layers, std::size_t count,
                                                 std::complex<float> substrate_ior,
                                                 float wavelength_nm) {
  return amplitudes(cos_theta_i, eta_ambient, layers, count, substrate_ior, wavelength_nm);
}
PolarizedAmplitudes<double> multilayer_amplitudes(double cos_theta_i, double eta_ambient,
                                                  const OpticalLayer<double>* layers,
                                                  std::size_t count,
                                                  std::complex<double> substrate_ior,
                                                  double wavelength_nm) {
  return amplitudes(cos_theta_i, eta_ambient, layers, count, substrate_ior, wavelength_nm);
}
PolarizedAmplitudes<long double> multilayer_amplitudes(long double cos_theta_i,
                                                       long double eta_ambient,
                                                       const OpticalLayer<long double>* layers,
                                                       std::size_t count,
                                                       std::complex<long double> substrate_ior,
                                                       long double wavelength_nm) {
  return amplitudes(cos_theta_i, eta_ambient, layers, count, substrate_ior, wavelength_nm);
}

}  // namespace spectra
