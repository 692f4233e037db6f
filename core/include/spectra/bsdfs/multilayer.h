#pragma once
// `multilayer`: a stack of thin layers over a base BSDF, or free-standing: dichroic filters, Bragg
// mirrors, anti-reflection coatings, structural colour. The stack's reflectance and transmittance
// are those of the transfer-matrix method (multilayer(), transfer_matrix_stack.h: Born & Wolf §1.6.2-1.6.3),
// for s and p, averaged for unpolarised light, at each hero wavelength, and replace the base's
// bare Fresnel term (fresnel_term.h) as `thinfilm` does; everything `thinfilm` says about bases,
// energy, lobe choice and spectral termination holds here too (see thinfilm.h).
//
// Cost: the four hero wavelengths are the four lanes of one transfer-matrix evaluation in double
// (multilayer_lanes, transfer_matrix_stack.h), dispersive layers or not, converted to float at the end; the
// cost grows with the number of layers, more for absorbing ones (figures from
// optics_precision_bench and thinfilm_bench in bench/README.md).
//
// Syntax. Mitsuba's grammar has no free-form child elements, only objects (`bsdf`, `texture`, ...)
// and properties, so each layer is a nested `<bsdf type="layer">` node, valid only inside a
// multilayer (anywhere else it is a SceneError). Layers are listed in document order from the
// exterior (ext_ior) side towards the base; `repeat` repeats the whole list (a Bragg mirror is
// one high/low pair repeated). The one nested bsdf that is not a layer is the base.
//
// multilayer.
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
// layer.
// Parameters: docs/plugins.md (generated from the plugin registry, which is what the
// scene loader reads).
//
// A free-standing stack is seen in reverse order from behind (so an absorbing, asymmetric stack
// reflects differently from its two sides, while its transmittance is the same both ways).
//
//   <!-- A 7-pair TiO2/SiO2 Bragg mirror for 550 nm on glass -->
//   <bsdf type="multilayer"><integer name="repeat" value="7"/>
//     <bsdf type="layer"><float name="ior" value="2.4"/><float name="thickness" value="57.3"/></bsdf>
//     <bsdf type="layer"><float name="ior" value="1.46"/><float name="thickness" value="94.2"/></bsdf>
//     <bsdf type="dielectric"><float name="int_ior" value="1.52"/></bsdf>
//   </bsdf>
#include <memory>
#include <vector>

#include "spectra/bsdfs/bsdf.h"
#include "spectra/optics/fresnel_term.h"
#include "spectra/optics/ior.h"
#include "spectra/scene/scene_description.h"

namespace spectra {

struct StackLayer {
  std::shared_ptr<const IorSpectrum> ior;
  float k = 0;
  float thickness_nm = 0;
};

// The transfer-matrix Fresnel term of a stack (listed from the exterior side), for use as a
// coating of any base. Throws std::invalid_argument naming the layer and parameter on bad input.
std::shared_ptr<const FresnelTerm> make_multilayer_term(std::shared_ptr<const IorSpectrum> ext_ior,
                                                        std::vector<StackLayer> layers);

// Builds the plugin from its scene node; SceneError naming file:line and the parameter.
std::unique_ptr<Bsdf> build_multilayer_bsdf(const SceneNode& node);

}  // namespace spectra
