// Finding a standing body's frame from its shape alone: which axis is up and which way it faces.
#pragma once

#include "seamster/core/types.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

/// The axis-aligned rotation R (one of the 24) that turns a closed standing body so that
/// R·p has the body's height along +Y and its front towards +Z. Up is the longest extent, pointing
/// from the feet to the head (the centre of volume of a person lies above mid-height); front is the
/// shallower horizontal extent, pointing the way the toes do (feet reach further forward than shins).
Mat3 uprightRotation(const TriMesh& body);

/// Applies p ↦ R·p to every vertex.
void rotate(TriMesh& mesh, const Mat3& rotation);

}  // namespace seamster
