// Cloth–cloth proximity (thesis §3.5: all panels form one mesh, so panel–panel contact is self-collision).
// Vertex–triangle pairs closer than the cloth thickness are found through a uniform spatial hash of the
// triangles and pushed apart: the vertex moves half the missing thickness away from the triangle, the
// triangle's vertices the other half (weighted by the closest point's barycentric coordinates), and their
// approaching relative velocity is removed the same way (Bridson, Fedkiw & Anderson 2002 §6, as a
// position-level repulsion that conserves momentum). Only panel pairs listed as
// able to touch are tested, and no vertex is pushed from a triangle it belongs to, is welded to or is to
// be sewn to (its seam partners must be free to close the gap).
//
// Edge–edge proximity catches what vertex–triangle proximity cannot: two edges crossing past each other
// with every vertex clear of the other cloth (Bridson et al. 2002 test edge pairs too). Each pair of edges
// closer than the thickness at interior points of both is pushed apart along the line joining their
// closest points; the correction is split over the four vertices by the closest-point weights and their
// inverse masses, so the points at the closest parameters end one thickness apart and momentum is
// conserved. Closest points at an edge's end are a vertex near an edge, which vertex–triangle proximity
// already resolves. Edges sharing a vertex, a weld or a seam partner are never pushed apart.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "cloth_model.h"
#include "cloth_state.h"
#include "seam_welds.h"

namespace seamster::sim {

class SelfCollision {
 public:
  SelfCollision(const SimSetup& setup, const ClothModel& model);
  /// Resolves vertex–triangle, then edge–edge proximity; returns how many pairs were pushed apart.
  int resolve(ClothState& state, const SeamWelds& welds, WorkerPool& pool);

 private:
  std::int64_t cellKey(int i, int j, int k) const;
  int resolveVertexTriangle(ClothState& state, const SeamWelds& welds, WorkerPool& pool);
  int resolveEdgeEdge(ClothState& state, const SeamWelds& welds, WorkerPool& pool);
  /// True when two vertices must not be pushed apart: the same point, welded, or sewn to each other.
  bool joined(int a, int b, const SeamWelds& welds) const;

  std::vector<Triangle> triangles_;
  std::vector<int> trianglePanel_, vertexPanel_;
  std::vector<char> mayTouch_;  ///< panel × panel
  int panelCount_ = 0;
  double thickness_ = 0.0;
  double cell_ = 0.0;
  std::vector<std::pair<std::int64_t, int>> entries_;      ///< (cell, triangle), sorted
  std::vector<std::vector<int>> contacts_;                 ///< #V triangles each vertex is too close to
  std::vector<std::vector<int>> partners_;                 ///< #V the vertices each vertex is sewn to
  std::vector<std::array<int, 2>> edges_;                  ///< every mesh edge once (the structural springs)
  std::vector<double> inverseMass_;                        ///< #V, 0 for pinned vertices
  std::vector<std::pair<std::int64_t, int>> edgeEntries_;  ///< (cell, edge), sorted
  std::vector<Vec3> edgeLo_, edgeHi_;                      ///< this pass's bounding box of every edge
  std::vector<std::vector<int>> edgeContacts_;             ///< per edge, the later edges closer than the thickness
};

}  // namespace seamster::sim
