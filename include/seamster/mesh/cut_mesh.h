// Splitting a mesh along a path of its edges into two submeshes (thesis §3.3.4): each side keeps its own copy
// of the path's vertices, so both carry the same vertex count along the cut and can be sewn back pairwise;
// each side is then smoothed with its boundary (the cut included) fixed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "seamster/mesh/tri_mesh.h"

namespace seamster {

struct MeshCut {
  TriMesh left, right;                      ///< left: the side to the left of the path's direction
  std::vector<int> leftCut, rightCut;       ///< the path's vertices in path order, in each submesh (equal sizes)
  std::vector<int> leftOrigin, rightOrigin; ///< #V of each submesh: the original vertex index
};

/// `path`: consecutive vertices joined by mesh edges, running from boundary to boundary (or around a loop)
/// so that it separates the triangles on its two sides. Returns nothing, saying why in `error`, when the path
/// is not an edge path or does not cut the mesh in two.
std::optional<MeshCut> cutAlongPath(const TriMesh& mesh, const std::vector<int>& path, int smoothIterations = 0,
                                    double lambda = 0.5, std::string* error = nullptr);

}  // namespace seamster
