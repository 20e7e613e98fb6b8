// Automatic placement for the app's Sew → Arrange Around Body (thesis §3.5, sim/arrangement.h): every
// panel goes to the slot the arrangement rule gives it on the cylinders (or cones) around the body's torso,
// arms and legs. A document holds one rigid placement per panel and cannot hold a panel bent round a
// cylinder, so each panel gets the rigid placement nearest its bent position (least squares over its mesh
// vertices), then moves straight out from the body until every vertex is at least `clearance` off the skin
// (the body's own collider, the distance field the solver uses). The result is flat panels facing the
// directions of their slots, hung at their slots' heights, none inside the body.
#pragma once

#include <optional>

#include "seamster/core/diagnostics.h"
#include "seamster/mesh/garment_mesh.h"
#include "seamster/mesh/tri_mesh.h"
#include "seamster/pattern/document.h"
#include "seamster/sim/collider.h"

namespace seamster::app {

struct Arrangement {
  std::optional<PatternDocument> document;  ///< the document with new placements; unset on an error
  Diagnostics diagnostics;
};

/// `mesh` is the document's mesh, `body` the body in metres and `collider` its distance field.
Arrangement arrangeAroundBody(const PatternDocument& doc, const GarmentMesh& mesh, const TriMesh& body,
                              const sim::Collider& collider, double clearance = 0.04);

}  // namespace seamster::app
