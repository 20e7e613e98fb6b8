// Point, segment and polygon predicates in the plane. A polygon is a closed loop of vertices (the last
// vertex joins the first implicitly); positive signed area means counter-clockwise.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "seamster/core/types.h"

namespace seamster {

using Polygon = std::vector<Vec2>;

/// Twice the signed area of triangle (a, b, c): > 0 when counter-clockwise.
double orient2d(const Vec2& a, const Vec2& b, const Vec2& c);
/// Signed area by the shoelace formula (> 0 counter-clockwise).
double signedArea(const Polygon& polygon);
bool isCounterClockwise(const Polygon& polygon);
double perimeter(const Polygon& polygon);
/// Length of an open polyline.
double polylineLength(const std::vector<Vec2>& polyline);

/// Distance from p to segment [a, b].
double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);
/// True when segments [a, b] and [c, d] share at least one point (touching counts).
bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
/// Inside test by winding number; points on the boundary count as inside.
bool pointInPolygon(const Vec2& p, const Polygon& polygon);

/// Pairs (i, j), i < j, of non-adjacent polygon edges that intersect; edge i joins vertex i to i+1.
/// Adjacent edges that overlap (fold back on each other) are reported too. Sweep over x: O(n log n + k).
std::vector<std::pair<int, int>> selfIntersections(const Polygon& polygon, std::size_t maxReports = 16);

}  // namespace seamster
