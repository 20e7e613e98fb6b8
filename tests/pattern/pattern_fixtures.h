// Small documents with known answers for the pattern module's tests.
#pragma once

#include "seamster/pattern/document.h"

namespace seamster::testing {

/// A counter-clockwise axis-aligned rectangle with straight sides, lower-left corner at `origin`.
inline Panel rectanglePanel(const std::string& name, double w, double h, Vec2 origin = Vec2::Zero()) {
  Panel p;
  p.name = name;
  const Vec2 c[4] = {origin, origin + Vec2(w, 0), origin + Vec2(w, h), origin + Vec2(0, h)};
  for (int i = 0; i < 4; ++i) p.outline.push_back(Bezier{{c[i], c[(i + 1) % 4]}});
  return p;
}

/// Two 100 × 200 mm rectangles side by side, sewn along their facing long sides.
inline PatternDocument twoRectangles() {
  PatternDocument doc;
  doc.panels = {rectanglePanel("left", 100, 200), rectanglePanel("right", 100, 200, Vec2(150, 0))};
  doc.seams.push_back(Seam{"side", SeamKind::Sewing, SeamSide{"left", 1.0, 2.0, SeamDirection::Forward},
                           SeamSide{"right", 3.0, 4.0, SeamDirection::Reverse}});
  return doc;
}

}  // namespace seamster::testing
