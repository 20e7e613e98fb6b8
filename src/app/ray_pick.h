// Picking on a triangle mesh: the nearest triangle a ray meets (Möller & Trumbore 1997, "Fast,
// minimum storage ray/triangle intersection"), and of that triangle the corner nearest the hit, which
// is the vertex a click chooses. Qt-free; the 3D view casts the ray through the pixel under the pointer.
#pragma once

#include <optional>
#include <vector>

#include "seamster/core/types.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster::app {

struct RayHit {
  double distance = 0.0;  ///< along the (unit) ray direction
  int triangle = -1;
  int vertex = -1;        ///< the hit triangle's corner nearest the hit point
  Vec3 point = Vec3::Zero();
};

/// The nearest hit in front of `origin` along unit `direction`, either side of a triangle; nullopt if none.
std::optional<RayHit> castRay(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                              const Vec3& origin, const Vec3& direction);

}  // namespace seamster::app
