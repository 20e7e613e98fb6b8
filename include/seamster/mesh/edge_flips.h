// Lawson edge flips towards the Delaunay triangulation of a 2D mesh: an interior edge whose opposite vertex
// lies inside the circumcircle of its neighbour triangle is replaced by the other diagonal. Vertices do not
// move and none are added, so seams and boundary links stay valid; only edges between two free vertices,
// or a free and a fixed one, are flipped. After 1→3 or 1→6 subdivision this removes the long thin triangles
// that vertex insertion leaves (the idea of √3-subdivision).
#pragma once

#include <vector>

#include "seamster/core/types.h"
#include "seamster/mesh/garment_mesh.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

/// Flips in place until no edge is flippable; an edge with both ends fixed is never flipped. Returns the
/// number of flips.
int flipToDelaunay(const std::vector<Vec2>& points, std::vector<Triangle>& triangles, const std::vector<bool>& fixed);

/// The same on a meshed pattern, with outline and internal-line vertices fixed (their edges stay).
int flipToDelaunay(GarmentMesh& mesh);

}  // namespace seamster
