#include "spectra/render/integrator.h"

#include "render/one_pass/one_pass_integrator.h"

namespace spectra {

std::unique_ptr<OnePassIntegrator> Integrator::one_pass() const { return nullptr; }

}  // namespace spectra
