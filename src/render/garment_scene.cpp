#include "seamster/render/garment_scene.h"

#include "seamster/core/units.h"
#include "seamster/pattern/panel_geometry.h"

namespace seamster {

std::vector<Vec3> placedPanelPositions(const GarmentMesh& garment, const PatternDocument& doc) {
  std::vector<Vec3> positions(garment.points.size(), Vec3::Zero());
  for (const PanelMeshInfo& info : garment.panels) {
    const Panel* panel = doc.findPanel(info.name);
    if (!panel) continue;
    for (int v = info.firstVertex; v < info.firstVertex + info.vertexCount; ++v)
      positions[static_cast<std::size_t>(v)] = units::kMetresPerMillimetre * placePoint(panel->placement, garment.points[static_cast<std::size_t>(v)]);
  }
  return positions;
}

void setGarment(RenderScene& scene, const GarmentMesh& garment, const std::vector<Vec3>& positions_m) {
  scene.garment.vertices = positions_m;
  scene.garment.triangles = garment.triangles;
  scene.garmentPanel = garment.panelOf;
  scene.seamLines.clear();
  const auto polyline = [&](const std::vector<int>& side) {
    std::vector<Vec3> line;
    for (int v : side)
      if (v >= 0 && static_cast<std::size_t>(v) < positions_m.size()) line.push_back(positions_m[static_cast<std::size_t>(v)]);
    return line;
  };
  for (const SeamMatch& seam : garment.seams) {
    scene.seamLines.push_back(polyline(seam.sideA));
    scene.seamLines.push_back(polyline(seam.sideB));
  }
}

}  // namespace seamster
