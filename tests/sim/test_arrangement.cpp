// Automatic pre-positioning on arrangement cylinders, with known answers: the cylinders bound the default
// mannequin (a circle around a section is at least its tape girth long), every placed vertex lies at the
// cylinder radius plus the offset from its axis, front panels in front of the body and back panels behind
// it, nothing inside the body; names put sleeves on the arms and halves beside the centre line; and a
// two-panel skirt with no placement at all, arranged and sewn, closes every seam and settles; skirt panels too
// wide for the cylinder go onto a cone without stretch, other panels too wide to sit side by side one layer apart.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <memory>

#include "seamster/body/distance_field.h"
#include "seamster/body/measure.h"
#include "seamster/io/body_import.h"
#include "seamster/sim/arrangement.h"
#include "seamster/sim/body_collider.h"
#include "seamster/sim/garment_measures.h"
#include "seamster/sim/solver.h"
#include "sim_test_scenes.h"

namespace seamster::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Mannequin {
  TriMesh mesh;
  BodyMeasurement measured;
  ArrangementCylinders cylinders;
};

// The default mannequin, measured and with its cylinders, loaded once for the whole file.
const Mannequin* mannequin() {
  static const std::unique_ptr<Mannequin> loaded = []() -> std::unique_ptr<Mannequin> {
    const std::filesystem::path path = std::filesystem::path(SEAMSTER_BODIES) / "mannequin_size38.obj";
    if (!std::filesystem::exists(path)) return nullptr;
    BodyLoad load = loadBody(path);
    if (!load.body) return nullptr;
    auto m = std::make_unique<Mannequin>();
    m->mesh = load.body->mesh;
    Diagnostics diag;
    auto measured = measureBody(m->mesh, diag);
    if (!measured) return nullptr;
    m->measured = *measured;
    auto cylinders = arrangementCylinders(m->mesh, measured->landmarks, diag);
    if (!cylinders) return nullptr;
    m->cylinders = *cylinders;
    return m;
  }();
  return loaded.get();
}

PatternDocument withoutPlacements(PatternDocument doc) {
  for (Panel& p : doc.panels) p.placement = Placement{};
  return doc;
}

// A rectangle panel w × h mm with its bottom edge on y = 0, centred on x = 0.
Panel rectangle(const std::string& name, double w, double h) {
  Panel p;
  p.name = name;
  p.fabric = defaultFabric().name;
  const Vec2 a(-0.5 * w, 0.0), b(0.5 * w, 0.0), c(0.5 * w, h), d(-0.5 * w, h);
  p.outline = {Bezier{{a, b}}, Bezier{{b, c}}, Bezier{{c, d}}, Bezier{{d, a}}};
  return p;
}

// A document titled `title` of w × h mm rectangles with these names, in cotton shirting.
PatternDocument namedRectangles(const std::string& title, std::initializer_list<const char*> names, double w, double h) {
  PatternDocument doc;
  doc.metadata.title = title;
  doc.fabrics.push_back(defaultFabric());
  for (const char* name : names) doc.panels.push_back(rectangle(name, w, h));
  return doc;
}

SimSetup meshedSetup(const PatternDocument& doc, double edge_mm) {
  MeshOptions meshOptions;
  meshOptions.edgeLength_mm = edge_mm;
  return makeGarmentSetup(doc, meshPattern(doc, meshOptions));
}

Vec3 panelCentroid(const SimSetup& s, int panel) {
  Vec3 sum = Vec3::Zero();
  int n = 0;
  for (int v = 0; v < s.vertexCount(); ++v)
    if (s.panelOf[v] == panel) {
      sum += s.positions[v];
      ++n;
    }
  return sum / n;
}

TEST(Arrangement, CylindersBoundTheMannequin) {
  const Mannequin* m = mannequin();
  if (!m) GTEST_SKIP() << "default mannequin absent from " SEAMSTER_BODIES;
  const ArrangementCylinder& torso = m->cylinders[BodyPart::Torso];
  // A circle around a section is at least as long as the tape around it (the section's convex hull).
  const double hip = m->measured.sizes.hip_girth * 1e-3, bust = m->measured.sizes.bust_girth * 1e-3;
  EXPECT_GE(2.0 * kPi * torso.radius, std::max(hip, bust));
  EXPECT_LT(torso.radius, 0.3);
  EXPECT_NEAR(torso.axis.dot(Vec3::UnitY()), -1.0, 1e-12);
  // Arms and legs: thinner than the torso, axes pointing down and out to their own side.
  for (BodyPart part : {BodyPart::LeftArm, BodyPart::RightArm, BodyPart::LeftLeg, BodyPart::RightLeg}) {
    const ArrangementCylinder& c = m->cylinders[part];
    EXPECT_GT(c.radius, 0.02) << toString(part);
    EXPECT_LT(c.radius, torso.radius) << toString(part);
    EXPECT_LT(c.axis.y(), -0.5) << toString(part);
    EXPECT_NEAR(c.front.dot(c.axis), 0.0, 1e-12);
    EXPECT_NEAR(c.side.dot(c.axis), 0.0, 1e-12);
  }
  EXPECT_GT(m->cylinders[BodyPart::LeftArm].axis.x(), 0.3);
  EXPECT_LT(m->cylinders[BodyPart::RightArm].axis.x(), -0.3);
  EXPECT_GT(m->cylinders[BodyPart::LeftLeg].origin.x(), torso.origin.x());
  EXPECT_LT(m->cylinders[BodyPart::RightLeg].origin.x(), torso.origin.x());
}

TEST(Arrangement, TheSkirtWithoutPlacementsWrapsTheTorsoOutsideTheBody) {
  const Mannequin* m = mannequin();
  if (!m) GTEST_SKIP() << "default mannequin absent from " SEAMSTER_BODIES;
  PatternDocument doc;
  SimSetup s = testing::patternSetup("skirt_two_panel.json", 30.0, &doc);
  ASSERT_GT(s.vertexCount(), 0);
  doc = withoutPlacements(doc);
  ASSERT_TRUE(hasNoPlacement(doc));
  const ArrangeOptions options;
  Diagnostics diag;
  arrangePanels(s, doc, m->cylinders, options, &diag);
  EXPECT_TRUE(diag.items().empty());
  const ArrangementCylinder& torso = m->cylinders[BodyPart::Torso];
  for (const Vec3& p : s.positions) EXPECT_NEAR(torso.distanceFromAxis(p), torso.radius + options.offset, 1e-9);
  // "front" faces +z, "back" −z; the waist (the panels' top edge) on the mannequin's waist line.
  ASSERT_EQ(doc.panels[0].name, "front");
  EXPECT_GT(panelCentroid(s, 0).z(), torso.origin.z() + 0.1);
  EXPECT_LT(panelCentroid(s, 1).z(), torso.origin.z() - 0.1);
  double top = -1.0;
  for (const Vec3& p : s.positions) top = std::max(top, p.y());
  EXPECT_NEAR(top, m->measured.landmarks.waistHeight, 1e-9);
  // Nothing starts inside the body, nor within the skin offset of it.
  const DistanceField field = DistanceField::build(m->mesh);
  for (const Vec3& p : s.positions) EXPECT_GT(field.distance(p), s.collision.skinOffset);
}

TEST(Arrangement, NamesPutSleevesOnTheArmsAndHalvesBesideTheCentreLine) {
  const Mannequin* m = mannequin();
  if (!m) GTEST_SKIP() << "default mannequin absent from " SEAMSTER_BODIES;
  const PatternDocument doc = namedRectangles("test shirt", {"left_ftorso", "right_ftorso", "left_btorso", "right_btorso",
                                                             "left_sleeve_f", "right_sleeve_b", "skirt_front", "wb_back"},
                                              200.0, 150.0);
  MeshOptions meshOptions;
  meshOptions.edgeLength_mm = 30.0;
  const GarmentMesh mesh = meshPattern(doc, meshOptions);
  ASSERT_EQ(mesh.panels.size(), 8U);
  SimSetup s = makeGarmentSetup(doc, mesh);
  const std::vector<PanelSlot> slots = choosePanelSlots(doc, s, m->cylinders);
  ASSERT_EQ(slots.size(), 8U);
  EXPECT_EQ(slots[0].part, BodyPart::Torso);
  EXPECT_EQ(slots[0].hang, PanelHang::FromNeck);
  EXPECT_EQ(slots[4].part, BodyPart::LeftArm);
  EXPECT_EQ(slots[5].part, BodyPart::RightArm);
  EXPECT_EQ(slots[6].hang, PanelHang::FromWaist);
  EXPECT_EQ(slots[7].hang, PanelHang::AboveWaist);
  const ArrangeOptions options;
  arrangePanels(s, doc, m->cylinders, options);
  const ArrangementCylinder& torso = m->cylinders[BodyPart::Torso];
  const double eps = 1e-9;
  for (int v = 0; v < s.vertexCount(); ++v) {
    const int p = s.panelOf[v];
    const ArrangementCylinder& c = m->cylinders[slots[p].part];
    EXPECT_NEAR(c.distanceFromAxis(s.positions[v]), c.radius + options.offset, 1e-9) << doc.panels[p].name;
    // The halves meet at the centre line: the left front lies on the body's left (+x) of it, in front.
    const double sideOf[4] = {1.0, -1.0, 1.0, -1.0}, faceOf[4] = {1.0, 1.0, -1.0, -1.0};
    const Vec3 off = s.positions[v] - torso.origin;
    if (p < 4) {
      EXPECT_GT(sideOf[p] * off.x(), -eps) << doc.panels[p].name;
      EXPECT_GT(faceOf[p] * off.z(), 0.0) << doc.panels[p].name;
    }
  }
  // The sleeves hang on their own arms, out beside the torso.
  EXPECT_GT(panelCentroid(s, 4).x(), torso.origin.x() + 0.1);
  EXPECT_LT(panelCentroid(s, 5).x(), torso.origin.x() - 0.1);
  // The sleeve front faces forwards around its arm, the back half backwards.
  EXPECT_GT(panelCentroid(s, 4).z(), m->cylinders[BodyPart::LeftArm].origin.z());
  EXPECT_LT(panelCentroid(s, 5).z(), m->cylinders[BodyPart::RightArm].origin.z());
  // The waistband sits just above the waist line, the skirt just below it.
  double wbLow = 1e9, skirtHigh = -1e9;
  for (int v = 0; v < s.vertexCount(); ++v) {
    if (s.panelOf[v] == 7) wbLow = std::min(wbLow, s.positions[v].y());
    if (s.panelOf[v] == 6) skirtHigh = std::max(skirtHigh, s.positions[v].y());
  }
  EXPECT_NEAR(wbLow, m->measured.landmarks.waistHeight, 1e-9);
  EXPECT_NEAR(skirtHigh, m->measured.landmarks.waistHeight, 1e-9);
}

TEST(Arrangement, AHoodStandsUpFromTheNeckBase) {
  const Mannequin* m = mannequin();
  if (!m) GTEST_SKIP() << "default mannequin absent from " SEAMSTER_BODIES;
  const PatternDocument doc = namedRectangles("test hoody", {"left_ftorso", "left_hood", "right_hood"}, 200.0, 300.0);
  SimSetup s = meshedSetup(doc, 30.0);
  const std::vector<PanelSlot> slots = choosePanelSlots(doc, s, m->cylinders);
  ASSERT_EQ(slots.size(), 3U);
  EXPECT_EQ(slots[0].hang, PanelHang::FromNeck);
  EXPECT_EQ(slots[1].hang, PanelHang::AboveNeck);
  EXPECT_EQ(slots[2].hang, PanelHang::AboveNeck);
  arrangePanels(s, doc, m->cylinders, ArrangeOptions{});
  // Measured along the torso axis from the neck base (positive = down): the bodice hangs below it, each
  // hood half rises 300 mm above it, one on each side of the head.
  const ArrangementCylinder& torso = m->cylinders[BodyPart::Torso];
  std::array<double, 3> highest{1e9, 1e9, 1e9}, lowest{-1e9, -1e9, -1e9};
  for (int v = 0; v < s.vertexCount(); ++v) {
    const double down = (s.positions[v] - torso.origin).dot(torso.axis);
    highest[s.panelOf[v]] = std::min(highest[s.panelOf[v]], down);
    lowest[s.panelOf[v]] = std::max(lowest[s.panelOf[v]], down);
  }
  EXPECT_NEAR(highest[0], 0.0, 1e-9);
  for (int p : {1, 2}) {
    EXPECT_NEAR(lowest[p], 0.0, 1e-9) << doc.panels[p].name;
    EXPECT_NEAR(highest[p], -0.3, 1e-9) << doc.panels[p].name;
  }
  EXPECT_GT((panelCentroid(s, 1) - torso.origin).dot(torso.side), 0.05);
  EXPECT_LT((panelCentroid(s, 2) - torso.origin).dot(torso.side), -0.05);
}

// Two 800 mm wide panels, too wide together for the torso cylinder (about 1300 mm round), hung as `title` says.
SimSetup twoWidePanels(const Mannequin& m, const std::string& title, Diagnostics& diag, PatternDocument& doc) {
  doc.metadata.title = title;
  doc.fabrics.push_back(defaultFabric());
  doc.panels = {rectangle("front", 800.0, 300.0), rectangle("back", 800.0, 300.0)};
  SimSetup s = meshedSetup(doc, 40.0);
  arrangePanels(s, doc, m.cylinders, ArrangeOptions{}, &diag);
  return s;
}

TEST(Arrangement, WideSkirtPanelsGoOntoAConeWithoutStretchOrOverlap) {
  const Mannequin* m = mannequin();
  if (!m) GTEST_SKIP() << "default mannequin absent from " SEAMSTER_BODIES;
  Diagnostics diag;
  PatternDocument doc;
  const SimSetup s = twoWidePanels(*m, "wide skirt", diag, doc);
  ASSERT_GT(s.vertexCount(), 0);
  ASSERT_EQ(diag.items().size(), 1U);
  EXPECT_NE(diag.items()[0].message.find("cone"), std::string::npos) << diag.items()[0].message;
  // A cone is developable: every edge keeps its flat length, up to the chord of its curve (edges 40 mm on a
  // radius over 200 mm: under 0.2 %).
  for (const Triangle& t : s.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const double flat = (s.flat[a] - s.flat[b]).norm(), placed = (s.positions[a] - s.positions[b]).norm();
      EXPECT_NEAR(placed, flat, 5e-3 * flat);
    }
  // Side by side, not overlapping: the front stays in front of the axis, the back behind it.
  const ArrangementCylinder& torso = m->cylinders[BodyPart::Torso];
  for (int v = 0; v < s.vertexCount(); ++v)
    EXPECT_GT((s.panelOf[v] == 0 ? 1.0 : -1.0) * (s.positions[v].z() - torso.origin.z()), -1e-6);
  // Each panel's top centre sits on the waist line at the cylinder's radius plus the offset.
  int topCentres = 0;
  for (int v = 0; v < s.vertexCount(); ++v)
    if (std::abs(s.flat[v].x()) < 1e-9 && std::abs(s.flat[v].y() - 0.3) < 1e-9) {
      ++topCentres;
      EXPECT_NEAR(torso.distanceFromAxis(s.positions[v]), torso.radius + ArrangeOptions{}.offset, 1e-9);
      EXPECT_NEAR(s.positions[v].y(), m->measured.landmarks.waistHeight, 1e-9);
    }
  EXPECT_EQ(topCentres, 2);
}

TEST(Arrangement, OverlappingPanelsOffTheWaistGoOneLayerApart) {
  const Mannequin* m = mannequin();
  if (!m) GTEST_SKIP() << "default mannequin absent from " SEAMSTER_BODIES;
  Diagnostics diag;
  PatternDocument doc;
  const SimSetup s = twoWidePanels(*m, "wide top", diag, doc);  // hung from the neck: no cone
  ASSERT_GT(s.vertexCount(), 0);
  ASSERT_EQ(diag.items().size(), 1U);
  EXPECT_EQ(diag.items()[0].severity, Severity::Warning);
  const ArrangeOptions options;
  const ArrangementCylinder& torso = m->cylinders[BodyPart::Torso];
  const double r = torso.radius + options.offset;
  for (int v = 0; v < s.vertexCount(); ++v)
    EXPECT_NEAR(torso.distanceFromAxis(s.positions[v]), s.panelOf[v] == 0 ? r : r + options.layerGap, 1e-9);
}

TEST(Arrangement, PlacedPanelsKeepTheirDirection) {
  const Mannequin* m = mannequin();
  if (!m) GTEST_SKIP() << "default mannequin absent from " SEAMSTER_BODIES;
  // The ten gores have no side in their names; their placements turn them 36° apart around the body.
  PatternDocument doc;
  SimSetup s = testing::patternSetup("scenes/skirt_ten_panel.json", 40.0, &doc);
  ASSERT_EQ(doc.panels.size(), 10U);
  const std::vector<PanelSlot> slots = choosePanelSlots(doc, s, m->cylinders);
  for (int p = 0; p < 10; ++p) {
    const double expected = std::remainder(p * kPi / 5.0, 2.0 * kPi);
    EXPECT_NEAR(std::remainder(slots[p].azimuth - expected, 2.0 * kPi), 0.0, 0.02) << doc.panels[p].name;
    EXPECT_EQ(slots[p].reason, "placement");
  }
}

// Sews `relativePath` with every placement reset to the identity and the panels arranged on the mannequin.
FramePtr sewArranged(const Mannequin& m, const std::string& relativePath, int maxFrames, GarmentMeasures& measures,
                     std::vector<std::string>& warnings) {
  PatternDocument doc;
  SimSetup s = testing::patternSetup(relativePath, 30.0, &doc);
  arrangePanels(s, withoutPlacements(doc), m.cylinders);
  s.colliders.push_back(makeBodyCollider(std::make_shared<const DistanceField>(DistanceField::build(m.mesh))));
  s.stop.maxFrames = maxFrames;
  Solver solver(s);
  const FramePtr f = solver.run();
  measures = measureGarment(solver, *f);
  warnings = solver.warnings();
  return f;
}

TEST(Arrangement, AFittingSkirtWithoutPlacementsSewsShutAndSettlesOnTheMannequin) {
  const Mannequin* m = mannequin();
  if (!m) GTEST_SKIP() << "default mannequin absent from " SEAMSTER_BODIES;
  GarmentMeasures g;
  std::vector<std::string> warnings;
  const FramePtr f = sewArranged(*m, "scenes/skirt_two_panel_on_body.json", 600, g, warnings);
  EXPECT_EQ(f->status, SimStatus::Settled) << toString(f->status);
  EXPECT_EQ(g.openSeamPairs, 0);
  EXPECT_LE(g.seamGapMax, 1e-3);
  EXPECT_EQ(g.penetratingVertices, 0);
  EXPECT_EQ(g.selfIntersections, 0);
  EXPECT_LE(g.strainP95, 0.03);
  for (const std::string& w : warnings) ADD_FAILURE() << "warning: " << w;
}

}  // namespace
}  // namespace seamster::sim
