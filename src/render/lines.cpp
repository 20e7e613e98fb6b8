// Thick polylines drawn over the shaded surfaces: every sample within half the width of a segment, with
// the segment's depth (1/z interpolated along it, as for triangles) tested against the depth buffer so a
// seam behind the body or another panel stays hidden.
#include <algorithm>
#include <cmath>
#include <utility>

#include "sample_buffer.h"

namespace seamster::render_detail {
namespace {

/// Stamps a short segment (sample coordinates a, b; depths za, zb) over its bounding box.
void stampSegment(SampleBuffer& buffer, const Vec2& a, const Vec2& b, double za, double zb, bool perspective,
                  double halfWidth, double tolerance, Overlay kind) {
  const double ax = a.x(), ay = a.y(), bx = b.x(), by = b.y();
  const double dx = bx - ax, dy = by - ay, lengthSq = dx * dx + dy * dy;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min(ax, bx) - halfWidth)));
  const int x1 = std::min(buffer.width - 1, static_cast<int>(std::ceil(std::max(ax, bx) + halfWidth)));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min(ay, by) - halfWidth)));
  const int y1 = std::min(buffer.height - 1, static_cast<int>(std::ceil(std::max(ay, by) + halfWidth)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5 - ax, py = y + 0.5 - ay;
      const double t = lengthSq > 0 ? std::clamp((px * dx + py * dy) / lengthSq, 0.0, 1.0) : 0.0;
      const double ex = px - t * dx, ey = py - t * dy;
      if (ex * ex + ey * ey > halfWidth * halfWidth) continue;
      const double z = perspective ? 1.0 / ((1.0 - t) / za + t / zb) : (1.0 - t) * za + t * zb;
      const std::size_t at = static_cast<std::size_t>(y) * buffer.width + x;
      if (z > buffer.depth[at] + tolerance) continue;
      buffer.overlay[at] = std::max(buffer.overlay[at], kind);
    }
  }
}

/// The parameter range [t0, t1] of a + t·(b − a) inside the rectangle [lo, hi] (Liang–Barsky); empty when
/// t0 > t1.
std::pair<double, double> clipToRectangle(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return {1.0, 0.0};
      continue;
    }
    double enter = (lo[axis] - a[axis]) / d[axis], leave = (hi[axis] - a[axis]) / d[axis];
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter), t1 = std::min(t1, leave);
  }
  return {t0, t1};
}

/// A long segment's bounding box is mostly empty, so the part of it on the picture is stamped in pieces
/// at most kPiece samples long: the cost grows with the length, not its square.
void drawSegment(SampleBuffer& buffer, const Vec3& a, const Vec3& b, bool perspective, double halfWidth,
                 double tolerance, Overlay kind) {
  constexpr double kPiece = 16.0;
  const double ss = buffer.supersampling;
  const Vec2 sa(a.x() * ss, a.y() * ss), sb(b.x() * ss, b.y() * ss);
  const Vec2 margin = Vec2::Constant(halfWidth + 1.0);
  const auto [from, to] = clipToRectangle(sa, sb, -margin, Vec2(buffer.width, buffer.height) + margin);
  if (from > to) return;
  const int pieces = static_cast<int>(std::ceil((to - from) * (sb - sa).norm() / kPiece)) + 1;
  // Depth along the segment at screen fraction t: 1/z is linear in screen space under perspective.
  const auto depthAt = [&](double t) {
    return perspective ? 1.0 / ((1.0 - t) / a.z() + t / b.z()) : (1.0 - t) * a.z() + t * b.z();
  };
  for (int k = 0; k < pieces; ++k) {
    const double t0 = from + (to - from) * k / pieces, t1 = from + (to - from) * (k + 1) / pieces;
    stampSegment(buffer, sa + t0 * (sb - sa), sa + t1 * (sb - sa), depthAt(t0), depthAt(t1), perspective, halfWidth,
                 tolerance, kind);
  }
}

}  // namespace

void drawPolyline(SampleBuffer& buffer, const Camera& camera, const std::vector<Vec3>& points, double width_samples,
                  double depthTolerance_m, Overlay kind) {
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec3 a = camera.project(points[i]), b = camera.project(points[i + 1]);
    if (!(a.z() > 0.0) || !(b.z() > 0.0) || !a.allFinite() || !b.allFinite()) continue;
    drawSegment(buffer, a, b, !camera.orthographic, 0.5 * width_samples, depthTolerance_m, kind);
  }
}

}  // namespace seamster::render_detail
