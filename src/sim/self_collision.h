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
//
// The broad phase (docs/performance.md, "Self-collision broad phase") lists the pairs closer than the
// thickness plus a skin, and the lists are kept between passes while the cloth moves less than the skin
// (proximity_candidates.h): a pass then runs the exact test on the listed pairs only. When a list is built,
// the grid is a spatial hash built by counting sort, edge pairs are met once per grid cell rather than
// searched for from each edge, and the distance is computed only for pairs a branch-free test cannot rule
// out. The contacts found, and the order they are answered in, are those of a plain search of every pair:
// results are the same to the bit whether a list is kept or built, and for any thread count.
#pragma once

#include <array>
#include <vector>

#include "cloth_model.h"
#include "cloth_state.h"
#include "proximity_candidates.h"
#include "proximity_grid.h"
#include "seam_welds.h"

namespace seamster::sim {

class SelfCollision {
 public:
  /// The skin of the candidate lists, m: a larger skin lists more pairs, a smaller one builds the lists more
  /// often. 5 mm measured faster than 2 mm on the ten-panel skirt's 1000 frames, where the cloth rests for most
  /// of them (docs/performance.md, "Self-collision broad phase").
  static constexpr double kDefaultSkin = 5e-3;
  /// Counts since construction, for benchmarks and tests.
  struct Counts {
    long passes = 0;
    long vertexTriangleBuilds = 0, edgeEdgeBuilds = 0;          ///< passes that built the list afresh
    long vertexTriangleCandidates = 0, edgeEdgeCandidates = 0;  ///< pairs tested exactly, over all passes
  };

  SelfCollision(const SimSetup& setup, const ClothModel& model, double skin = kDefaultSkin);
  /// Resolves vertex–triangle, then edge–edge proximity; returns how many pairs were pushed apart.
  int resolve(ClothState& state, const SeamWelds& welds, WorkerPool& pool);
  const Counts& counts() const { return counts_; }

 private:
  int cellOf(double x) const;
  CellBox cellsCovered(const Vec3& lo, const Vec3& hi) const;
  /// No triangle is a needle, so the closest points computed on triangles are within rounding of the true ones.
  bool trianglesWellShaped(const std::vector<Vec3>& x) const;
  /// Lists for every vertex the triangles closer than thickness + skin, ascending.
  void findNearTriangles(const ClothState& state, WorkerPool& pool);
  /// Lists the pairs of edges e < f closer than thickness + skin (ends included), ascending.
  void findNearEdges(const ClothState& state, WorkerPool& pool);
  int resolveVertexTriangle(ClothState& state, WorkerPool& pool);
  int resolveEdgeEdge(ClothState& state, WorkerPool& pool);
  /// Vertex–triangle narrow phase for a listed pair: the plain search's test (the triangle's box grown by the
  /// thickness covers the vertex's grid cell, nothing joined, closer than the thickness).
  bool vertexTooClose(int v, int t, const std::vector<Vec3>& x) const;
  /// Edge e's box farther than the thickness from edge f's along some axis: the plain search's box test.
  bool edgeBoxesApart(int e, int f, const std::vector<Vec3>& x) const;
  /// Edge–edge narrow phase for edges e < f whose boxes are within the thickness: panels that may touch,
  /// nothing joined, closest points inside both edges and closer than the thickness.
  bool edgesTooClose(int e, int f, const std::vector<Vec3>& x) const;
  /// True when two vertices must not be pushed apart: the same point, welded, or sewn to each other.
  bool joined(int a, int b) const;

  std::vector<Triangle> triangles_;
  std::vector<int> trianglePanel_, vertexPanel_;
  std::vector<char> mayTouch_;  ///< panel × panel
  int panelCount_ = 0;
  double thickness_ = 0.0;
  double cell_ = 0.0;
  std::vector<std::vector<int>> partners_;   ///< #V the vertices each vertex is sewn to
  std::vector<int> weldRoot_;                ///< #V this pass's weld group of every vertex
  std::vector<std::array<int, 2>> edges_;    ///< every mesh edge once (the structural springs)
  std::vector<double> inverseMass_;          ///< #V, 0 for pinned vertices
  std::vector<CellBox> cellBoxes_;           ///< per triangle or edge, the cells its grown box covers
  SpatialHash triangleGrid_, edgeGrid_;
  // The candidate lists, each with the positions it was built on. Panels that cannot touch and joined
  // vertices are left out when a list is built: welds only ever grow, so a weld is checked again per pass.
  CandidateSkin triangleSkin_, edgeSkin_;
  std::vector<std::vector<int>> nearTriangles_;  ///< #V triangles within thickness + skin at the build
  std::vector<std::array<int, 2>> nearEdges_;    ///< edge pairs (e < f) within thickness + skin at the build
  std::vector<std::vector<int>> contacts_;      ///< #V triangles each vertex is too close to
  std::vector<Vec3> edgeLo_, edgeHi_;           ///< at a build, the bounding box of every edge
  std::vector<std::vector<std::array<int, 2>>> chunkContacts_;  ///< per chunk, edge pairs (e < f) found
  std::vector<std::array<int, 2>> edgeContacts_;                ///< edge pairs too close, in ascending order
  Counts counts_;
};

}  // namespace seamster::sim
