// The meshed pattern: every panel triangulated in its own 2D coordinates and gathered into one vertex
// numbering, plus the seams resolved into vertex pairs with equal counts on both sides (thesis §3.4).
// This is what the solver sews; it is also what `seamster-cli mesh` reports and exports.
#pragma once

#include <string>
#include <vector>

#include "seamster/mesh/tri_mesh.h"
#include "seamster/pattern/document.h"

namespace seamster {

/// A mesh vertex that lies on a panel's outline, with the boundary position it came from.
struct BoundaryVertex {
  int vertex = -1;           ///< index into GarmentMesh::points
  BoundaryPosition at = 0.0; ///< segment index + curve parameter on the panel's outline
};

struct PanelMeshInfo {
  std::string name;
  int firstVertex = 0, vertexCount = 0;      ///< the panel's vertices are [firstVertex, firstVertex + vertexCount)
  int firstTriangle = 0, triangleCount = 0;
  int outlineSegments = 0;                   ///< the panel's outline segment count (boundary positions wrap at it)
  std::vector<BoundaryVertex> boundary;      ///< outline vertices in loop order (counter-clockwise)
  std::vector<std::vector<int>> internalLines;  ///< per internal line, its vertices in order along the line
};

/// One seam resolved on the mesh: sideA[i] is sewn to sideB[i]; consecutive entries form the edge pairs.
struct SeamMatch {
  std::string name;
  SeamKind kind = SeamKind::Sewing;
  std::vector<int> sideA, sideB;  ///< equal sizes, in sewing order (honouring each side's direction)
  double lengthA_mm = 0.0, lengthB_mm = 0.0;
};

/// One edge pair of a seam (§3.4): edge (a0, a1) is sewn to edge (b0, b1), a0 merging with b0, a1 with b1.
struct SeamEdgePair {
  int a0 = -1, a1 = -1, b0 = -1, b1 = -1;
};

/// The seam's edge pairs: consecutive entries of its two sides.
inline std::vector<SeamEdgePair> edgePairs(const SeamMatch& seam) {
  std::vector<SeamEdgePair> pairs;
  for (std::size_t i = 0; i + 1 < seam.sideA.size() && i + 1 < seam.sideB.size(); ++i)
    pairs.push_back({seam.sideA[i], seam.sideA[i + 1], seam.sideB[i], seam.sideB[i + 1]});
  return pairs;
}

struct GarmentMesh {
  std::vector<Vec2> points;        ///< #V 2D positions in their panel's coordinates, mm (also the UVs)
  std::vector<int> panelOf;        ///< #V panel index of each vertex
  std::vector<Triangle> triangles; ///< #T, counter-clockwise in 2D
  std::vector<PanelMeshInfo> panels;
  std::vector<SeamMatch> seams;
  /// Groups of three or more vertices (on different panels) that merge into one point (§3.4 multi-panel points).
  std::vector<std::vector<int>> junctions;

  int vertexCount() const { return static_cast<int>(points.size()); }
  int triangleCount() const { return static_cast<int>(triangles.size()); }
};

}  // namespace seamster
