#include "seamster/mesh/mesh_report.h"

#include <algorithm>
#include <cmath>

#include "seamster/pattern/panel_geometry.h"

namespace seamster {

MeshReport reportMesh(const GarmentMesh& mesh) {
  MeshReport r;
  for (const PanelMeshInfo& info : mesh.panels) {
    const auto first = mesh.triangles.begin() + info.firstTriangle;
    const std::vector<Triangle> triangles(first, first + info.triangleCount);
    r.panels.push_back({info.name, info.vertexCount, info.triangleCount, meshQuality(mesh.points, triangles)});
  }
  for (const SeamMatch& m : mesh.seams) {
    SeamReport s;
    s.name = m.name;
    s.kind = m.kind;
    s.lengthA_mm = m.lengthA_mm;
    s.lengthB_mm = m.lengthB_mm;
    const double longer = std::max(m.lengthA_mm, m.lengthB_mm);
    s.mismatch_pct = longer > 0.0 ? 100.0 * std::abs(m.lengthA_mm - m.lengthB_mm) / longer : 0.0;
    s.verticesA = static_cast<int>(m.sideA.size());
    s.verticesB = static_cast<int>(m.sideB.size());
    r.seamPairs += std::min(s.verticesA, s.verticesB);
    r.seams.push_back(s);
  }
  r.vertices = mesh.vertexCount();
  r.triangles = mesh.triangleCount();
  r.junctions = static_cast<int>(mesh.junctions.size());
  return r;
}

std::vector<Vec3> placedVertices(const GarmentMesh& mesh, const PatternDocument& doc) {
  std::vector<Vec3> out(mesh.points.size());
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    const std::string& name = mesh.panels[static_cast<std::size_t>(mesh.panelOf[v])].name;
    out[v] = placePoint(doc.findPanel(name)->placement, mesh.points[v]);
  }
  return out;
}

}  // namespace seamster
