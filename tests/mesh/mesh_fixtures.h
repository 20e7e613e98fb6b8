// Small patterns built in code for the mesh tests: straight-sided panels and the shipped examples.
#pragma once

#include <string>
#include <vector>

#include "seamster/io/pattern_json.h"
#include "seamster/pattern/document.h"

namespace seamster::test {

/// A panel whose outline is the closed polygon through `corners` (straight segments, counter-clockwise).
inline Panel polygonPanel(const std::string& name, const std::vector<Vec2>& corners) {
  Panel p;
  p.name = name;
  p.fabric = "cotton";
  for (std::size_t i = 0; i < corners.size(); ++i) p.outline.push_back(Bezier{{corners[i], corners[(i + 1) % corners.size()]}});
  return p;
}

inline PatternDocument documentWith(std::vector<Panel> panels, std::vector<Seam> seams = {}) {
  PatternDocument doc;
  Fabric cotton;
  cotton.name = "cotton";
  doc.fabrics.push_back(cotton);
  doc.panels = std::move(panels);
  doc.seams = std::move(seams);
  return doc;
}

inline Seam seam(const std::string& name, SeamKind kind, SeamSide a, SeamSide b) {
  Seam s;
  s.name = name;
  s.kind = kind;
  s.a = std::move(a);
  s.b = std::move(b);
  return s;
}

inline PatternDocument loadExample(const std::string& file) {
  PatternLoad load = loadPattern(std::string(SEAMSTER_PATTERNS) + "/" + file);
  return *load.document;
}

inline const std::vector<std::string>& exampleFiles() {
  static const std::vector<std::string> files{"rectangle_pair.json", "skirt_two_panel.json", "bodice_dart.json"};
  return files;
}

}  // namespace seamster::test
