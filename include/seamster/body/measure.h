// The thesis's eight control sizes (§3.2) measured from a body mesh: girths by transverse sections
// read as a tape measure would (the convex hull of the torso section), lengths between landmarks.
// docs/bodies.md gives each definition.
#pragma once

#include <optional>

#include "seamster/body/landmarks.h"
#include "seamster/body/measurements.h"
#include "seamster/core/diagnostics.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

struct BodyMeasurement {
  Measurements sizes;  ///< millimetres
  BodyLandmarks landmarks;  ///< metres
};

/// Measures a body in the conventions of body/body.h. Returns nullopt with an error in `diag` when
/// the landmarks cannot be found.
std::optional<BodyMeasurement> measureBody(const TriMesh& body, Diagnostics& diag);

/// Tape-measure girth of the torso at `height`: the convex hull perimeter of the section loop that
/// surrounds the body's mid line x = midX (arms and legs beside it are left out). 0 if none.
double torsoGirth(const TriMesh& body, double height, double midX);

}  // namespace seamster
