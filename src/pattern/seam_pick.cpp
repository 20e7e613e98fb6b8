#include "seamster/pattern/seam_pick.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/validation.h"

namespace seamster {

namespace {

constexpr int kSamplesPerSegment = 48;

double distanceAt(const Bezier& b, double u, const Vec2& p) { return (evaluate(b, u) - p).norm(); }

// Golden-section search of the distance on [lo, hi]; the distance is unimodal there once the bracket is
// one sample interval either side of the best sample.
double refine(const Bezier& b, double lo, double hi, const Vec2& p) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  const double bracketLo = lo, bracketHi = hi;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = distanceAt(b, x1, p), f2 = distanceAt(b, x2, p);
  for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = distanceAt(b, x1, p);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = distanceAt(b, x2, p);
    }
  }
  // The distance is flat at its minimum, so bracketing alone stops at about √ε; Newton on the
  // orthogonality condition (P(u) − p)·P'(u) = 0 finishes to full precision.
  double u = 0.5 * (lo + hi);
  for (int it = 0; it < 4; ++it) {
    const Vec2 r = evaluate(b, u) - p, d1 = derivative(b, u);
    const double slope = d1.squaredNorm() + r.dot(secondDerivative(b, u));
    if (slope <= 0.0) break;
    u = std::clamp(u - r.dot(d1) / slope, bracketLo, bracketHi);
  }
  return u;
}

// Offset of x after `start` going forward round a loop of n positions, in [0, n).
double forwardOffset(double start, double x, int n) { return wrapPosition(x - start, n); }

}  // namespace

BoundaryPick nearestBoundaryPosition(const Panel& panel, const Vec2& p) {
  BoundaryPick best;
  best.distance = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(panel.outline.size());
  for (int s = 0; s < n; ++s) {
    const Bezier& b = panel.outline[static_cast<std::size_t>(s)];
    int bestK = 0;
    double bestD = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= kSamplesPerSegment; ++k) {
      const double d = distanceAt(b, static_cast<double>(k) / kSamplesPerSegment, p);
      if (d < bestD) {
        bestD = d;
        bestK = k;
      }
    }
    const double h = 1.0 / kSamplesPerSegment;
    const double u0 = bestK * h;
    double u = refine(b, std::max(0.0, u0 - h), std::min(1.0, u0 + h), p);
    for (double end : {0.0, 1.0})  // the search cannot land exactly on a bracket end
      if (distanceAt(b, end, p) < distanceAt(b, u, p)) u = end;
    const double d = distanceAt(b, u, p);
    if (d < best.distance) best = {wrapPosition(s + u, n), evaluate(b, u), d};
  }
  return best;
}

BoundaryPosition snapToVertex(const Panel& panel, BoundaryPosition at, double tolerance_mm) {
  const int n = static_cast<int>(panel.outline.size());
  const double w = wrapPosition(at, n);
  const int s = std::min(n - 1, static_cast<int>(std::floor(w)));
  const double u = w - s;
  const Bezier& b = panel.outline[static_cast<std::size_t>(s)];
  const double before = arcLength(b, 0.0, u), after = arcLength(b, u, 1.0);
  if (before <= after && before <= tolerance_mm) return s;
  if (after < before && after <= tolerance_mm) return wrapPosition(s + 1.0, n);
  return w;
}

SeamSide boundaryPath(const Panel& panel, const std::string& panelName, BoundaryPosition start, BoundaryPosition end,
                      const std::vector<BoundaryPosition>& via) {
  const int n = static_cast<int>(panel.outline.size());
  start = wrapPosition(start, n);
  end = wrapPosition(end, n);
  const double span = forwardOffset(start, end, n);
  bool forward;
  if (via.empty()) {
    forward = boundaryLength(panel, start, end) <= boundaryLength(panel, end, start);
  } else {
    int inside = 0;
    for (BoundaryPosition v : via)
      if (forwardOffset(start, v, n) < span) ++inside;
    forward = 2 * inside >= static_cast<int>(via.size());
  }
  // A side ending at the loop's start is written as position n, so that from < to reads naturally.
  const auto asEnd = [n](double x) { return x == 0.0 ? static_cast<double>(n) : x; };
  if (forward) return SeamSide{panelName, start, asEnd(end), SeamDirection::Forward};
  return SeamSide{panelName, end, asEnd(start), SeamDirection::Reverse};
}

Diagnostics checkNewSeam(const PatternDocument& doc, const Seam& seam) {
  PatternDocument trial = doc;
  trial.seams.push_back(seam);
  const std::string at = "/seams/" + std::to_string(trial.seams.size() - 1);
  Diagnostics problems;
  const Diagnostics all = validateDocument(trial);
  for (const Diagnostic& d : all.items()) {
    const bool aboutNewSeam = d.location.rfind(at, 0) == 0 && (d.location.size() == at.size() || d.location[at.size()] == '/');
    if (d.severity == Severity::Error && aboutNewSeam) problems.error(d.location, d.message);
  }
  return problems;
}

std::vector<Vec2> sidePolyline(const Panel& panel, const SeamSide& side, int samples) {
  const int n = static_cast<int>(panel.outline.size());
  std::vector<Vec2> pts;
  if (n == 0) return pts;
  const double from = wrapPosition(side.from, n);
  double span = forwardOffset(from, side.to, n);
  if (span == 0.0) span = n;  // from == to: the whole loop
  // Break at every vertex inside the range so corners stay sharp, and share the samples out by span.
  std::vector<double> breaks{0.0};
  for (double v = std::floor(from) + 1.0 - from; v < span; v += 1.0) breaks.push_back(v);
  breaks.push_back(span);
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const int steps = std::max(2, static_cast<int>(std::ceil(samples * (breaks[i + 1] - breaks[i]) / span)));
    for (int k = (i == 0 ? 0 : 1); k <= steps; ++k)
      pts.push_back(boundaryPoint(panel, from + breaks[i] + (breaks[i + 1] - breaks[i]) * k / steps));
  }
  // The loop's end position n evaluates at the start of segment 0: the same point, so nothing to fix.
  if (side.direction == SeamDirection::Reverse) std::reverse(pts.begin(), pts.end());
  return pts;
}

}  // namespace seamster
