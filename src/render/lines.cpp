// Thick polylines drawn over the shaded surfaces: every sample within half the width of a segment, with
// the segment's depth (1/z interpolated along it, as for triangles) tested against the depth buffer so a
// seam behind the body or another panel stays hidden.
#include <algorithm>
#include <cmath>

#include "sample_buffer.h"

namespace seamster::render_detail {
namespace {

void drawSegment(SampleBuffer& buffer, const Vec3& a, const Vec3& b, bool perspective, double halfWidth,
                 double tolerance, Overlay kind) {
  const double ss = buffer.supersampling;
  const double ax = a.x() * ss, ay = a.y() * ss, bx = b.x() * ss, by = b.y() * ss;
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
      const double z = perspective ? 1.0 / ((1.0 - t) / a.z() + t / b.z()) : (1.0 - t) * a.z() + t * b.z();
      const std::size_t at = static_cast<std::size_t>(y) * buffer.width + x;
      if (z > buffer.depth[at] + tolerance) continue;
      buffer.overlay[at] = std::max(buffer.overlay[at], kind);
    }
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
