// The thesis's scenes (§4.5) end to end: pattern → mesh (coarse, 25–30 mm edges) → sew → measures.
// Acceptance: settled, every seam closed (gap ≤ 1 mm), nothing inside a collider, no self-intersection,
// strain p95 ≤ 3 %; and the five-spring seam is rounder than the constraint method's crease.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "seamster/body/distance_field.h"
#include "seamster/io/body_import.h"
#include "seamster/sim/body_collider.h"
#include "seamster/sim/garment_measures.h"
#include "seamster/sim/solver.h"
#include "sim/sim_test_scenes.h"

namespace seamster::sim {
namespace {

void expectAcceptable(const Solver& solver, const FramePtr& f, const char* scene) {
  EXPECT_EQ(f->status, SimStatus::Settled) << scene;
  const GarmentMeasures m = measureGarment(solver, *f);
  EXPECT_LE(m.seamGapMax, 1e-3) << scene;
  EXPECT_EQ(m.openSeamPairs, 0) << scene;
  EXPECT_EQ(m.penetratingVertices, 0) << scene << ", deepest " << m.penetrationMax;
  EXPECT_EQ(m.selfIntersections, 0) << scene;
  EXPECT_LE(m.strainP95, 0.03) << scene;
}

TEST(Scenes, FourPiecesSewnInAPlaneMeetAtTheCentre) {
  SimSetup s = testing::patternSetup("scenes/four_pieces_plane.json", 25.0);
  ASSERT_GT(s.vertexCount(), 0);
  s.gravity = Vec3::Zero();  // sewn in the plane, as in the thesis
  Solver solver(s);
  const FramePtr f = solver.run();
  expectAcceptable(solver, f, "four pieces, plane");
  for (const Vec3& p : f->positions) EXPECT_LT(std::abs(p.z()), 1e-3);
}

TEST(Scenes, FiveSpringSewingRoundsTheSeamWhereTheConstraintMethodCreasesIt) {
  double dihedral[2] = {0.0, 0.0};
  for (SewingMethod method : {SewingMethod::FiveSpring, SewingMethod::ConstraintForce}) {
    SimSetup s = testing::patternSetup("scenes/four_pieces_3d.json", 25.0);
    ASSERT_GT(s.vertexCount(), 0);
    s.gravity = Vec3::Zero();
    s.sewing.method = method;
    Solver solver(s);
    const FramePtr f = solver.run();
    expectAcceptable(solver, f, toString(method));
    double sum = 0.0;
    for (const SeamPairing& seam : s.seams) sum += meanSeamDihedral(solver, *f, seam);
    dihedral[method == SewingMethod::FiveSpring ? 0 : 1] = sum / static_cast<double>(s.seams.size());
  }
  ::testing::Test::RecordProperty("dihedral_five_spring_rad", std::to_string(dihedral[0]));
  ::testing::Test::RecordProperty("dihedral_constraint_rad", std::to_string(dihedral[1]));
  // Four flat faces closing into a tube must turn 360° in total; the constraint method puts all of it at
  // the four seams (dihedral near 90°), five springs ask the seam to be flat and spread the turn.
  EXPECT_GT(dihedral[0], dihedral[1] + 0.3) << "five-spring " << dihedral[0] << " rad, constraint " << dihedral[1];
  EXPECT_LT(dihedral[1], 0.65 * M_PI);
}

TEST(Scenes, CircularTableclothSettlesOnARoundTable) {
  SimSetup s = testing::patternSetup("scenes/tablecloth.json", 30.0);
  ASSERT_GT(s.vertexCount(), 0);
  Solver solver(s);
  const FramePtr f = solver.run();
  expectAcceptable(solver, f, "tablecloth");
  // The middle rests on the table top at the skin offset; the rim hangs below it.
  double lowest = 1e9;
  for (const Vec3& p : f->positions) lowest = std::min(lowest, p.y());
  EXPECT_LT(lowest, 0.75 - 0.05);
}

std::shared_ptr<const DistanceField> defaultMannequinField() {
  const std::filesystem::path body = std::filesystem::path(SEAMSTER_BODIES) / "mannequin_size38.obj";
  if (!std::filesystem::exists(body)) return nullptr;
  BodyLoad load = loadBody(body);
  if (!load.body) return nullptr;
  return std::make_shared<const DistanceField>(DistanceField::build(load.body->mesh));
}

TEST(Scenes, TwoPanelSkirtOnTheDefaultMannequin) {
  const auto field = defaultMannequinField();
  if (!field) GTEST_SKIP() << "default mannequin absent from " SEAMSTER_BODIES;
  SimSetup s = testing::patternSetup("scenes/skirt_two_panel_on_body.json", 30.0);
  ASSERT_GT(s.vertexCount(), 0);
  s.colliders.push_back(makeBodyCollider(field));
  Solver solver(s);
  expectAcceptable(solver, solver.run(), "two-panel skirt");
}

TEST(Scenes, TenPanelSkirtOnTheDefaultMannequin) {
  const auto field = defaultMannequinField();
  if (!field) GTEST_SKIP() << "default mannequin absent from " SEAMSTER_BODIES;
  SimSetup s = testing::patternSetup("scenes/skirt_ten_panel.json", 30.0);
  ASSERT_GT(s.vertexCount(), 0);
  s.colliders.push_back(makeBodyCollider(field));
  Solver solver(s);
  expectAcceptable(solver, solver.run(), "ten-panel skirt");
}

double highestPoint(const FramePtr& f) {
  double top = -1e9;
  for (const Vec3& p : f->positions) top = std::max(top, p.y());
  return top;
}

TEST(Scenes, XpbdHoldsTheTwoPanelSkirtOnTheHipsByFriction) {
  // XPBD moves positions in its constraint sweeps, so friction that only slowed the velocity let every
  // substep slide resting vertices down the body: the skirt fell 3 m in 150 frames. Friction now takes back
  // the slide (collider_response.h); the waist hangs where implicit Euler hangs it, give or take the
  // fast method's extra stretch.
  const auto field = defaultMannequinField();
  if (!field) GTEST_SKIP() << "default mannequin absent from " SEAMSTER_BODIES;
  double top[2];
  for (IntegratorKind kind : {IntegratorKind::ImplicitEuler, IntegratorKind::Xpbd}) {
    SimSetup s = testing::patternSetup("scenes/skirt_two_panel_on_body.json", 30.0);
    s.colliders.push_back(makeBodyCollider(field));
    s.integrator = defaultIntegratorSettings(kind);
    s.stop.maxFrames = 150;
    s.stop.settleFraction = 0.0;  // both run the same 150 frames
    Solver solver(s);
    const FramePtr f = solver.run();
    ASSERT_NE(f->status, SimStatus::Failed) << toString(kind);
    top[kind == IntegratorKind::Xpbd ? 1 : 0] = highestPoint(f);
  }
  EXPECT_NEAR(top[1], top[0], 0.06) << "implicit Euler's waist at " << top[0] << " m, XPBD's at " << top[1];
}

TEST(Scenes, XpbdAtOneSweepSewsPanelsFarApartWithoutTanglingThem) {
  // The two-panel skirt's seams start 395 mm apart, so sewing at the speed limit (0.12 m/s) outlasts the
  // 45-frame ramp. On the frame clock the ramp reached full stiffness with the seams still far open, and XPBD's
  // stiff sewing constraints yanked the seam edges while the limit held the panels back: 552 J of stretch,
  // then strain p95 0.18 and 1,112 crossed triangle pairs at frame 150. The ramp's clock now slows with the
  // limit (94 J at most, and the drape relaxes).
  const auto field = defaultMannequinField();
  if (!field) GTEST_SKIP() << "default mannequin absent from " SEAMSTER_BODIES;
  SimSetup s = testing::patternSetup("scenes/skirt_two_panel_on_body.json", 30.0);
  s.colliders.push_back(makeBodyCollider(field));
  s.integrator = defaultIntegratorSettings(IntegratorKind::Xpbd);
  s.integrator.substeps = 40;
  s.integrator.iterations = 1;
  s.stop.maxFrames = 300;
  Solver solver(s);
  const FramePtr f = solver.run();
  ASSERT_NE(f->status, SimStatus::Failed);
  const GarmentMeasures m = measureGarment(solver, *f);
  EXPECT_EQ(m.openSeamPairs, 0);
  EXPECT_EQ(m.selfIntersections, 0);
  EXPECT_LE(m.strainP95, 0.03);
}

}  // namespace
}  // namespace seamster::sim
