#include "arrange_around_body.h"

#include <algorithm>

#include "placement_fit.h"
#include "seamster/body/landmarks.h"
#include "seamster/core/units.h"
#include "seamster/sim/arrangement.h"
#include "seamster/sim/garment_setup.h"

namespace seamster::app {

namespace {

constexpr int kMaxPushes = 40;

double nearestSkin(const std::vector<Vec3>& points_m, const sim::Collider& collider) {
  double d = 1e9;
  for (const Vec3& p : points_m) d = std::min(d, collider.sample(p).distance);
  return d;
}

}  // namespace

Arrangement arrangeAroundBody(const PatternDocument& doc, const GarmentMesh& mesh, const TriMesh& body,
                              const sim::Collider& collider, double clearance) {
  Arrangement out;
  const std::optional<BodyLandmarks> landmarks = findLandmarks(body, out.diagnostics);
  if (!landmarks) return out;
  const std::optional<sim::ArrangementCylinders> cylinders =
      sim::arrangementCylinders(body, *landmarks, out.diagnostics);
  if (!cylinders) return out;
  Diagnostics setupMessages;  // already reported when the scene was built
  sim::SimSetup setup = sim::makeGarmentSetup(doc, mesh, &setupMessages);
  sim::arrangePanels(setup, doc, *cylinders, {}, &out.diagnostics);

  const sim::ArrangementCylinder& torso = (*cylinders)[sim::BodyPart::Torso];
  PatternDocument arranged = doc;
  for (const PanelMeshInfo& info : mesh.panels) {
    const int panel = doc.panelIndex(info.name);
    if (panel < 0 || info.vertexCount < 3) continue;
    std::vector<Vec3> flat, bent;
    for (int v = info.firstVertex; v < info.firstVertex + info.vertexCount; ++v) {
      const Vec2& p = mesh.points[static_cast<std::size_t>(v)];
      flat.emplace_back(p.x(), p.y(), 0.0);
      bent.push_back(setup.positions[static_cast<std::size_t>(v)] * units::kMillimetresPerMetre);
    }
    RigidMotion motion = bestRigidMotion(flat, bent);
    // Straight out from the torso's axis through the panel's centre, until the nearest vertex has the
    // clearance. A step of the shortfall never overshoots: moving by s changes no distance by more than s.
    std::vector<Vec3> placed_m(flat.size());
    Vec3 centre = Vec3::Zero();
    for (std::size_t i = 0; i < flat.size(); ++i) {
      placed_m[i] = motion.apply(flat[i]) * units::kMetresPerMillimetre;
      centre += placed_m[i];
    }
    centre /= static_cast<double>(placed_m.size());
    Vec3 out_dir = centre - torso.origin;
    out_dir -= out_dir.dot(torso.axis) * torso.axis;
    out_dir = out_dir.norm() > 1e-9 ? Vec3(out_dir.normalized()) : torso.front;
    for (int push = 0; push < kMaxPushes; ++push) {
      const double shortfall = clearance - nearestSkin(placed_m, collider);
      if (shortfall <= 0.0) break;
      const Vec3 step = (shortfall + 1e-3) * out_dir;
      for (Vec3& p : placed_m) p += step;
      motion.translation += step * units::kMillimetresPerMetre;
    }
    if (nearestSkin(placed_m, collider) < clearance)
      out.diagnostics.warning("/panels/" + std::to_string(panel),
                              "panel '" + info.name + "' could not be moved clear of the body");
    arranged.panels[static_cast<std::size_t>(panel)].placement = placementOf(motion.rotation, motion.translation);
  }
  out.document = std::move(arranged);
  return out;
}

}  // namespace seamster::app
