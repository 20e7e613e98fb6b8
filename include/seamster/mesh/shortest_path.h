// Shortest paths along mesh edges (thesis §3.1.1, §3.4.1): Dijkstra on the edge graph, edge weight = edge
// length. A seam line or fold line is picked as the path between two vertices, or through several picks
// (the concatenation of the paths between consecutive picks). Restricted to boundary edges, the path follows
// the outline, so a convex boundary curve is found from its two end points alone (the thesis's §8.3 wish).
#pragma once

#include <vector>

#include "seamster/core/types.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

enum class PathEdges {
  All,       ///< any mesh edge
  Boundary,  ///< only edges with one incident triangle
};

/// Vertices from `from` to `to` inclusive along the shortest edge path; empty when `to` cannot be reached
/// (or an index is out of range). from == to gives {from}.
std::vector<int> shortestPath(const TriMesh& mesh, int from, int to, PathEdges edges = PathEdges::All);
/// The same on a 2D mesh (e.g. GarmentMesh::points and triangles).
std::vector<int> shortestPath(const std::vector<Vec2>& points, const std::vector<Triangle>& triangles, int from,
                              int to, PathEdges edges = PathEdges::All);

/// Through every pick in order; each joint appears once. Empty when any leg cannot be found.
std::vector<int> shortestPathThrough(const TriMesh& mesh, const std::vector<int>& picks,
                                     PathEdges edges = PathEdges::All);
std::vector<int> shortestPathThrough(const std::vector<Vec2>& points, const std::vector<Triangle>& triangles,
                                     const std::vector<int>& picks, PathEdges edges = PathEdges::All);

/// Length of the polyline through `path`'s vertices.
double pathLength(const TriMesh& mesh, const std::vector<int>& path);
double pathLength(const std::vector<Vec2>& points, const std::vector<int>& path);

/// A 2D mesh as a TriMesh in the plane z = 0 (for the functions here and export).
TriMesh planarTriMesh(const std::vector<Vec2>& points, const std::vector<Triangle>& triangles);

}  // namespace seamster
