#pragma once
// Internal: the check the scene builder makes for each `mesh_attribute` texture under a shape's
// materials (core/src/textures/mesh_attribute.cpp).
#include <string>

#include "spectra/scene/scene_description.h"
#include "spectra/shapes/shape.h"

namespace spectra {

// "" when `shape` has the attribute that `texture` (a mesh_attribute node) names, with 1 or 3
// channels; else the reason, naming the attribute and what the shape has.
std::string mesh_attribute_problem(const SceneNode& texture, const Shape& shape);

}  // namespace spectra
