// Where a pointer position lands when snapping is on: onto a nearby point (outline vertices, i.e.
// segment ends; control points; block key points) if one is within the tolerance, else onto the
// nearest centimetre grid crossing. Plain geometry, no Qt, so the rules are testable on their own.
#pragma once

#include <vector>

#include "seamster/pattern/document.h"

namespace seamster::app {

struct SnapSettings {
  bool toGrid = true;
  bool toPoints = true;
  double gridStep_mm = 10.0;
  double tolerance_mm = 4.0;  ///< the window sets this from a pixel radius and the zoom
};

enum class SnapKind { None, Grid, Point };

struct Snap {
  Vec2 point = Vec2::Zero();
  SnapKind kind = SnapKind::None;
};

/// Snaps `p`; points win over the grid.
Snap snapPoint(const Vec2& p, const std::vector<Vec2>& targets, const SnapSettings& settings);

/// Every vertex and control point of every panel except `skipPanel` (-1 keeps all), the usual targets.
std::vector<Vec2> snapTargets(const PatternDocument& doc, int skipPanel = -1);

}  // namespace seamster::app
