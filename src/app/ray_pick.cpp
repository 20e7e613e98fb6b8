#include "ray_pick.h"

#include <Eigen/Geometry>
#include <cmath>

namespace seamster::app {

std::optional<RayHit> castRay(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                              const Vec3& origin, const Vec3& direction) {
  std::optional<RayHit> best;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Vec3& a = positions[static_cast<std::size_t>(triangles[t][0])];
    const Vec3 e1 = positions[static_cast<std::size_t>(triangles[t][1])] - a;
    const Vec3 e2 = positions[static_cast<std::size_t>(triangles[t][2])] - a;
    const Vec3 p = direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;  // ray parallel to the triangle's plane
    const Vec3 s = origin - a;
    const double u = s.dot(p) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Vec3 q = s.cross(e1);
    const double v = direction.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double distance = e2.dot(q) / det;
    if (distance <= 0.0 || (best && distance >= best->distance)) continue;
    const Vec3 hit = origin + distance * direction;
    int corner = triangles[t][0];
    for (int k = 1; k < 3; ++k)
      if ((positions[static_cast<std::size_t>(triangles[t][k])] - hit).squaredNorm() <
          (positions[static_cast<std::size_t>(corner)] - hit).squaredNorm())
        corner = triangles[t][k];
    best = RayHit{distance, static_cast<int>(t), corner, hit};
  }
  return best;
}

}  // namespace seamster::app
