#pragma once
// The parameters `plastic` and `roughplastic` share (Mitsuba 3's names and defaults; the tables
// are in bsdfs/plastic.h and bsdfs/roughplastic.h): int_ior (polypropylene, 1.49), ext_ior (air,
// 1.000277), diffuse_reflectance (0.5, texture allowed), specular_reflectance (absent: a factor
// of 1), nonlinear (false). SceneError at the parameter's file:line for a dispersive index or a
// relative index outside [kPlasticMinEta, kPlasticMaxEta] (plastic.h says why).
#include <memory>
#include <string>

#include "spectra/scene/scene_description.h"
#include "spectra/textures/texture.h"

namespace spectra {

struct PlasticParameters {
  float eta = 1.0f;  // int_ior / ext_ior
  std::string eta_parameter;  // where a refused eta is reported: int_ior, or ext_ior when only it is given
  std::shared_ptr<const Texture> diffuse_reflectance;
  std::shared_ptr<const Texture> specular_reflectance;  // null when the scene does not give it
  bool nonlinear = false;
};

PlasticParameters read_plastic_parameters(const SceneNode& node);

}  // namespace spectra
