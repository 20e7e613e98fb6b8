// Geometry of a panel's outline: points on the boundary, lengths of boundary ranges, the outline as a
// polygon, area and perimeter. Lengths are arc lengths of the Bezier segments (mm).
#pragma once

#include <vector>

#include "seamster/geometry/polygon.h"
#include "seamster/pattern/document.h"

namespace seamster {

/// Point on the outline at a boundary position (segment index + parameter; wraps modulo the loop).
Vec2 boundaryPoint(const Panel& panel, BoundaryPosition at);
/// Arc length along the outline from `from` to `to`, walking forward (wrapping when to < from).
double boundaryLength(const Panel& panel, BoundaryPosition from, BoundaryPosition to);
double boundaryLength(const Panel& panel, const SeamSide& side);
/// Total outline length (the perimeter), mm.
double outlineLength(const Panel& panel);
/// The outline flattened to a polygon within `tolerance` mm (no repeated closing vertex).
Polygon outlinePolygon(const Panel& panel, double tolerance = 0.01);
/// Enclosed area in mm² (signed: positive when the outline runs counter-clockwise).
double panelArea(const Panel& panel);

/// Normalises a boundary position to [0, n) for a loop of n segments.
BoundaryPosition wrapPosition(BoundaryPosition at, int segmentCount);

/// Places a 2D panel point in 3D (mm): Rz·Ry·Rx·[x, y, 0] + translation.
Vec3 placePoint(const Placement& placement, const Vec2& p);
/// The rotation of a placement as a matrix.
Mat3 rotationMatrix(const Placement& placement);

}  // namespace seamster
