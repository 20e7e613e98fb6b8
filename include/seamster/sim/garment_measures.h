// The measures of a finished run (thesis §4.6 and the acceptance checks): seam gap, open pairs,
// penetration of the colliders, exactly tested self-intersections of the sewn mesh, and strain
// (edge length / rest − 1) over the structural springs. Also the sewn garment as one merged mesh (§4.4.1:
// once every seam is closed, coincident points become one vertex).
#pragma once

#include <string>
#include <vector>

#include "seamster/mesh/tri_mesh.h"
#include "seamster/sim/sim_frame.h"
#include "seamster/sim/solver.h"

namespace seamster::sim {

/// A seam some of whose pairs are still apart at the end: which, how many, how far, and where (so a pattern
/// maker can find it on the body: the midpoint of its widest pair).
struct OpenSeam {
  std::string name;
  int openPairs = 0;
  double gapMax = 0.0;  ///< m
  Vec3 widestAt = Vec3::Zero();  ///< m
};

struct GarmentMeasures {
  double seamGapMax = 0.0;   ///< m
  double seamGapMean = 0.0;  ///< m
  int openSeamPairs = 0;
  std::vector<OpenSeam> openSeams;  ///< in the setup's seam order, only those with an open pair
  int penetratingVertices = 0;   ///< vertices inside a collider's surface (signed distance < 0)
  double penetrationMax = 0.0;   ///< m, deepest of them
  int selfIntersections = 0;     ///< pairs of triangles of the merged mesh, sharing no vertex, that intersect
  double strainMean = 0.0, strainP95 = 0.0, strainMax = 0.0;  ///< of l/L − 1 over structural springs
};

/// The sewn mesh: welded vertices become one (the lowest index of each weld group keeps its place in
/// `vertexMap`, #V old → new), triangles that collapsed are dropped.
TriMesh mergedGarmentMesh(const Solver& solver, const SimFrame& frame, std::vector<int>* vertexMap = nullptr);

/// Exact triangle–triangle intersection count (CGAL's exact predicates) over triangle pairs sharing no vertex.
int countSelfIntersections(const TriMesh& mesh);

GarmentMeasures measureGarment(const Solver& solver, const SimFrame& frame);

/// Dihedral angle (radians, π = flat) between the two triangles on either side of the seam edge a–b of
/// the merged mesh: how round (near π) or creased a seam is (§4.5). Averaged over the seam's edges.
double meanSeamDihedral(const Solver& solver, const SimFrame& frame, const SeamPairing& seam);

}  // namespace seamster::sim
