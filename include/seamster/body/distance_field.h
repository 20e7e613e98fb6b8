// The body as a collision object: a signed distance grid sampled once, queried by the solver every
// step (ARCHITECTURE.md: "the body as a precomputed distance field rather than per-step tree queries").
//
// Grid nodes within two cells of the surface hold the exact point-mesh distance (closest point from
// an AABB tree, sign from angle-weighted pseudo-normals, Baerentzen & Aanaes 2005); every other
// node takes the nearest of its neighbours' closest triangles (a two-sweep vector distance
// transform, Danielsson 1980), exact wherever a neighbour's triangle is also this node's, a close
// upper bound elsewhere (deep inside or far out, where cloth does not go). Queries interpolate
// trilinearly.
#pragma once

#include <memory>
#include <vector>

#include "seamster/core/types.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

class DistanceField {
 public:
  DistanceField() = default;

  /// Signed distance grid of a closed, outward-oriented mesh (metres). cellSize 0 picks ~h/340 of the
  /// body's height h (5 mm for a 1.7 m body). Throws std::invalid_argument for an empty mesh, a
  /// negative cell size, a cell so small the grid would pass 2·10⁸ nodes, or a mesh that is not a
  /// consistently oriented manifold.
  static DistanceField build(const TriMesh& body, double cellSize = 0.0);

  /// Signed distance in metres, negative inside; trilinear inside the grid, distance to the grid's
  /// box plus the boundary value outside it. NaN for a non-finite point.
  double distance(const Vec3& p) const;
  /// Unit outward direction (the normalised gradient of the interpolated field).
  Vec3 gradient(const Vec3& p) const;
  /// p - distance(p) * gradient(p): the nearest body surface point, to grid accuracy.
  Vec3 closestPoint(const Vec3& p) const;
  /// Exact signed distance (AABB tree closest point; sign by ray parity, CGAL Side_of_triangle_mesh),
  /// for checks and tests; microseconds per call, not for the inner loop.
  double exactDistance(const Vec3& p) const;
  /// Exact closest point on the mesh.
  Vec3 exactClosestPoint(const Vec3& p) const;

  bool empty() const { return values_.empty(); }
  double cellSize() const { return cell_; }
  Vec3 origin() const { return origin_; }                 ///< position of node (0, 0, 0)
  Eigen::Vector3i nodeCounts() const { return counts_; }  ///< nodes along x, y, z
  int exactNodeCount() const { return exactNodes_; }      ///< nodes computed by exact query
  std::size_t memoryBytes() const { return values_.size() * sizeof(float); }
  /// Default cell size for a body: its height / 340.
  static double defaultCellSize(const TriMesh& body);

 private:
  struct ExactQuery;  // the AABB tree and the mesh it refers to (CGAL types, in the .cpp)

  double nodeValue(int i, int j, int k) const { return values_[index(i, j, k)]; }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * counts_.y() + j) * counts_.x() + i;
  }
  /// Trilinear value and gradient at a point inside the grid box.
  double interpolate(const Vec3& p, Vec3* gradient) const;

  Vec3 origin_ = Vec3::Zero();
  double cell_ = 0.0;
  Eigen::Vector3i counts_ = Eigen::Vector3i::Zero();
  std::vector<float> values_;
  int exactNodes_ = 0;
  std::shared_ptr<const ExactQuery> exact_;
};

}  // namespace seamster
