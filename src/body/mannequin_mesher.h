// Polygonising the mannequin's implicit surface into a closed manifold triangle mesh (CGAL's surface
// mesher, Boissonnat–Oudot Delaunay refinement, with the manifold tag). Internal to the body module.
#pragma once

#include "mannequin_shape.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster::mannequin {

/// The surface value(p) = 0 meshed with Delaunay balls of radius ≤ facetSize_mm and facets within
/// facetDistance_mm of the surface; `inside` must be a point inside the body. Output in METRES,
/// triangles oriented outward.
TriMesh polygonise(const BodyShape& shape, const Vec3& inside_mm, double facetSize_mm, double facetDistance_mm);

}  // namespace seamster::mannequin
