#include "seamster/pattern/panel_geometry.h"

#include <cmath>

#include <Eigen/Geometry>

namespace seamster {

BoundaryPosition wrapPosition(BoundaryPosition at, int segmentCount) {
  const double n = static_cast<double>(segmentCount);
  double w = std::fmod(at, n);
  if (w < 0.0) w += n;
  return w >= n ? 0.0 : w;
}

namespace {

// Splits a position into (segment, parameter); a position exactly at the loop's end maps to (n-1, 1).
std::pair<int, double> locate(const Panel& panel, BoundaryPosition at, bool atEnd) {
  const int n = static_cast<int>(panel.outline.size());
  if (atEnd) {
    double w = std::fmod(at, static_cast<double>(n));
    if (w <= 0.0) w += n;
    const int seg = std::min(n - 1, static_cast<int>(std::ceil(w)) - 1);
    return {seg, w - seg};
  }
  const double w = wrapPosition(at, n);
  const int seg = std::min(n - 1, static_cast<int>(std::floor(w)));
  return {seg, w - seg};
}

}  // namespace

Vec2 boundaryPoint(const Panel& panel, BoundaryPosition at) {
  auto [seg, u] = locate(panel, at, false);
  return evaluate(panel.outline[static_cast<std::size_t>(seg)], u);
}

double boundaryLength(const Panel& panel, BoundaryPosition from, BoundaryPosition to) {
  const int n = static_cast<int>(panel.outline.size());
  if (n == 0) return 0.0;
  auto [s0, u0] = locate(panel, from, false);
  auto [s1, u1] = locate(panel, to, true);
  const auto seg = [&](int i) -> const Bezier& { return panel.outline[static_cast<std::size_t>(i)]; };
  if (s0 == s1 && u0 < u1) return arcLength(seg(s0), u0, u1);
  double sum = arcLength(seg(s0), u0, 1.0);
  for (int i = (s0 + 1) % n; i != s1; i = (i + 1) % n) sum += arcLength(seg(i));
  return sum + arcLength(seg(s1), 0.0, u1);
}

double boundaryLength(const Panel& panel, const SeamSide& side) { return boundaryLength(panel, side.from, side.to); }

double outlineLength(const Panel& panel) {
  double sum = 0.0;
  for (const Bezier& b : panel.outline) sum += arcLength(b);
  return sum;
}

Polygon outlinePolygon(const Panel& panel, double tolerance) {
  Polygon poly;
  for (const Bezier& b : panel.outline) {
    std::vector<Vec2> pts = flatten(b, tolerance);
    poly.insert(poly.end(), pts.begin(), pts.end() - 1);  // the end point starts the next segment
  }
  return poly;
}

double panelArea(const Panel& panel) {
  // Green's theorem: A = ½ ∮ (x dy − y dx). On a Bezier of degree ≤ 5 the integrand is a polynomial of
  // degree ≤ 9 in u, so 7-point Gauss–Legendre is exact.
  static constexpr double nodes[] = {-0.9491079123427585, -0.7415311855993945, -0.4058451513773972, 0.0,
                                     0.4058451513773972,  0.7415311855993945,  0.9491079123427585};
  static constexpr double weights[] = {0.1294849661688697, 0.2797053914892766, 0.3818300505051189,
                                       0.4179591836734694, 0.3818300505051189, 0.2797053914892766,
                                       0.1294849661688697};
  double twice = 0.0;
  for (const Bezier& b : panel.outline)
    for (int i = 0; i < 7; ++i) {
      const double u = 0.5 * (nodes[i] + 1.0);
      const Vec2 p = evaluate(b, u), d = derivative(b, u);
      twice += 0.5 * weights[i] * (p.x() * d.y() - p.y() * d.x());
    }
  return 0.5 * twice;
}

Mat3 rotationMatrix(const Placement& placement) {
  const Vec3 r = placement.rotation_deg * (M_PI / 180.0);
  return (Eigen::AngleAxisd(r.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(r.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(r.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 placePoint(const Placement& placement, const Vec2& p) {
  return rotationMatrix(placement) * Vec3(p.x(), p.y(), 0.0) + placement.translation_mm;
}

}  // namespace seamster
