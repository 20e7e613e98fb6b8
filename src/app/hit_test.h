// What lies under the pointer, in pattern space (mm): a control point, a segment, a panel, a seam.
// No Qt: the select and seam tools ask, the tests can too.
#pragma once

#include <optional>

#include "seamster/pattern/document.h"

namespace seamster::app {

struct HandleHit {
  int panel = -1, segment = -1, control = -1;
};

/// Topmost panel whose outline contains `p` (later panels are drawn on top), or -1.
int panelContaining(const PatternDocument& doc, const Vec2& p);
/// The nearest handle within `radius`: vertices of every panel, inner control points of `openPanel` only.
std::optional<HandleHit> handleNear(const PatternDocument& doc, const Vec2& p, double radius, int openPanel);
/// The panel and boundary position nearest to `p` if within `radius`.
struct EdgeHit {
  int panel = -1;
  BoundaryPosition at = 0.0;
  Vec2 point = Vec2::Zero();
};
std::optional<EdgeHit> edgeNear(const PatternDocument& doc, const Vec2& p, double radius);
/// The seam with a side passing within `radius` of `p`, or -1.
int seamNear(const PatternDocument& doc, const Vec2& p, double radius);

}  // namespace seamster::app
