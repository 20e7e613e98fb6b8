// Numerically hard inputs (issue #5 item 6): each run must end settled, or failed with a reported
// reason — never with a NaN in its frame, never with a crash.
#include <gtest/gtest.h>

#include "seamster/sim/solver.h"
#include "sim_test_scenes.h"

namespace seamster::sim {
namespace {

using testing::twoPanelSetup;

// Settled, or stopped (failure or frame limit) with the reason among the warnings.
void expectCleanEnd(const Solver& solver, const FramePtr& f, const char* what) {
  for (const Vec3& p : f->positions) ASSERT_TRUE(p.allFinite()) << what;
  EXPECT_TRUE(std::isfinite(f->measures.structuralEnergy)) << what;
  EXPECT_NE(f->status, SimStatus::Running) << what;
  if (f->status != SimStatus::Settled) {
    EXPECT_FALSE(solver.warnings().empty()) << what;
  }
}

SimSetup planar(SimSetup s, IntegratorKind kind) {
  s.integrator = defaultIntegratorSettings(kind);
  s.gravity = Vec3::Zero();
  s.stop.maxFrames = 300;
  return s;
}

class HardCases : public ::testing::TestWithParam<IntegratorKind> {};

TEST_P(HardCases, FullSewingStiffnessTimesTenThousandWithoutARamp) {
  SimSetup s = planar(twoPanelSetup(6, 6, 0.03, 0.06), GetParam());
  s.sewing.schedule = {1e4, 1e4, 0.0, RampShape::Linear};
  Solver solver(s);
  const FramePtr f = solver.run();
  expectCleanEnd(solver, f, "stiff sewing");
  if (f->status == SimStatus::Settled) {
    EXPECT_EQ(f->measures.openSeamPairs, 0);
  }
}

TEST_P(HardCases, PanelsThirtyCentimetresFromTheirPartners) {
  SimSetup s = planar(twoPanelSetup(6, 6, 0.03, 0.30), GetParam());
  Solver solver(s);
  const FramePtr f = solver.run();
  expectCleanEnd(solver, f, "far panels");
  EXPECT_EQ(f->status, SimStatus::Settled);
  EXPECT_EQ(f->measures.openSeamPairs, 0);
}

TEST_P(HardCases, NeedleTriangles) {
  // Squeeze the second column of each panel to 0.05 mm from the first: triangles 600 times longer than wide.
  SimSetup s = planar(twoPanelSetup(6, 6, 0.03, 0.06), GetParam());
  for (int v = 0; v < s.vertexCount(); ++v)
    if (std::abs(s.flat[v].x() - 0.03) < 1e-9) {
      s.flat[v].x() = 0.00005;
      s.positions[v].x() += 0.00005 - 0.03;
    }
  Solver solver(s);
  expectCleanEnd(solver, solver.run(), "needles");
}

TEST_P(HardCases, TinyMass) {
  SimSetup s = planar(twoPanelSetup(6, 6, 0.03, 0.06), GetParam());
  for (Fabric& f : s.panelFabrics) f.density_gsm = 1e-3;  // a thousandth of a gram per square metre
  Solver solver(s);
  expectCleanEnd(solver, solver.run(), "tiny mass");
}

TEST_P(HardCases, ATimeStepOfAWholeFrame) {
  SimSetup s = planar(twoPanelSetup(6, 6, 0.03, 0.06), GetParam());
  s.integrator.substeps = 1;
  Solver solver(s);
  const FramePtr f = solver.run();
  expectCleanEnd(solver, f, "whole-frame step");
  EXPECT_EQ(f->status, SimStatus::Settled);
}

TEST_P(HardCases, SeamWithFortyPercentLengthMismatch) {
  SimSetup s = planar(twoPanelSetup(6, 6, 0.03, 0.06), GetParam());
  for (int v = 0; v < s.vertexCount(); ++v)
    if (s.panelOf[v] == 1) s.flat[v].y() *= 1.4;  // the right panel's seam side is 40 % longer
  Solver solver(s);
  const FramePtr f = solver.run();
  expectCleanEnd(solver, f, "mismatch");
  // The reference settles with the mismatch eased in; XPBD with one sweep per substep cannot satisfy the
  // conflicting stiff constraints and keeps trembling (reported as a frame-limit warning, docs/solver.md).
  if (GetParam() == IntegratorKind::ImplicitEuler) {
    EXPECT_EQ(f->status, SimStatus::Settled);
  }
}

TEST_P(HardCases, PanelStartingInsideTheBody) {
  SimSetup s = twoPanelSetup(6, 6, 0.03, 0.06);
  s.integrator = defaultIntegratorSettings(GetParam());
  s.colliders.push_back(makeSphere(Vec3(0.1, 0.05, -0.1), 0.12));  // swallows the middle of the left panel
  s.colliders.push_back(makePlane(Vec3(0, -0.3, 0), Vec3::UnitY()));
  s.stop.maxFrames = 400;
  Solver solver(s);
  ASSERT_FALSE(solver.warnings().empty());
  EXPECT_NE(solver.warnings().front().find("inside a collider"), std::string::npos);
  for (const Vec3& p : solver.frame()->positions)
    EXPECT_GE((p - Vec3(0.1, 0.05, -0.1)).norm(), 0.12 + s.collision.skinOffset - 1e-9);
  expectCleanEnd(solver, solver.run(), "inside body");
}

INSTANTIATE_TEST_SUITE_P(Sim, HardCases, ::testing::Values(IntegratorKind::ImplicitEuler, IntegratorKind::Xpbd),
                         [](const auto& param) { return std::string(param.param == IntegratorKind::Xpbd ? "Xpbd" : "ImplicitEuler"); });

}  // namespace
}  // namespace seamster::sim
