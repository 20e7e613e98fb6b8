// Document edits as pure functions: known areas and lengths before and after, seams carried along when
// an outline changes, refusals that leave the document untouched.
#include <gtest/gtest.h>

#include <cmath>

#include "pattern/pattern_fixtures.h"
#include "seamster/io/pattern_json.h"
#include "seamster/pattern/edit.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/validation.h"

using namespace seamster;
using seamster::testing::rectanglePanel;
using seamster::testing::twoRectangles;

namespace {

// Where a seam side starts and ends in sewing order.
std::pair<Vec2, Vec2> sideEnds(const PatternDocument& doc, const SeamSide& side) {
  const Panel& p = *doc.findPanel(side.panel);
  const Vec2 a = boundaryPoint(p, side.from), b = boundaryPoint(p, side.to);
  return side.direction == SeamDirection::Forward ? std::pair{a, b} : std::pair{b, a};
}

void expectNear(const Vec2& a, const Vec2& b, double tol = 1e-9) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol) << "(" << a.transpose() << ") vs (" << b.transpose() << ")";
}

PatternDocument skirt() {
  PatternLoad load = loadPattern(std::string(SEAMSTER_PATTERNS) + "/skirt_two_panel.json");
  EXPECT_TRUE(load.document.has_value());
  return *load.document;
}

}  // namespace

TEST(Edit, AddAndRemovePanelTakeTheirSeamsAlong) {
  PatternDocument doc = twoRectangles();
  doc = apply(doc, AddPanel{rectanglePanel("pocket", 50, 50, Vec2(20, 20))});
  ASSERT_EQ(doc.panels.size(), 3u);
  EXPECT_THROW(apply(doc, AddPanel{rectanglePanel("left", 10, 10)}), EditRefused);
  const PatternDocument removed = apply(doc, RemovePanel{0});
  EXPECT_EQ(removed.panels.size(), 2u);
  EXPECT_TRUE(removed.seams.empty());  // the side seam referred to "left"
  EXPECT_FALSE(validateDocument(removed).hasErrors());
  EXPECT_THROW(apply(doc, RemovePanel{7}), EditRefused);
}

TEST(Edit, RigidMotionsKeepAreaLengthAndOrientation) {
  const PatternDocument doc = twoRectangles();
  const double area = panelArea(doc.panels[0]);
  EXPECT_NEAR(area, 100.0 * 200.0, 1e-9);

  const PatternDocument moved = apply(doc, MovePanel{0, Vec2(30, -40)});
  expectNear(moved.panels[0].outline[0].start(), Vec2(30, -40));
  const PatternDocument rotated = apply(doc, RotatePanel{0, Vec2(50, 100), 90.0});
  EXPECT_NEAR(panelArea(rotated.panels[0]), area, 1e-6);
  expectNear(rotated.panels[0].outline[0].start(), Vec2(150, 50), 1e-9);  // (0,0) about (50,100) by 90°

  const PatternDocument mirrored = apply(doc, MirrorPanel{0, Vec2(0, 0), Vec2(0, 1)});
  // Still counter-clockwise with the same area, so still a valid panel.
  EXPECT_NEAR(panelArea(mirrored.panels[0]), area, 1e-6);
  EXPECT_FALSE(validateDocument(mirrored).hasErrors());
  // The seam still joins the same (now mirrored) piece of edge, in the same sewing order.
  const auto [a0, a1] = sideEnds(doc, doc.seams[0].a);
  const auto [m0, m1] = sideEnds(mirrored, mirrored.seams[0].a);
  expectNear(m0, Vec2(-a0.x(), a0.y()));
  expectNear(m1, Vec2(-a1.x(), a1.y()));
  EXPECT_NEAR(boundaryLength(mirrored.panels[0], mirrored.seams[0].a), 200.0, 1e-9);
  // Mirroring twice is the identity.
  EXPECT_EQ(apply(mirrored, MirrorPanel{0, Vec2(0, 0), Vec2(0, 1)}), doc);
}

TEST(Edit, MovingAVertexMovesBothSegmentsThatMeetThere) {
  const PatternDocument doc = twoRectangles();
  const PatternDocument e = apply(doc, MoveControlPoint{0, 1, 1, Vec2(120, 210)});  // end of side 1
  expectNear(e.panels[0].outline[1].end(), Vec2(120, 210));
  expectNear(e.panels[0].outline[2].start(), Vec2(120, 210));
  const PatternDocument wrap = apply(doc, MoveControlPoint{0, 0, 0, Vec2(-5, -5)});  // start of side 0
  expectNear(wrap.panels[0].outline[3].end(), Vec2(-5, -5));
  EXPECT_FALSE(validateDocument(wrap).hasErrors());
  EXPECT_THROW(apply(doc, MoveControlPoint{0, 0, 2, Vec2::Zero()}), EditRefused);
}

TEST(Edit, InsertPointKeepsShapeAndSeamsOnTheSameEdge) {
  const PatternDocument doc = skirt();
  const Panel& front = doc.panels[0];
  for (int segment = 0; segment < static_cast<int>(front.outline.size()); ++segment) {
    SCOPED_TRACE(segment);
    const PatternDocument e = apply(doc, InsertPoint{0, segment, 0.3});
    ASSERT_EQ(e.panels[0].outline.size(), front.outline.size() + 1);
    EXPECT_NEAR(panelArea(e.panels[0]), panelArea(front), 1e-6);
    EXPECT_NEAR(outlineLength(e.panels[0]), outlineLength(front), 1e-6);
    EXPECT_FALSE(validateDocument(e).hasErrors());
    for (std::size_t s = 0; s < doc.seams.size(); ++s) {
      const auto [p0, p1] = sideEnds(doc, doc.seams[s].a);
      const auto [q0, q1] = sideEnds(e, e.seams[s].a);
      expectNear(p0, q0, 1e-9);
      expectNear(p1, q1, 1e-9);
      EXPECT_NEAR(boundaryLength(*e.findPanel(e.seams[s].a.panel), e.seams[s].a),
                  boundaryLength(*doc.findPanel(doc.seams[s].a.panel), doc.seams[s].a), 1e-6);
    }
  }
  EXPECT_THROW(apply(doc, InsertPoint{0, 0, 1.0}), EditRefused);
}

TEST(Edit, DeletingAnInsertedPointRestoresTheStraightSide) {
  const PatternDocument doc = twoRectangles();
  const PatternDocument inserted = apply(doc, InsertPoint{0, 1, 0.5});  // on the seam's edge
  const PatternDocument back = apply(inserted, DeletePoint{0, 2});
  EXPECT_EQ(back.panels[0], doc.panels[0]);
  EXPECT_EQ(back.seams, doc.seams);
  // Deleting vertex 0 wraps round the loop: the merged side becomes segment 0.
  const PatternDocument first = apply(apply(doc, InsertPoint{0, 3, 0.5}), DeletePoint{0, 0});
  ASSERT_EQ(first.panels[0].outline.size(), 4u);
  EXPECT_NEAR(panelArea(first.panels[0]), 100.0 * 200.0 - 0.5 * 100.0 * 100.0, 1e-6);
  EXPECT_FALSE(validateDocument(first).hasErrors());
  PatternDocument triangle;
  triangle.panels.push_back(Panel{"t", "", {Bezier{{Vec2(0, 0), Vec2(10, 0)}}, Bezier{{Vec2(10, 0), Vec2(0, 10)}},
                                            Bezier{{Vec2(0, 10), Vec2(0, 0)}}}, {}, {}, {}, {}});
  EXPECT_THROW(apply(triangle, DeletePoint{0, 1}), EditRefused);
}

TEST(Edit, DegreeIsRaisedExactlyOrMadeStraight) {
  const PatternDocument doc = skirt();
  const Bezier hem = doc.panels[0].outline[2];  // the cubic hem
  const PatternDocument raised = apply(doc, SetSegmentDegree{0, 2, 5});
  EXPECT_EQ(raised.panels[0].outline[2].degree(), 5);
  for (double u : {0.0, 0.2, 0.5, 0.9}) expectNear(evaluate(raised.panels[0].outline[2], u), evaluate(hem, u), 1e-9);
  const PatternDocument straight = apply(doc, SetSegmentDegree{0, 2, 1});
  EXPECT_EQ(straight.panels[0].outline[2].controls, (std::vector<Vec2>{hem.start(), hem.end()}));
  EXPECT_THROW(apply(doc, SetSegmentDegree{0, 2, 6}), EditRefused);
  EXPECT_THROW(apply(doc, SetSegmentDegree{0, 2, 2}), EditRefused);
}

TEST(Edit, OverlappingSeamIsRefusedAndTheDocumentUnchanged) {
  const PatternDocument doc = twoRectangles();
  const Seam overlapping{"again", SeamKind::Sewing, SeamSide{"left", 1.5, 2.5, SeamDirection::Forward},
                         SeamSide{"right", 0.0, 1.0, SeamDirection::Forward}};
  try {
    (void)apply(doc, AddSeam{overlapping});
    FAIL() << "an overlapping seam was accepted";
  } catch (const EditRefused& e) {
    EXPECT_NE(std::string(e.what()).find("overlaps"), std::string::npos) << e.what();
  }
  const Seam fine{"", SeamKind::Sewing, SeamSide{"left", 0.0, 1.0, SeamDirection::Forward},
                  SeamSide{"right", 0.0, 1.0, SeamDirection::Forward}};
  const PatternDocument added = apply(doc, AddSeam{fine});
  ASSERT_EQ(added.seams.size(), 2u);
  EXPECT_EQ(added.seams[1].name, "seam 1");
  EXPECT_THROW(apply(doc, AddSeam{Seam{"x", SeamKind::Sewing, SeamSide{"nowhere", 0, 1, SeamDirection::Forward},
                                       SeamSide{"right", 0, 1, SeamDirection::Forward}}}),
               EditRefused);
}

TEST(Edit, FlipKindAndRemoveSeam) {
  const PatternDocument doc = twoRectangles();
  const PatternDocument flipped = apply(doc, FlipSeam{0});
  EXPECT_EQ(flipped.seams[0].b.direction, SeamDirection::Forward);
  EXPECT_EQ(apply(flipped, FlipSeam{0}), doc);
  EXPECT_EQ(apply(doc, SetSeamKind{0, SeamKind::Attaching}).seams[0].kind, SeamKind::Attaching);
  EXPECT_THROW(apply(doc, SetSeamKind{0, SeamKind::Dart}), EditRefused);  // joins two panels
  EXPECT_TRUE(apply(doc, RemoveSeam{0}).seams.empty());
  EXPECT_THROW(apply(doc, RemoveSeam{1}), EditRefused);
}

TEST(Edit, RenamingAPanelRenamesItInSeams) {
  PatternDocument doc = twoRectangles();
  doc.fabrics.push_back(Fabric{"denim"});
  const PatternDocument e = apply(doc, SetPanelProperties{0, "front", "denim", GrainLine{Vec2(50, 10), Vec2(50, 190)}});
  EXPECT_EQ(e.panels[0].name, "front");
  EXPECT_EQ(e.panels[0].fabric, "denim");
  EXPECT_EQ(e.seams[0].a.panel, "front");
  EXPECT_FALSE(validateDocument(e).hasErrors());
  EXPECT_THROW(apply(doc, SetPanelProperties{0, "right", "", {}}), EditRefused);
  EXPECT_THROW(apply(doc, SetPanelProperties{0, "front", "silk", {}}), EditRefused);
}

TEST(Edit, InternalLinesMustStayInsideThePanel) {
  const PatternDocument doc = twoRectangles();
  const InternalLine fold{"fold", InternalLineKind::Fold, Bezier{{Vec2(50, 0), Vec2(50, 200)}}};
  const PatternDocument e = apply(doc, AddInternalLine{0, fold});
  ASSERT_EQ(e.panels[0].internalLines.size(), 1u);
  EXPECT_EQ(apply(e, RemoveInternalLine{0, 0}), doc);
  const InternalLine outside{"pocket", InternalLineKind::Placement, Bezier{{Vec2(50, 50), Vec2(130, 50)}}};
  EXPECT_THROW(apply(doc, AddInternalLine{0, outside}), EditRefused);
}

TEST(Edit, DartRemovesItsTriangleAndSewsEqualLegs) {
  const PatternDocument doc = twoRectangles();
  // A 40 mm wide, 80 mm deep dart in the middle of the bottom edge of "left".
  const PatternDocument e = apply(doc, AddDart{0, 0, 0.5, 40.0, 80.0});
  const Panel& p = e.panels[0];
  ASSERT_EQ(p.outline.size(), 7u);
  EXPECT_NEAR(panelArea(p), 100.0 * 200.0 - 0.5 * 40.0 * 80.0, 1e-6);
  expectNear(p.outline[1].end(), Vec2(50, 80));  // the tip
  ASSERT_EQ(e.seams.size(), 2u);
  const Seam& dart = e.seams[1];
  EXPECT_EQ(dart.kind, SeamKind::Dart);
  EXPECT_NEAR(boundaryLength(p, dart.a), std::hypot(20.0, 80.0), 1e-9);
  EXPECT_NEAR(seamMismatch(e, dart), 0.0, 1e-12);
  // The opening's ends are sewn together: side a starts where side b starts in sewing order.
  expectNear(sideEnds(e, dart.a).first, Vec2(30, 0));
  expectNear(sideEnds(e, dart.b).first, Vec2(70, 0));
  // The side seam moved with its edge (segment 1 → 4).
  EXPECT_EQ(e.seams[0].a.from, 4.0);
  EXPECT_EQ(e.seams[0].a.to, 5.0);
  EXPECT_FALSE(validateDocument(e).hasErrors());
  EXPECT_THROW(apply(doc, AddDart{0, 0, 0.5, 120.0, 80.0}), EditRefused);  // wider than the edge
  EXPECT_THROW(apply(doc, AddDart{0, 0, 0.5, 40.0, 400.0}), EditRefused);  // tip outside
  EXPECT_THROW(apply(doc, AddDart{0, 1, 0.5, 40.0, 50.0}), EditRefused);   // the side seam is there
}

TEST(Edit, EveryEditHasADescription) {
  EXPECT_EQ(describe(MovePanel{}), "Move panel");
  EXPECT_EQ(describe(SetSegmentDegree{0, 0, 3}), "Raise segment to degree 3");
  EXPECT_EQ(describe(SetSegmentDegree{0, 0, 1}), "Make segment straight");
}
