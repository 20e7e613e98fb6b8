#include "seamster/sim/garment_setup.h"

#include <Eigen/Geometry>
#include <algorithm>

#include "seamster/core/units.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/sim/fabric_presets.h"

namespace seamster::sim {
namespace {

constexpr double kDefaultTableThickness_mm = 20.0;

}  // namespace

SimSetup makeGarmentSetup(const PatternDocument& doc, const GarmentMesh& mesh, Diagnostics* diagnostics) {
  SimSetup s;
  const int nv = mesh.vertexCount();
  s.positions.resize(static_cast<size_t>(nv));
  s.flat.resize(static_cast<size_t>(nv));
  s.panelOf = mesh.panelOf;
  s.triangles = mesh.triangles;
  for (int v = 0; v < nv; ++v) {
    const Panel& panel = doc.panels[mesh.panelOf[v]];
    s.flat[v] = mesh.points[v] * units::kMetresPerMillimetre;
    s.positions[v] = placePoint(panel.placement, mesh.points[v]) * units::kMetresPerMillimetre;
  }
  for (size_t p = 0; p < doc.panels.size(); ++p) {
    const Panel& panel = doc.panels[p];
    if (const Fabric* own = doc.findFabric(panel.fabric)) {
      s.panelFabrics.push_back(*own);
    } else if (const auto preset = fabricPreset(panel.fabric)) {
      s.panelFabrics.push_back(*preset);
    } else {
      s.panelFabrics.push_back(defaultFabric());
      if (diagnostics)
        diagnostics->warning("/panels/" + std::to_string(p) + "/fabric",
                             "fabric '" + panel.fabric + "' is neither defined nor a preset; using " +
                                 defaultFabric().name);
    }
    Vec2 grain = panel.grain ? Vec2(panel.grain->to - panel.grain->from) : Vec2(0.0, 1.0);
    s.panelGrain.push_back(grain.norm() > 0.0 ? Vec2(grain.normalized()) : Vec2(0.0, 1.0));
  }
  for (const SeamMatch& m : mesh.seams) s.seams.push_back({m.name, m.kind, m.sideA, m.sideB});
  s.junctions = mesh.junctions;
  s.colliders = sceneColliders(doc.scene);
  s.touchingPanels = touchingPanelPairs(s);
  return s;
}

std::vector<ColliderPtr> sceneColliders(const Scene& scene) {
  std::vector<ColliderPtr> out;
  for (const Obstacle& o : scene.obstacles) {
    const Vec3 centre = o.centre_mm * units::kMetresPerMillimetre;
    const Vec3 axis = o.axis.norm() > 0.0 ? Vec3(o.axis.normalized()) : Vec3::UnitY();
    const double radius = units::mmToM(o.radius_mm);
    switch (o.kind) {
      case ObstacleKind::Cylinder: out.push_back(makeCylinder(centre, axis, radius, units::mmToM(o.height_mm))); break;
      case ObstacleKind::Torus: out.push_back(makeTorus(centre, axis, radius, units::mmToM(o.minor_radius_mm))); break;
      case ObstacleKind::Table: {
        const double thickness = units::mmToM(o.height_mm > 0.0 ? o.height_mm : kDefaultTableThickness_mm);
        out.push_back(makeCylinder(centre - 0.5 * thickness * axis, axis, radius, thickness));
        break;
      }
    }
  }
  return out;
}

std::vector<std::pair<int, int>> touchingPanelPairs(const SimSetup& s, double margin) {
  const int np = static_cast<int>(s.panelFabrics.size());
  std::vector<Eigen::AlignedBox3d> boxes(static_cast<size_t>(np));
  for (int v = 0; v < s.vertexCount(); ++v) boxes[s.panelOf[v]].extend(s.positions[v]);
  std::vector<char> touch(static_cast<size_t>(np * np), 0);
  for (int p = 0; p < np; ++p) {
    touch[p * np + p] = 1;
    for (int q = p + 1; q < np; ++q) {
      Eigen::AlignedBox3d grown = boxes[p];
      grown.min().array() -= margin;
      grown.max().array() += margin;
      if (!boxes[p].isEmpty() && !boxes[q].isEmpty() && grown.intersects(boxes[q])) touch[p * np + q] = 1;
    }
  }
  for (const SeamPairing& seam : s.seams)
    if (!seam.sideA.empty()) {
      const int p = s.panelOf[seam.sideA.front()], q = s.panelOf[seam.sideB.front()];
      touch[std::min(p, q) * np + std::max(p, q)] = 1;
    }
  std::vector<std::pair<int, int>> pairs;
  for (int p = 0; p < np; ++p)
    for (int q = p; q < np; ++q)
      if (touch[p * np + q]) pairs.emplace_back(p, q);
  return pairs;
}

}  // namespace seamster::sim
