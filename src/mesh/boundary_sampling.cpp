#include "boundary_sampling.h"

#include <algorithm>
#include <cmath>

#include "seamster/pattern/panel_geometry.h"

namespace seamster::mesh_detail {
namespace {

constexpr double kSamePosition = 1e-9;
// Segment joints whose tangents turn by less than this (cos 5°) are smooth: no corner to keep.
constexpr double kSmoothJointCos = 0.996;

int segmentCount(const Panel& panel) { return static_cast<int>(panel.outline.size()); }

// Normalises to [0, n), mapping positions a rounding error short of n to 0.
BoundaryPosition normalised(BoundaryPosition at, int n) {
  const double w = wrapPosition(at, n);
  return w > n - kSamePosition ? 0.0 : w;
}

// Forward offset of `at` from `from` in position units, in [0, n).
double offset(BoundaryPosition from, BoundaryPosition at, int n) { return normalised(at - from, n); }

bool strictlyInside(const FixedRange& r, BoundaryPosition at, int n) {
  const double o = offset(r.from, at, n), span = offset(r.from, r.to, n);
  return o > kSamePosition && o < span - kSamePosition;
}

// The position reached by walking arc length `s` forward from `from`.
BoundaryPosition positionAtLength(const Panel& panel, BoundaryPosition from, double s) {
  const int n = segmentCount(panel);
  BoundaryPosition at = normalised(from, n);
  int seg = std::min(n - 1, static_cast<int>(std::floor(at)));
  double u0 = at - seg;
  for (int step = 0; step <= n; ++step) {
    const Bezier& curve = panel.outline[static_cast<std::size_t>(seg)];
    const double total = arcLength(curve);
    const double before = u0 > 0.0 ? arcLength(curve, 0.0, u0) : 0.0;
    if (s <= total - before) return normalised(seg + parameterAtLength(curve, before + s, total), n);
    s -= total - before;
    seg = (seg + 1) % n;
    u0 = 0.0;
  }
  return normalised(from, n);
}

// Whether the outline runs on without a corner through the joint at the start of segment k.
bool smoothJoint(const Panel& panel, int k) {
  const int n = segmentCount(panel);
  const Vec2 in = derivative(panel.outline[static_cast<std::size_t>((k + n - 1) % n)], 1.0);
  const Vec2 out = derivative(panel.outline[static_cast<std::size_t>(k)], 0.0);
  const double norms = in.norm() * out.norm();
  return norms > 0.0 && in.dot(out) > kSmoothJointCos * norms;
}

}  // namespace

BoundarySamples sampleBoundary(const Panel& panel, const std::vector<FixedRange>& ranges,
                               const std::vector<Anchor>& anchors, double edgeLength) {
  const int n = segmentCount(panel);
  BoundarySamples out;
  std::vector<BoundaryPosition> all;
  std::vector<Anchor> mustBeVertices = anchors;
  for (int k = 0; k < n; ++k) mustBeVertices.push_back({static_cast<double>(k), false});

  // Seam ranges: edges + 1 points by arc length; anchors inside a range take the nearest free sample,
  // except smooth segment joints: moving a sample onto one (up to half an edge) would leave it out of step
  // with its partner on the other side of the seam, a pair that can never close (measured: 9 mm on the
  // GarmentCode flare skirt's waist, whose arc is split into Bezier segments in the middle).
  std::vector<std::vector<BoundaryPosition>> rangeSamples;
  for (const FixedRange& r : ranges) {
    const double length = boundaryLength(panel, r.from, r.to);
    std::vector<BoundaryPosition> s(static_cast<std::size_t>(r.edges) + 1);
    for (int i = 0; i <= r.edges; ++i)
      s[static_cast<std::size_t>(i)] = i == 0 ? normalised(r.from, n)
                                       : i == r.edges ? normalised(r.to, n)
                                                      : positionAtLength(panel, r.from, length * i / r.edges);
    std::vector<bool> taken(s.size(), false);
    for (bool requiredPass : {true, false})
      for (const Anchor& a : mustBeVertices) {
        if (a.required != requiredPass || !strictlyInside(r, a.at, n)) continue;
        if (!a.required && smoothJoint(panel, static_cast<int>(std::lround(a.at)) % n)) continue;
        const double along = boundaryLength(panel, r.from, a.at);
        const int i = static_cast<int>(std::lround(along / length * r.edges));
        if (i <= 0 || i >= r.edges || taken[static_cast<std::size_t>(i)]) {
          if (a.required)
            out.warnings.push_back("boundary position " + std::to_string(a.at) +
                                   " falls between too few seam vertices to become one");
          continue;
        }
        taken[static_cast<std::size_t>(i)] = true;
        s[static_cast<std::size_t>(i)] = normalised(a.at, n);
      }
    all.insert(all.end(), s.begin(), s.end());
    rangeSamples.push_back(std::move(s));
  }

  // Breaks: corners and other anchors outside every range, plus the range ends. Between consecutive breaks
  // the outline is free (no seam) or wholly inside one range; free pieces never contain a corner.
  std::vector<BoundaryPosition> breaks;
  const auto insideAnyRange = [&](BoundaryPosition at) {
    return std::any_of(ranges.begin(), ranges.end(), [&](const FixedRange& r) { return strictlyInside(r, at, n); });
  };
  for (const Anchor& a : mustBeVertices)
    if (!insideAnyRange(a.at)) breaks.push_back(normalised(a.at, n));
  for (const FixedRange& r : ranges) {
    breaks.push_back(normalised(r.from, n));
    breaks.push_back(normalised(r.to, n));
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(),
                           [](double a, double b) { return b - a < kSamePosition; }),
               breaks.end());
  all.insert(all.end(), breaks.begin(), breaks.end());
  for (std::size_t i = 0; i < breaks.size(); ++i) {
    const double start = breaks[i];
    double end = i + 1 < breaks.size() ? breaks[i + 1] : breaks.front() + n;
    if (breaks.size() == 1) end = start + n;
    if (insideAnyRange(normalised(0.5 * (start + end), n))) continue;
    const int seg = std::min(n - 1, static_cast<int>(std::floor(start + kSamePosition)));
    const Bezier& curve = panel.outline[static_cast<std::size_t>(seg)];
    const double u0 = start - seg, u1 = std::min(1.0, end - seg);
    const double total = arcLength(curve), before = arcLength(curve, 0.0, u0);
    const double length = arcLength(curve, u0, u1);
    const int pieces = std::max(1, static_cast<int>(std::lround(length / edgeLength)));
    for (int j = 1; j < pieces; ++j)
      all.push_back(normalised(seg + parameterAtLength(curve, before + length * j / pieces, total), n));
  }

  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end(), [](double a, double b) { return b - a < kSamePosition; }),
            all.end());
  out.positions = all;
  for (BoundaryPosition at : all) out.points.push_back(boundaryPoint(panel, at));
  for (const std::vector<BoundaryPosition>& s : rangeSamples) {
    const auto it = std::lower_bound(all.begin(), all.end(), s.front() - kSamePosition);
    out.rangeStart.push_back(static_cast<int>(it - all.begin()) % static_cast<int>(all.size()));
  }
  return out;
}

std::optional<BoundaryPosition> boundaryPositionOf(const Panel& panel, const Vec2& p, double tolerance) {
  double best = tolerance;
  std::optional<BoundaryPosition> found;
  for (std::size_t k = 0; k < panel.outline.size(); ++k) {
    const Bezier& curve = panel.outline[k];
    // Coarse scan, then golden-section refinement of the distance around the nearest sample.
    constexpr int kScan = 64;
    int bestI = 0;
    double bestD = (evaluate(curve, 0.0) - p).norm();
    for (int i = 1; i <= kScan; ++i) {
      const double d = (evaluate(curve, static_cast<double>(i) / kScan) - p).norm();
      if (d < bestD) bestD = d, bestI = i;
    }
    double lo = std::max(0.0, (bestI - 1.0) / kScan), hi = std::min(1.0, (bestI + 1.0) / kScan);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int iter = 0; iter < 60; ++iter) {
      const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
      if ((evaluate(curve, a) - p).norm() < (evaluate(curve, b) - p).norm()) hi = b; else lo = a;
    }
    double u = 0.5 * (lo + hi);
    if (bestD < (evaluate(curve, u) - p).norm()) u = static_cast<double>(bestI) / kScan;
    const double d = (evaluate(curve, u) - p).norm();
    if (d <= best) {
      best = d;
      found = normalised(static_cast<double>(k) + u, segmentCount(panel));
    }
  }
  return found;
}

}  // namespace seamster::mesh_detail
