#include "seamster/mesh/mesh_quality.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace seamster {

double triangleQuality(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double area = 0.5 * (b - a).cross(c - a).norm();
  const double sumSq = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
  return sumSq > 0.0 ? 4.0 * std::sqrt(3.0) * area / sumSq : 0.0;
}

double triangleMinAngle_deg(const Vec3& a, const Vec3& b, const Vec3& c) {
  const auto angleAt = [](const Vec3& p, const Vec3& q, const Vec3& r) {
    // atan2(|u×v|, u·v) stays accurate for angles near 0 and 180°, unlike acos.
    const Vec3 u = q - p, v = r - p;
    return std::atan2(u.cross(v).norm(), u.dot(v));
  };
  const double m = std::min({angleAt(a, b, c), angleAt(b, c, a), angleAt(c, a, b)});
  return m * 180.0 / std::numbers::pi;
}

namespace {

template <typename Position>
MeshQuality qualityOf(const std::vector<Triangle>& triangles, Position position) {
  MeshQuality q;
  if (triangles.empty()) return q;
  q.min = 1.0;
  q.minAngle_deg = 180.0;
  double sum = 0.0;
  for (const Triangle& t : triangles) {
    const Vec3 a = position(t[0]), b = position(t[1]), c = position(t[2]);
    const double qt = triangleQuality(a, b, c);
    sum += qt;
    q.min = std::min(q.min, qt);
    q.minAngle_deg = std::min(q.minAngle_deg, triangleMinAngle_deg(a, b, c));
  }
  q.triangles = static_cast<int>(triangles.size());
  q.mean = sum / q.triangles;
  return q;
}

}  // namespace

MeshQuality meshQuality(const std::vector<Vec2>& points, const std::vector<Triangle>& triangles) {
  return qualityOf(triangles, [&](int v) {
    const Vec2& p = points[static_cast<std::size_t>(v)];
    return Vec3(p.x(), p.y(), 0.0);
  });
}

MeshQuality meshQuality(const TriMesh& mesh) {
  return qualityOf(mesh.triangles, [&](int v) { return mesh.vertices[static_cast<std::size_t>(v)]; });
}

}  // namespace seamster
