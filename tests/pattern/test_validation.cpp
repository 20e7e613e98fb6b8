// Each validation rule on documents built in code (the file-level fixtures are tested in tests/io).
#include <gtest/gtest.h>

#include "seamster/pattern/validation.h"

using namespace seamster;

namespace {

Panel square(const std::string& name, double s = 100) {
  Panel p;
  p.name = name;
  p.outline = {Bezier{{Vec2(0, 0), Vec2(s, 0)}}, Bezier{{Vec2(s, 0), Vec2(s, s)}}, Bezier{{Vec2(s, s), Vec2(0, s)}},
               Bezier{{Vec2(0, s), Vec2(0, 0)}}};
  return p;
}

PatternDocument twoSquares() {
  PatternDocument d;
  d.panels = {square("a"), square("b")};
  d.seams.push_back({"s", SeamKind::Sewing, {"a", 1, 2, SeamDirection::Forward}, {"b", 3, 4, SeamDirection::Reverse}});
  return d;
}

bool hasError(const Diagnostics& ds, const std::string& location, const std::string& words) {
  for (const Diagnostic& d : ds.items())
    if (d.severity == Severity::Error && d.location == location && d.message.find(words) != std::string::npos)
      return true;
  return false;
}

}  // namespace

TEST(Validation, AValidDocumentHasNoProblems) { EXPECT_TRUE(validateDocument(twoSquares()).empty()); }

TEST(Validation, DuplicatePanelNames) {
  PatternDocument d = twoSquares();
  d.panels[1].name = "a";
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/1/name", "used twice"));
}

TEST(Validation, OpenLoopAndGaps) {
  PatternDocument d = twoSquares();
  d.panels[0].outline[3].controls[1] = Vec2(0, 3);
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/0/segments/3", "open loop"));
  d = twoSquares();
  d.panels[0].outline[1].controls[1] = Vec2(100, 90);
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/0/segments/1", "does not meet"));
}

TEST(Validation, DegenerateSegmentAndDegree) {
  PatternDocument d = twoSquares();
  d.panels[0].outline.insert(d.panels[0].outline.begin() + 1, Bezier{{Vec2(100, 0), Vec2(100, 0)}});
  d.seams.clear();
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/0/segments/1", "zero length"));
  d = twoSquares();
  d.panels[0].outline[0].controls = {Vec2(0, 0)};
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/0/segments/0", "degree 1 to 5"));
}

TEST(Validation, SelfIntersectionInsideOneCurvedSegment) {
  // A cubic that loops on itself.
  PatternDocument d = twoSquares();
  d.panels[0].outline[0].controls = {Vec2(0, 0), Vec2(150, -60), Vec2(-50, -60), Vec2(100, 0)};
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/0/segments/0", "intersects itself"));
}

TEST(Validation, ClockwiseAndEmptyPanels) {
  PatternDocument d = twoSquares();
  auto& o = d.panels[1].outline;
  std::reverse(o.begin(), o.end());
  for (Bezier& b : o) b = reversed(b);
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/1/segments", "clockwise"));
  d = twoSquares();
  d.panels[0].outline.clear();
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/0/segments", "no boundary segments"));
}

TEST(Validation, NonFiniteAndAbsurdNumbers) {
  PatternDocument d = twoSquares();
  d.panels[0].outline[0].controls[1].x() = std::nan("");
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/0/segments/0/controls/1", "not a finite number"));
  d = twoSquares();
  d.panels[0].placement.translation_mm.y() = 1e9;
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/0/placement/translation_mm", "absurdly far"));
  d = twoSquares();
  d.panels[0] = square("a", 20000);  // 20 m panel
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/0/segments", "absurd"));
}

TEST(Validation, SeamReferences) {
  PatternDocument d = twoSquares();
  d.seams[0].b.panel = "c";
  EXPECT_TRUE(hasError(validateDocument(d), "/seams/0/b/panel", "missing panel 'c'"));
  d = twoSquares();
  d.seams[0].a.to = 4.5;
  EXPECT_TRUE(hasError(validateDocument(d), "/seams/0/a/to", "not on panel 'a'"));
  d = twoSquares();
  d.seams[0].a.to = d.seams[0].a.from;
  EXPECT_TRUE(hasError(validateDocument(d), "/seams/0/a", "empty"));
}

TEST(Validation, OverlappingSeamsOnOneEdge) {
  PatternDocument d = twoSquares();
  d.seams.push_back({"t", SeamKind::Sewing, {"a", 1.5, 3, SeamDirection::Forward}, {"b", 0, 1, SeamDirection::Forward}});
  EXPECT_TRUE(hasError(validateDocument(d), "/seams/1/a", "overlaps seam 's' side a"));
  // Touching at one point is fine (seams meet at a corner).
  d.seams[1].a = {"a", 2, 3, SeamDirection::Forward};
  d.seams[1].b = {"b", 0, 1, SeamDirection::Forward};
  EXPECT_FALSE(validateDocument(d).hasErrors());
  // Wrapping ranges overlap too.
  d.seams[1].a = {"a", 3.5, 1.2, SeamDirection::Forward};
  EXPECT_TRUE(hasError(validateDocument(d), "/seams/1/a", "overlaps"));
}

TEST(Validation, LengthMismatchWarnsButPasses) {
  PatternDocument d = twoSquares();
  d.seams[0].b.from = 3.5;  // 50 mm against 100 mm
  const Diagnostics ds = validateDocument(d);
  EXPECT_FALSE(ds.hasErrors());
  ASSERT_EQ(ds.items().size(), 1u);
  EXPECT_EQ(ds.items()[0].severity, Severity::Warning);
  EXPECT_NEAR(seamMismatch(d, d.seams[0]), 0.5, 1e-9);
}

TEST(Validation, DartsStayOnOnePanel) {
  PatternDocument d = twoSquares();
  d.seams[0].kind = SeamKind::Dart;
  EXPECT_TRUE(hasError(validateDocument(d), "/seams/0/kind", "one panel"));
}

TEST(Validation, JunctionsNeedThreePoints) {
  PatternDocument d = twoSquares();
  d.junctions.push_back({"j", {{"a", 0}, {"b", 1}}});
  EXPECT_TRUE(hasError(validateDocument(d), "/junctions/0/points", "three or more"));
  d.junctions[0].points.push_back({"x", 0});
  EXPECT_TRUE(hasError(validateDocument(d), "/junctions/0/points/2/panel", "missing panel 'x'"));
}

TEST(Validation, FabricsAndReferences) {
  PatternDocument d = twoSquares();
  d.panels[0].fabric = "silk";
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/0/fabric", "not defined"));
  d.fabrics.push_back({});
  d.fabrics[0].name = "silk";
  d.fabrics[0].thickness_mm = 0.0;
  EXPECT_TRUE(hasError(validateDocument(d), "/fabrics/0/thickness_mm", "plausible range"));
}

TEST(Validation, InternalLinesStayInside) {
  PatternDocument d = twoSquares();
  d.panels[0].internalLines.push_back({"fold", InternalLineKind::Fold, Bezier{{Vec2(50, 10), Vec2(50, 150)}}});
  EXPECT_TRUE(hasError(validateDocument(d), "/panels/0/internal_lines/0", "leaves the panel"));
}
