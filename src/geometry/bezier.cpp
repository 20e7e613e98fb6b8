#include "seamster/geometry/bezier.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace seamster {

namespace {

// de Casteljau on a copy; works for any degree and never divides.
Vec2 deCasteljau(std::vector<Vec2> pts, double u) {
  for (std::size_t level = pts.size() - 1; level > 0; --level)
    for (std::size_t i = 0; i < level; ++i) pts[i] = (1.0 - u) * pts[i] + u * pts[i + 1];
  return pts[0];
}

// Control points of the hodograph (the derivative curve, one degree lower).
std::vector<Vec2> hodograph(const std::vector<Vec2>& pts) {
  const double n = static_cast<double>(pts.size() - 1);
  std::vector<Vec2> d;
  d.reserve(pts.size() - 1);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) d.push_back(n * (pts[i + 1] - pts[i]));
  return d;
}

// 7-point Gauss–Legendre nodes and weights on [-1, 1]: exact for polynomials up to degree 13.
constexpr std::array<double, 7> kGaussNodes = {-0.9491079123427585, -0.7415311855993945, -0.4058451513773972, 0.0,
                                               0.4058451513773972,  0.7415311855993945,  0.9491079123427585};
constexpr std::array<double, 7> kGaussWeights = {0.1294849661688697, 0.2797053914892766, 0.3818300505051189,
                                                 0.4179591836734694, 0.3818300505051189, 0.2797053914892766,
                                                 0.1294849661688697};

double gaussSpeed(const std::vector<Vec2>& hodo, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (std::size_t i = 0; i < kGaussNodes.size(); ++i)
    sum += kGaussWeights[i] * deCasteljau(hodo, mid + half * kGaussNodes[i]).norm();
  return sum * half;
}

// Adaptive refinement: accept an interval when its estimate agrees with the sum over its halves.
double adaptiveLength(const std::vector<Vec2>& hodo, double a, double b, double whole, double absTol, int depth) {
  const double m = 0.5 * (a + b);
  const double left = gaussSpeed(hodo, a, m), right = gaussSpeed(hodo, m, b);
  if (depth >= 40 || std::abs(left + right - whole) <= absTol) return left + right;
  return adaptiveLength(hodo, a, m, left, 0.5 * absTol, depth + 1) +
         adaptiveLength(hodo, m, b, right, 0.5 * absTol, depth + 1);
}

}  // namespace

Vec2 evaluate(const Bezier& curve, double u) { return deCasteljau(curve.controls, u); }

Vec2 derivative(const Bezier& curve, double u) {
  if (curve.controls.size() < 2) return Vec2::Zero();
  return deCasteljau(hodograph(curve.controls), u);
}

Vec2 secondDerivative(const Bezier& curve, double u) {
  if (curve.controls.size() < 3) return Vec2::Zero();
  return deCasteljau(hodograph(hodograph(curve.controls)), u);
}

std::pair<Bezier, Bezier> split(const Bezier& curve, double u) {
  std::vector<Vec2> pts = curve.controls;
  const std::size_t n = pts.size();
  Bezier left, right;
  left.controls.resize(n);
  right.controls.resize(n);
  // Row k of the de Casteljau triangle gives the k-th control of the left piece (first entry) and of the
  // right piece (last entry).
  for (std::size_t k = 0; k < n; ++k) {
    left.controls[k] = pts[0];
    right.controls[n - 1 - k] = pts[n - 1 - k];
    for (std::size_t i = 0; i + 1 < n - k; ++i) pts[i] = (1.0 - u) * pts[i] + u * pts[i + 1];
  }
  return {left, right};
}

Bezier subCurve(const Bezier& curve, double u0, double u1) {
  assert(u0 <= u1);
  if (u1 <= 0.0) return split(curve, 0.0).first;
  Bezier head = u1 >= 1.0 ? curve : split(curve, u1).first;
  if (u0 <= 0.0) return head;
  return split(head, u0 / u1).second;
}

Bezier elevateDegree(const Bezier& curve) {
  const std::size_t n = curve.controls.size() - 1;  // current degree
  Bezier out;
  out.controls.resize(n + 2);
  out.controls.front() = curve.controls.front();
  out.controls.back() = curve.controls.back();
  for (std::size_t i = 1; i <= n; ++i) {
    const double a = static_cast<double>(i) / static_cast<double>(n + 1);
    out.controls[i] = a * curve.controls[i - 1] + (1.0 - a) * curve.controls[i];
  }
  return out;
}

Bezier reversed(const Bezier& curve) {
  Bezier out = curve;
  std::reverse(out.controls.begin(), out.controls.end());
  return out;
}

double arcLength(const Bezier& curve, double u0, double u1, double relTol) {
  if (curve.controls.size() < 2 || u1 <= u0) return 0.0;
  const std::vector<Vec2> hodo = hodograph(curve.controls);
  const double coarse = gaussSpeed(hodo, u0, u1);
  // Control-polygon length bounds the curve length from above; it gives a scale when `coarse` is ~0.
  double scale = coarse;
  for (std::size_t i = 0; i + 1 < curve.controls.size(); ++i)
    scale = std::max(scale, (curve.controls[i + 1] - curve.controls[i]).norm() * 1e-3);
  return adaptiveLength(hodo, u0, u1, coarse, relTol * scale, 0);
}

double parameterAtLength(const Bezier& curve, double s, double totalLength) {
  if (s <= 0.0) return 0.0;
  if (s >= totalLength) return 1.0;
  double lo = 0.0, hi = 1.0, u = s / totalLength;
  for (int iter = 0; iter < 60; ++iter) {
    const double f = arcLength(curve, 0.0, u, 1e-12) - s;
    if (std::abs(f) <= 1e-10 * std::max(1.0, totalLength)) break;
    (f > 0.0 ? hi : lo) = u;
    const double speed = derivative(curve, u).norm();
    double next = speed > 0.0 ? u - f / speed : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect instead
    u = next;
  }
  return u;
}

std::vector<double> parametersByArcLength(const Bezier& curve, int n) {
  assert(n >= 1);
  const double total = arcLength(curve);
  std::vector<double> us(static_cast<std::size_t>(n) + 1);
  us.front() = 0.0;
  us.back() = 1.0;
  for (int i = 1; i < n; ++i)
    us[static_cast<std::size_t>(i)] = parameterAtLength(curve, total * i / n, total);
  return us;
}

std::vector<Vec2> flatten(const Bezier& curve, double tolerance) {
  // A curve is flat enough when every inner control point lies within `tolerance` of the chord: the
  // curve lies in the control polygon's convex hull, so it then lies within tolerance too.
  std::vector<Vec2> out{curve.start()};
  std::vector<Bezier> stack{curve};
  while (!stack.empty()) {
    Bezier c = std::move(stack.back());
    stack.pop_back();
    const Vec2 chord = c.end() - c.start();
    const double len = chord.norm();
    double deviation = 0.0;
    for (std::size_t i = 1; i + 1 < c.controls.size(); ++i) {
      const Vec2 d = c.controls[i] - c.start();
      const double dist = len > 0.0 ? std::abs(chord.x() * d.y() - chord.y() * d.x()) / len : d.norm();
      deviation = std::max(deviation, dist);
    }
    if (deviation <= tolerance || stack.size() > 64) {
      out.push_back(c.end());
    } else {
      auto [l, r] = split(c, 0.5);
      stack.push_back(std::move(r));  // process left first: the stack pops it next
      stack.push_back(std::move(l));
    }
  }
  return out;
}

}  // namespace seamster
