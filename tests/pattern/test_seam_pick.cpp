// Seam picking: nearest boundary positions with known answers, the shorter or the asked-for way round,
// sewing order from the first pick to the last, and the validator's refusals for new seams.
#include <gtest/gtest.h>

#include <cmath>

#include "pattern/pattern_fixtures.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/seam_pick.h"

using namespace seamster;
using seamster::testing::rectanglePanel;
using seamster::testing::twoRectangles;

TEST(SeamPick, NearestPositionOnStraightSidesIsTheFootOfThePerpendicular) {
  const Panel p = rectanglePanel("r", 100, 200);
  const BoundaryPick bottom = nearestBoundaryPosition(p, Vec2(25, -10));
  EXPECT_NEAR(bottom.at, 0.25, 1e-9);
  EXPECT_NEAR(bottom.distance, 10.0, 1e-9);
  const BoundaryPick right = nearestBoundaryPosition(p, Vec2(103, 150));
  EXPECT_NEAR(right.at, 1.75, 1e-9);
  const BoundaryPick corner = nearestBoundaryPosition(p, Vec2(-5, -5));
  EXPECT_NEAR(corner.at, 0.0, 1e-9);
  EXPECT_NEAR(corner.distance, std::sqrt(50.0), 1e-9);
}

TEST(SeamPick, NearestPositionOnACurveMatchesTheCircle) {
  // A quarter circle by its cubic approximation (k = 0.5523), queried from the centre's far side:
  // the nearest point lies on the ray from the centre through the query point.
  const double k = 0.5522847498 * 100.0;
  Panel p;
  p.name = "q";
  p.outline = {Bezier{{Vec2(100, 0), Vec2(100, k), Vec2(k, 100), Vec2(0, 100)}}, Bezier{{Vec2(0, 100), Vec2(0, 0)}},
               Bezier{{Vec2(0, 0), Vec2(100, 0)}}};
  const Vec2 q(150 * std::cos(0.6), 150 * std::sin(0.6));
  const BoundaryPick pick = nearestBoundaryPosition(p, q);
  EXPECT_LT(pick.at, 1.0);
  const double angle = std::atan2(pick.point.y(), pick.point.x());
  EXPECT_NEAR(angle, 0.6, 1e-3);  // the cubic deviates from the circle by 0.03 %
  EXPECT_NEAR(pick.distance, 50.0, 0.05);
}

TEST(SeamPick, SnapsToAVertexWithinTolerance) {
  const Panel p = rectanglePanel("r", 100, 200);
  EXPECT_EQ(snapToVertex(p, 0.97, 5.0), 1.0);
  EXPECT_EQ(snapToVertex(p, 3.99, 5.0), 0.0);  // 2 mm before the loop closes
  EXPECT_NEAR(snapToVertex(p, 0.9, 5.0), 0.9, 1e-12);
}

TEST(SeamPick, PathGoesTheShorterWayUnlessAViaPickSaysOtherwise) {
  const Panel p = rectanglePanel("r", 100, 200);
  // From the middle of the bottom to the middle of the right side: forward is 50 + 100 = 150 mm.
  const SeamSide shortWay = boundaryPath(p, "r", 0.5, 1.5);
  EXPECT_EQ(shortWay.direction, SeamDirection::Forward);
  EXPECT_NEAR(boundaryLength(p, shortWay), 150.0, 1e-9);
  // Through the left side instead: the long way round, 450 mm, walked against the outline.
  const SeamSide longWay = boundaryPath(p, "r", 0.5, 1.5, {3.5});
  EXPECT_EQ(longWay.direction, SeamDirection::Reverse);
  EXPECT_NEAR(boundaryLength(p, longWay), 450.0, 1e-9);
  // Sewing order runs from the first pick to the last either way.
  const std::vector<Vec2> pts = sidePolyline(p, longWay);
  EXPECT_NEAR((pts.front() - Vec2(50, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((pts.back() - Vec2(100, 100)).norm(), 0.0, 1e-9);
  // The polyline keeps the corners it passes.
  int corners = 0;
  for (const Vec2& q : pts)
    for (const Vec2& c : {Vec2(0, 0), Vec2(0, 200), Vec2(100, 200)}) corners += (q - c).norm() < 1e-9;
  EXPECT_EQ(corners, 3);
  // Ending at the loop's start reads as position n.
  EXPECT_EQ(boundaryPath(p, "r", 3.5, 0.0).to, 4.0);
}

TEST(SeamPick, NewSeamChecksAreTheValidatorsRestrictedToTheNewSeam) {
  const PatternDocument doc = twoRectangles();
  const Seam ok{"hem", SeamKind::Sewing, SeamSide{"left", 0, 1, SeamDirection::Forward},
                SeamSide{"right", 0, 1, SeamDirection::Reverse}};
  EXPECT_TRUE(checkNewSeam(doc, ok).empty());
  const Seam overlap{"hem", SeamKind::Sewing, SeamSide{"left", 0.5, 1.5, SeamDirection::Forward},
                     SeamSide{"right", 0, 1, SeamDirection::Reverse}};
  const Diagnostics d = checkNewSeam(doc, overlap);
  ASSERT_TRUE(d.hasErrors());
  EXPECT_EQ(d.items().front().location, "/seams/1/a");
  const Seam empty{"e", SeamKind::Sewing, SeamSide{"left", 0.5, 0.5, SeamDirection::Forward},
                   SeamSide{"right", 0, 1, SeamDirection::Reverse}};
  EXPECT_TRUE(checkNewSeam(doc, empty).hasErrors());
}
