// Turning a garment into what the renderer draws: its triangles at given 3D positions, each vertex
// coloured by its panel, and its seams as polylines.
#pragma once

#include <vector>

#include "seamster/mesh/garment_mesh.h"
#include "seamster/render/render_scene.h"

namespace seamster {

/// Sets scene.garment, scene.garmentPanel and scene.seamLines from a meshed pattern with vertex i at
/// positions_m[i] (metres; e.g. placedVertices() / 1000 or a solver frame): both sides of every seam become
/// polylines. positions_m must have garment.vertexCount() entries.
void setGarment(RenderScene& scene, const GarmentMesh& garment, const std::vector<Vec3>& positions_m);

/// The seams of a garment known only as triangles with a panel per vertex (as read back from an exported
/// file): every panel-boundary edge whose two ends lie within `tolerance_m` of the ends of a boundary edge
/// of another panel, once per sewn pair, as two-point polylines. Panels laid out flat have none.
std::vector<std::vector<Vec3>> sewnEdges(const TriMesh& garment, const std::vector<int>& panelOf,
                                         double tolerance_m = 0.006);

}  // namespace seamster
