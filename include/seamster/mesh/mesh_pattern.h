// Meshing a whole pattern (thesis §3.3.3–§3.4): every panel triangulated in its own 2D coordinates by
// constrained Delaunay refinement, the seams resolved into vertex pairs with equal counts on both sides,
// darts sharing their tip, multi-panel points gathered into junctions. The result is what the solver sews.
#pragma once

#include "seamster/core/diagnostics.h"
#include "seamster/mesh/garment_mesh.h"
#include "seamster/pattern/document.h"

namespace seamster {

struct MeshOptions {
  double edgeLength_mm = 10.0;  ///< target edge length, the thesis's "particle distance"
  double minAngle_deg = 25.0;   ///< refinement angle bound (at most 30°); boundary corners may go below it
  int smoothIterations = 0;     ///< mesh Laplacian smoothing passes after meshing (§3.1.2)
  double smoothLambda = 0.5;    ///< Laplacian step 0 < λ < 1
  /// Relaxation passes of the interior (Steiner) vertices, part of meshing: Delaunay refinement alone gives
  /// Q ≈ 0.91, five passes ≈ 0.96 (docs/meshing.md has the measured trade-off).
  int relaxIterations = 5;
};

/// Triangulates every panel of `doc` and resolves its seams. Outline corners, seam ends, junction points
/// and internal-line end points are mesh vertices; internal lines are mesh edges; boundary edges are never
/// split after the seams are sampled, so both sides of every seam carry the same number of vertices.
/// On invalid input (a self-intersecting outline, a seam on a missing panel, an internal line leaving its
/// panel, an edge length too coarse for a narrow part) the problems go to `diagnostics` with their location
/// and an empty mesh is returned.
GarmentMesh meshPattern(const PatternDocument& doc, const MeshOptions& options = {},
                        Diagnostics* diagnostics = nullptr);

}  // namespace seamster
