// Triangle and mesh quality (thesis §3.6): q = 4·√3·A / (a² + b² + c²), 1 for an equilateral triangle and
// 0 for a degenerate one; the mesh quality Q is the mean of q. Minimum q and minimum angle show the worst.
#pragma once

#include <vector>

#include "seamster/core/types.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

/// q of the triangle (a, b, c); unsigned (orientation does not matter).
double triangleQuality(const Vec3& a, const Vec3& b, const Vec3& c);
/// Smallest interior angle of the triangle, degrees.
double triangleMinAngle_deg(const Vec3& a, const Vec3& b, const Vec3& c);

struct MeshQuality {
  double mean = 0.0;         ///< Q = mean q
  double min = 0.0;          ///< min q
  double minAngle_deg = 0.0; ///< smallest angle of any triangle
  int triangles = 0;
};

/// Quality of `triangles` over 2D points (z = 0) or 3D vertices. Empty input gives all zeros.
MeshQuality meshQuality(const std::vector<Vec2>& points, const std::vector<Triangle>& triangles);
MeshQuality meshQuality(const TriMesh& mesh);

}  // namespace seamster
