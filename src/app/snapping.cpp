#include "snapping.h"

#include <cmath>

namespace seamster::app {

Snap snapPoint(const Vec2& p, const std::vector<Vec2>& targets, const SnapSettings& settings) {
  if (settings.toPoints) {
    double best = settings.tolerance_mm;
    const Vec2* nearest = nullptr;
    for (const Vec2& t : targets)
      if (const double d = (t - p).norm(); d <= best) {
        best = d;
        nearest = &t;
      }
    if (nearest) return {*nearest, SnapKind::Point};
  }
  if (settings.toGrid && settings.gridStep_mm > 0.0) {
    const double g = settings.gridStep_mm;
    return {Vec2(std::round(p.x() / g) * g, std::round(p.y() / g) * g), SnapKind::Grid};
  }
  return {p, SnapKind::None};
}

std::vector<Vec2> snapTargets(const PatternDocument& doc, int skipPanel) {
  std::vector<Vec2> targets;
  for (std::size_t i = 0; i < doc.panels.size(); ++i) {
    if (static_cast<int>(i) == skipPanel) continue;
    for (const Bezier& b : doc.panels[i].outline) targets.insert(targets.end(), b.controls.begin(), b.controls.end() - 1);
  }
  return targets;
}

}  // namespace seamster::app
