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
// The broad phase runs once a frame on every vertex, triangle and edge, so its cost is the cost of
// self-collision (docs/performance.md, "Self-collision broad phase"): the grid is built by counting sort,
// edge pairs are met once per grid cell rather than searched for from each edge, and the exact tests run
// only on pairs a branch-free test cannot rule out. The contacts found, and the order they are answered in,
// are those of a plain search: results are the same to the bit for any thread count.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "cloth_model.h"
#include "cloth_state.h"
#include "seam_welds.h"

namespace seamster::sim {

/// The cells of a uniform grid a box covers: integer coordinates lo ≤ (i, j, k) ≤ hi.
struct CellBox {
  std::array<int, 3> lo, hi;
};

/// The broad phase's uniform grid, stored as a spatial hash (Teschner et al. 2003, "Optimized spatial hashing
/// for collision detection of deformable objects"): every item is listed in each cell its box covers. The
/// lists are built by counting sort in time linear in the entries, with no comparison sort. Within a cell the
/// entries are grouped by the axes along which the cell is the lowest the item's box covers (bit a of the
/// group for axis a), and ascending by item within a group; a pair query then visits only the groups that
/// can hold the pair's first shared cell, so no pair is met twice. Cells that hash alike share a slot;
/// every entry records its cell, so a query skips the others.
class SpatialHash {
 public:
  struct Entry {
    std::int64_t cell;  ///< the packed cell coordinates (key)
    int item;
  };
  static std::int64_t key(int i, int j, int k);
  void build(const std::vector<CellBox>& boxes);
  int slotCount() const { return 1 << bits_; }
  std::size_t slotOf(std::int64_t key) const;
  /// Every entry of a slot; entries of several cells may share it.
  std::span<const Entry> slot(std::size_t s) const;
  /// The entries of one group of a slot, items ascending.
  std::span<const Entry> group(std::size_t s, int lowest) const;

 private:

  int bits_ = 0;
  std::vector<int> start_;  ///< #slots × 8 + 1: group g of slot s is [start_[8s + g], start_[8s + g + 1])
  std::vector<int> fill_;   ///< #slots × 8, the next free entry of each group while building
  std::vector<Entry> entries_;
};

class SelfCollision {
 public:
  SelfCollision(const SimSetup& setup, const ClothModel& model);
  /// Resolves vertex–triangle, then edge–edge proximity; returns how many pairs were pushed apart.
  int resolve(ClothState& state, const SeamWelds& welds, WorkerPool& pool);

 private:
  int cellOf(double x) const;
  CellBox cellsCovered(const Vec3& lo, const Vec3& hi) const;
  int resolveVertexTriangle(ClothState& state, WorkerPool& pool);
  int resolveEdgeEdge(ClothState& state, WorkerPool& pool);
  /// Edge e's box farther than the thickness from edge f's along some axis: the broad phase's test.
  bool edgeBoxesApart(int e, int f) const;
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
  std::vector<std::vector<int>> contacts_;      ///< #V triangles each vertex is too close to
  std::vector<Vec3> edgeLo_, edgeHi_;           ///< this pass's bounding box of every edge
  std::vector<Vec3> grownLo_, grownHi_;         ///< the same grown by the thickness
  std::vector<std::vector<std::array<int, 2>>> chunkContacts_;  ///< per chunk of slots, edge pairs (e < f) too close
  std::vector<std::array<int, 2>> edgeContacts_;                ///< all of them, in ascending order
};

}  // namespace seamster::sim
