// Measuring drafted blocks the way a pattern maker checks them: lines across a panel at a height,
// lengths of the outline along a level line, and every seam's two sides.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "seamster/pattern/document.h"
#include "seamster/pattern/panel_geometry.h"

namespace seamster::test {

/// Width of a panel across the horizontal line y (leftmost to rightmost crossing of the outline).
inline double widthAt(const Panel& panel, double y) {
  const Polygon poly = outlinePolygon(panel, 0.001);
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % poly.size()];
    if ((a.y() - y) * (b.y() - y) > 0.0 || a.y() == b.y()) continue;
    const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return hi - lo;
}

/// Total length of the outline segments that lie on the line y = level (within 1e-6 mm): a waist line
/// without its darts.
inline double lengthAlongLevel(const Panel& panel, double level) {
  double total = 0.0;
  for (const Bezier& s : panel.outline) {
    const bool onLevel = std::all_of(s.controls.begin(), s.controls.end(),
                                     [&](const Vec2& c) { return std::abs(c.y() - level) < 1e-6; });
    if (onLevel) total += arcLength(s);
  }
  return total;
}

inline double highestY(const Panel& panel) {
  double top = -std::numeric_limits<double>::max();
  for (const Bezier& s : panel.outline)
    for (const Vec2& c : s.controls) top = std::max(top, c.y());
  return top;
}

inline const Seam* findSeam(const PatternDocument& doc, const std::string& name) {
  for (const Seam& s : doc.seams)
    if (s.name == name) return &s;
  return nullptr;
}

inline double sideLength(const PatternDocument& doc, const SeamSide& side) {
  return boundaryLength(*doc.findPanel(side.panel), side);
}

}  // namespace seamster::test
