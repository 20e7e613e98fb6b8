#include "hit_test.h"

#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/seam_pick.h"

namespace seamster::app {

int panelContaining(const PatternDocument& doc, const Vec2& p) {
  for (int i = static_cast<int>(doc.panels.size()) - 1; i >= 0; --i)
    if (pointInPolygon(p, outlinePolygon(doc.panels[static_cast<std::size_t>(i)], 0.2))) return i;
  return -1;
}

std::optional<HandleHit> handleNear(const PatternDocument& doc, const Vec2& p, double radius, int openPanel) {
  std::optional<HandleHit> best;
  double bestDistance = radius;
  for (int i = 0; i < static_cast<int>(doc.panels.size()); ++i) {
    const Panel& panel = doc.panels[static_cast<std::size_t>(i)];
    for (int s = 0; s < static_cast<int>(panel.outline.size()); ++s) {
      const Bezier& b = panel.outline[static_cast<std::size_t>(s)];
      // A vertex is the start of its segment; inner controls only on the panel being edited.
      const int last = i == openPanel ? b.degree() - 1 : 0;
      for (int k = 0; k <= last; ++k)
        if (const double d = (b.controls[static_cast<std::size_t>(k)] - p).norm(); d <= bestDistance) {
          // Prefer the open panel's handles when two coincide.
          if (best && d == bestDistance && best->panel == openPanel) continue;
          bestDistance = d;
          best = HandleHit{i, s, k};
        }
    }
  }
  return best;
}

std::optional<EdgeHit> edgeNear(const PatternDocument& doc, const Vec2& p, double radius) {
  std::optional<EdgeHit> best;
  double bestDistance = radius;
  for (int i = 0; i < static_cast<int>(doc.panels.size()); ++i) {
    const Panel& panel = doc.panels[static_cast<std::size_t>(i)];
    if (panel.outline.empty()) continue;
    const BoundaryPick pick = nearestBoundaryPosition(panel, p);
    if (pick.distance <= bestDistance) {
      bestDistance = pick.distance;
      best = EdgeHit{i, pick.at, pick.point};
    }
  }
  return best;
}

int seamNear(const PatternDocument& doc, const Vec2& p, double radius) {
  for (int i = 0; i < static_cast<int>(doc.seams.size()); ++i) {
    const Seam& seam = doc.seams[static_cast<std::size_t>(i)];
    for (const SeamSide* side : {&seam.a, &seam.b}) {
      const Panel* panel = doc.findPanel(side->panel);
      if (!panel || panel->outline.empty()) continue;
      const std::vector<Vec2> pts = sidePolyline(*panel, *side, 48);
      for (std::size_t k = 0; k + 1 < pts.size(); ++k)
        if (pointSegmentDistance(p, pts[k], pts[k + 1]) <= radius) return i;
    }
  }
  return -1;
}

}  // namespace seamster::app
