// Turning a meshed pattern into what the renderer draws: its triangles at given 3D positions, each
// vertex coloured by its panel, and both sides of every seam as polylines.
#pragma once

#include <vector>

#include "seamster/mesh/garment_mesh.h"
#include "seamster/pattern/document.h"
#include "seamster/render/render_scene.h"

namespace seamster {

/// Every mesh vertex at its panel's 2D placement in 3D (Placement: mm, converted to metres): the
/// garment laid out around the body before sewing. A panel missing from `doc` stays at the origin.
std::vector<Vec3> placedPanelPositions(const GarmentMesh& garment, const PatternDocument& doc);

/// Sets scene.garment, scene.garmentPanel and scene.seamLines from `garment` with vertex i at
/// positions_m[i] (metres; e.g. placedPanelPositions() or a solver frame). positions_m must have
/// garment.vertexCount() entries.
void setGarment(RenderScene& scene, const GarmentMesh& garment, const std::vector<Vec3>& positions_m);

}  // namespace seamster
