// Polygon predicates with known answers.
#include <gtest/gtest.h>

#include "seamster/geometry/polygon.h"

using namespace seamster;

TEST(Polygon, AreaOrientationPerimeter) {
  const Polygon square = {Vec2(0, 0), Vec2(10, 0), Vec2(10, 10), Vec2(0, 10)};
  EXPECT_DOUBLE_EQ(signedArea(square), 100.0);
  EXPECT_TRUE(isCounterClockwise(square));
  EXPECT_DOUBLE_EQ(perimeter(square), 40.0);
  const Polygon cw(square.rbegin(), square.rend());
  EXPECT_DOUBLE_EQ(signedArea(cw), -100.0);
  EXPECT_FALSE(isCounterClockwise(cw));
}

TEST(Polygon, PointInPolygonIncludingBoundary) {
  const Polygon l = {Vec2(0, 0), Vec2(20, 0), Vec2(20, 10), Vec2(10, 10), Vec2(10, 20), Vec2(0, 20)};
  EXPECT_TRUE(pointInPolygon(Vec2(5, 5), l));
  EXPECT_TRUE(pointInPolygon(Vec2(5, 15), l));
  EXPECT_FALSE(pointInPolygon(Vec2(15, 15), l));
  EXPECT_TRUE(pointInPolygon(Vec2(20, 5), l));  // on an edge
  EXPECT_FALSE(pointInPolygon(Vec2(-1, 5), l));
}

TEST(Polygon, SegmentsIntersectIncludingTouching) {
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(10, 10), Vec2(0, 10), Vec2(10, 0)));
  EXPECT_FALSE(segmentsIntersect(Vec2(0, 0), Vec2(10, 0), Vec2(0, 1), Vec2(10, 1)));
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(10, 0), Vec2(10, 0), Vec2(10, 5)));  // touching end
  EXPECT_TRUE(segmentsIntersect(Vec2(0, 0), Vec2(10, 0), Vec2(5, 0), Vec2(15, 0)));   // collinear overlap
  EXPECT_NEAR(pointSegmentDistance(Vec2(5, 3), Vec2(0, 0), Vec2(10, 0)), 3.0, 1e-15);
  EXPECT_NEAR(pointSegmentDistance(Vec2(13, 4), Vec2(0, 0), Vec2(10, 0)), 5.0, 1e-15);
}

TEST(Polygon, SelfIntersectionFindsTheBowTie) {
  const Polygon simple = {Vec2(0, 0), Vec2(10, 0), Vec2(10, 10), Vec2(0, 10)};
  EXPECT_TRUE(selfIntersections(simple).empty());
  const Polygon bowtie = {Vec2(0, 0), Vec2(10, 10), Vec2(10, 0), Vec2(0, 10)};
  const auto hits = selfIntersections(bowtie);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0], std::make_pair(0, 2));
  // An edge folding back over its neighbour is caught too.
  const Polygon spike = {Vec2(0, 0), Vec2(10, 0), Vec2(10, 10), Vec2(10, 5), Vec2(0, 10)};
  EXPECT_FALSE(selfIntersections(spike).empty());
}
