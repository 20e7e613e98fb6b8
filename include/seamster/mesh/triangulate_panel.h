// Triangulation of one planar region: a closed boundary polygon whose edges are kept exactly as given
// (never split), constrained polylines inside it, and Delaunay refinement with size and angle criteria
// followed by Laplacian relaxation of the free vertices. CGAL does the work inside the .cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "seamster/core/types.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

struct TriangulationOptions {
  double edgeLength = 10.0;     ///< target edge length of the interior triangles
  double minAngle_deg = 25.0;   ///< Delaunay refinement angle bound, clamped to 30°
  int relaxIterations = 5;      ///< guarded Laplacian passes (λ = 0.5) over vertices on no constraint
};

struct PlanarMesh {
  std::vector<Vec2> points;         ///< the boundary points first (same order), then line points, then Steiner points
  std::vector<Triangle> triangles;  ///< counter-clockwise
  std::vector<std::vector<int>> lines;  ///< per constrained polyline, its vertex indices in order
};

/// `boundary`: a simple counter-clockwise polygon (no repeated closing point). `lines`: polylines inside it;
/// a line end point equal to a boundary point becomes that boundary vertex. On failure (crossing constraints,
/// a line outside the region) returns nothing and says why in `error`.
std::optional<PlanarMesh> triangulatePanel(const std::vector<Vec2>& boundary,
                                           const std::vector<std::vector<Vec2>>& lines,
                                           const TriangulationOptions& options, std::string* error = nullptr);

}  // namespace seamster
