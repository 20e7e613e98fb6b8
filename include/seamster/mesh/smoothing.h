// Laplacian smoothing (thesis §3.1.2, §3.1.3). Mesh: X ← X + λ·((1/n) Σ P_i − X) over the n edge neighbours,
// iterated, with chosen vertices fixed (boundary, seams, fold lines). Curve: X ← X + λ·(½(X_prev + X_next) − X)
// with the end points fixed.
#pragma once

#include <vector>

#include "seamster/core/types.h"
#include "seamster/mesh/garment_mesh.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

/// Smooths a 2D mesh in place, one vertex after the other. fixed[v] keeps v still. A move is kept only when
/// the summed quality q of the vertex's triangles does not fall and none of them turns clockwise, so the mesh
/// stays valid and its quality Q = mean q never falls.
void smoothLaplacian(std::vector<Vec2>& points, const std::vector<Triangle>& triangles,
                     const std::vector<bool>& fixed, double lambda, int iterations);
/// Smooths a 3D mesh in place, with the same quality guard (no fold test: a surface has no orientation).
void smoothLaplacian(TriMesh& mesh, const std::vector<bool>& fixed, double lambda, int iterations);

/// Smooths a meshed pattern's 2D points with every outline (hence seam) and internal-line vertex fixed.
void smoothGarment(GarmentMesh& mesh, double lambda, int iterations);

/// Smooths an open polyline in place, end points fixed.
void smoothCurve(std::vector<Vec3>& points, double lambda, int iterations);
void smoothCurve(std::vector<Vec2>& points, double lambda, int iterations);

}  // namespace seamster
