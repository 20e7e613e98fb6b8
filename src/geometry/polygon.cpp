#include "seamster/geometry/polygon.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace seamster {

double orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

double signedArea(const Polygon& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Vec2& p = polygon[i];
    const Vec2& q = polygon[(i + 1) % n];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

bool isCounterClockwise(const Polygon& polygon) { return signedArea(polygon) > 0.0; }

double perimeter(const Polygon& polygon) {
  double sum = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) sum += (polygon[(i + 1) % n] - polygon[i]).norm();
  return sum;
}

double polylineLength(const std::vector<Vec2>& polyline) {
  double sum = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) sum += (polyline[i] - polyline[i - 1]).norm();
  return sum;
}

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

namespace {

bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

int sign(double v) { return (v > 0.0) - (v < 0.0); }

}  // namespace

bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int d1 = sign(orient2d(c, d, a)), d2 = sign(orient2d(c, d, b));
  const int d3 = sign(orient2d(a, b, c)), d4 = sign(orient2d(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && onSegment(c, d, a)) || (d2 == 0 && onSegment(c, d, b)) || (d3 == 0 && onSegment(a, b, c)) ||
         (d4 == 0 && onSegment(a, b, d));
}

bool pointInPolygon(const Vec2& p, const Polygon& polygon) {
  int winding = 0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    if (pointSegmentDistance(p, a, b) == 0.0) return true;
    if (a.y() <= p.y()) {
      if (b.y() > p.y() && orient2d(a, b, p) > 0.0) ++winding;
    } else if (b.y() <= p.y() && orient2d(a, b, p) < 0.0) {
      --winding;
    }
  }
  return winding != 0;
}

std::vector<std::pair<int, int>> selfIntersections(const Polygon& polygon, std::size_t maxReports) {
  const int n = static_cast<int>(polygon.size());
  std::vector<std::pair<int, int>> hits;
  if (n < 3) return hits;
  auto minX = [&](int e) { return std::min(polygon[e].x(), polygon[(e + 1) % n].x()); };
  auto maxX = [&](int e) { return std::max(polygon[e].x(), polygon[(e + 1) % n].x()); };
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return minX(a) < minX(b); });

  std::vector<int> active;
  for (int e : order) {
    const double x = minX(e);
    std::erase_if(active, [&](int f) { return maxX(f) < x; });
    const Vec2& a = polygon[e];
    const Vec2& b = polygon[(e + 1) % n];
    for (int f : active) {
      const int i = std::min(e, f), j = std::max(e, f);
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      const Vec2& c = polygon[f];
      const Vec2& d = polygon[(f + 1) % n];
      bool crossing;
      if (adjacent) {
        // Adjacent edges share a vertex; they only intersect if they fold back onto each other.
        const Vec2& shared = j == i + 1 ? polygon[j] : polygon[0];
        const Vec2& p = (a == shared) ? b : a;
        const Vec2& q = (c == shared) ? d : c;
        crossing = orient2d(shared, p, q) == 0.0 && (p - shared).dot(q - shared) > 0.0;
      } else {
        crossing = segmentsIntersect(a, b, c, d);
      }
      if (crossing) {
        hits.emplace_back(i, j);
        if (hits.size() >= maxReports) return hits;
      }
    }
    active.push_back(e);
  }
  std::sort(hits.begin(), hits.end());
  return hits;
}

}  // namespace seamster
