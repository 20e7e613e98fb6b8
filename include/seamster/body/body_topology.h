// Topology checks and repairs a body mesh needs before it can be measured or used for collision: a
// body must be one closed, manifold, outward-oriented surface, or cross-sections and inside tests lie.
#pragma once

#include "seamster/mesh/tri_mesh.h"

namespace seamster {

/// Edge statistics of a triangle mesh (an edge is an unordered vertex pair).
struct EdgeTopology {
  int boundaryEdges = 0;     ///< edges used by one triangle: the rims of holes
  int nonManifoldEdges = 0;  ///< edges used by three or more triangles
  int holes = 0;             ///< closed loops of boundary edges
  Vec3 firstBoundaryPoint = Vec3::Zero();     ///< midpoint of one boundary edge (for messages)
  Vec3 firstNonManifoldPoint = Vec3::Zero();  ///< midpoint of one non-manifold edge
};

EdgeTopology edgeTopology(const TriMesh& mesh);

/// Removes triangles with a repeated vertex or zero area, then vertices no triangle uses.
/// Returns the number of triangles removed.
int removeDegenerateTriangles(TriMesh& mesh);

/// Keeps only the connected component (by shared vertices) with the largest surface area.
/// Returns the number of components the mesh had.
int keepLargestComponent(TriMesh& mesh);

/// Gives each fan of triangles around a vertex its own copy of the vertex where several fans meet at
/// one point (a "pinched" vertex, e.g. two vertices of a file welded because they coincide), so the
/// surface is a 2-manifold. Returns the number of vertices added.
int splitPinchedVertices(TriMesh& mesh);

/// Signed volume enclosed by the triangles (positive when they face outward); exact only for a
/// closed mesh.
double signedVolume(const TriMesh& mesh);

/// Total triangle area.
double surfaceArea(const TriMesh& mesh);

/// Makes the triangle winding consistent across every manifold edge, then outward (positive
/// volume). Returns the number of triangles flipped, or -1 if the surface cannot be oriented (a
/// Moebius-like surface). Expects a manifold mesh.
int orientOutward(TriMesh& mesh);

}  // namespace seamster
