// Picking seam sides on a panel's outline, the logic behind the app's seam tool: the boundary position
// nearest to a pointer, the piece of outline between two picks (the shorter way round unless
// intermediate picks say which way), and whether a new seam may be added to a document.
#pragma once

#include <vector>

#include "seamster/core/diagnostics.h"
#include "seamster/pattern/document.h"

namespace seamster {

struct BoundaryPick {
  BoundaryPosition at = 0.0;  ///< segment index + curve parameter, in [0, n)
  Vec2 point = Vec2::Zero();
  double distance = 0.0;      ///< from the query point, mm
};

/// The outline position nearest to `p` (sampled per segment, then refined by golden-section search and Newton
/// steps in the best sample's neighbourhood, to rounding error on smooth segments).
BoundaryPick nearestBoundaryPosition(const Panel& panel, const Vec2& p);

/// Snaps a position to the nearest outline vertex when that vertex lies within `tolerance_mm` along the edge.
BoundaryPosition snapToVertex(const Panel& panel, BoundaryPosition at, double tolerance_mm);

/// The piece of outline from pick `start` to pick `end` as a seam side. With no `via` picks it goes the
/// shorter way round; otherwise it goes the way that passes every via pick. Walking against the outline's
/// direction gives a side with from/to swapped and direction Reverse, so the sewing order is start → end.
SeamSide boundaryPath(const Panel& panel, const std::string& panelName, BoundaryPosition start, BoundaryPosition end,
                      const std::vector<BoundaryPosition>& via = {});

/// The problems `seam` would have if added to `doc` (missing panel, empty side, overlap with another
/// seam): the validator's own checks, restricted to the new seam. Empty when it may be added.
Diagnostics checkNewSeam(const PatternDocument& doc, const Seam& seam);

/// Boundary points along a side in sewing order (start to end), `samples` + 1 of them, for drawing.
std::vector<Vec2> sidePolyline(const Panel& panel, const SeamSide& side, int samples = 64);

}  // namespace seamster
