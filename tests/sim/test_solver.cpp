// The solver on small scenes with known answers: free fall, cloth coming to rest on a table at the skin
// offset, two panels sewn shut in a plane with either integrator and either sewing method, the frame
// limit, and bit-identical results for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>

#include "seamster/sim/solver.h"
#include "sim_test_scenes.h"

namespace seamster::sim {
namespace {

using testing::gridSetup;
using testing::twoPanelSetup;

SimSetup withIntegrator(SimSetup s, IntegratorKind kind) {
  s.integrator = defaultIntegratorSettings(kind);
  return s;
}

class BothIntegrators : public ::testing::TestWithParam<IntegratorKind> {};

TEST_P(BothIntegrators, FreeFallFollowsTheDiscreteParabola) {
  // Unstressed cloth, no drag: each step v += g h, x += h v, so after n steps the drop is g h² n(n+1)/2.
  SimSetup s = withIntegrator(gridSetup(3, 3, 0.02, 1.0), GetParam());
  s.integrator.airDrag = 0.0;
  s.collision.selfCollision = false;
  Solver solver(s);
  const FramePtr f = solver.step();
  const int n = s.integrator.substeps;
  const double h = s.integrator.frameTime / n;
  const double expected = 9.81 * h * h * n * (n + 1) / 2.0;
  for (const Vec3& p : f->positions) EXPECT_NEAR(1.0 - p.y(), expected, 1e-9);
}

TEST_P(BothIntegrators, ClothDroppedOnATableComesToRestAtTheSkinOffset) {
  SimSetup s = withIntegrator(gridSetup(8, 8, 0.025, 0.05), GetParam());
  s.positions = [&] {
    auto p = s.positions;
    for (Vec3& x : p) x += Vec3(-0.1, 0.0, 0.1);  // centred over the table
    return p;
  }();
  s.colliders.push_back(makeCylinder(Vec3(0, -0.01, 0), Vec3::UnitY(), 0.5, 0.02));  // top face at y = 0
  s.stop.maxFrames = 200;
  Solver solver(s);
  const FramePtr f = solver.run();
  EXPECT_EQ(f->status, SimStatus::Settled) << toString(f->status);
  for (const Vec3& p : f->positions) EXPECT_NEAR(p.y(), s.collision.skinOffset, 0.2e-3);
  EXPECT_TRUE(solver.warnings().empty());
}

// A steep V-shaped valley y = 1.7 |x| (the union of two half-spaces, solid below): its distance is that of the
// nearer side, so along the valley floor the normal flips between (±1.7, 1, 0)/|·|, 120° apart, as a body's
// distance field does in an armpit. Cloth lying in the valley must come to rest there with no vertex inside
// either side's offset: pushed out of one side alone, a vertex in the crease lands inside the other.
class Valley : public Collider {
 public:
  static constexpr double kSteep = 1.7;
  SurfaceSample sample(const Vec3& p) const override {
    const Vec3 left = Vec3(-kSteep, 1, 0).normalized(), right = Vec3(kSteep, 1, 0).normalized();
    const double dl = p.dot(left), dr = p.dot(right);
    return dl < dr ? SurfaceSample{dl, left} : SurfaceSample{dr, right};
  }
};

TEST_P(BothIntegrators, ClothInAValleyComesToRestAcrossItsCrease) {
  SimSetup s = withIntegrator(gridSetup(12, 6, 0.02, 0.2), GetParam());
  for (Vec3& x : s.positions) x.x() -= 0.12;  // centred over the crease at x = 0
  s.colliders.push_back(std::make_shared<Valley>());
  s.stop.maxFrames = 300;
  Solver solver(s);
  const FramePtr f = solver.run();
  EXPECT_EQ(f->status, SimStatus::Settled) << "after " << f->frame << " frames";
  const Valley valley;
  for (const Vec3& p : f->positions) EXPECT_GT(valley.sample(p).distance, s.collision.skinOffset - 0.2e-3);
}

TEST_P(BothIntegrators, TwoPanelsInAPlaneSewShut) {
  for (SewingMethod method : {SewingMethod::FiveSpring, SewingMethod::ConstraintForce}) {
    SimSetup s = withIntegrator(twoPanelSetup(6, 6, 0.03, 0.06), GetParam());
    s.sewing.method = method;
    s.gravity = Vec3::Zero();  // the thesis's sewing in a plane
    s.stop.maxFrames = 300;
    Solver solver(s);
    double startGap = solver.frame()->measures.seamGapMean;
    EXPECT_NEAR(startGap, 0.06, 1e-12);
    const FramePtr f = solver.run();
    EXPECT_EQ(f->status, SimStatus::Settled) << toString(method);
    EXPECT_EQ(f->measures.openSeamPairs, 0) << toString(method);
    EXPECT_LE(f->measures.seamGapMax, 1e-3) << toString(method);
    EXPECT_GT(f->sewingEfficiencySteps, 0) << toString(method);
    // Sewn flat in a plane without gravity, the panels stay in their plane (no out-of-plane force at all).
    for (const Vec3& p : f->positions) EXPECT_LT(std::abs(p.y()), 1e-3) << toString(method);
    const auto roots = solver.weldRoot();
    for (size_t i = 0; i < s.seams[0].sideA.size(); ++i)
      EXPECT_EQ(roots[s.seams[0].sideA[i]], roots[s.seams[0].sideB[i]]);
  }
}

INSTANTIATE_TEST_SUITE_P(Solver, BothIntegrators,
                         ::testing::Values(IntegratorKind::ImplicitEuler, IntegratorKind::Xpbd),
                         [](const auto& param) { return std::string(param.param == IntegratorKind::Xpbd ? "Xpbd" : "ImplicitEuler"); });

TEST(Solver, StopsAtTheFrameLimit) {
  SimSetup s = gridSetup(4, 4, 0.02, 1.0);  // falling forever: never settles
  s.stop.maxFrames = 5;
  Solver solver(s);
  const FramePtr f = solver.run();
  EXPECT_EQ(f->status, SimStatus::FrameLimit);
  EXPECT_EQ(f->frame, 5);
  EXPECT_EQ(solver.step()->frame, 5);  // finished: stepping again changes nothing
}

TEST(Solver, RejectsAnInconsistentSetup) {
  SimSetup s = gridSetup(2, 2, 0.02, 0.0);
  s.triangles.push_back({0, 1, 99});
  EXPECT_THROW(Solver{s}, std::invalid_argument);
}

std::uint64_t positionHash(const std::vector<Vec3>& positions) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the raw bytes of the doubles
  for (const Vec3& p : positions)
    for (int c = 0; c < 3; ++c) {
      unsigned char bytes[sizeof(double)];
      const double value = p[c];
      std::memcpy(bytes, &value, sizeof value);
      for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ULL;
    }
  return h;
}

TEST(Determinism, AnyThreadCountGivesTheSameBits) {
  for (IntegratorKind kind : {IntegratorKind::ImplicitEuler, IntegratorKind::Xpbd}) {
    // Large enough (> one 256-item chunk of vertices and springs) that two threads really share the work.
    SimSetup s = withIntegrator(twoPanelSetup(14, 14, 0.02, 0.05), kind);
    s.stop.maxFrames = 12;
    s.threads = 1;
    const FramePtr one = Solver(s).run();
    s.threads = 2;
    const FramePtr two = Solver(s).run();
    s.threads = 3;
    const FramePtr three = Solver(s).run();
    EXPECT_EQ(positionHash(one->positions), positionHash(two->positions)) << toString(kind);
    EXPECT_EQ(positionHash(one->positions), positionHash(three->positions)) << toString(kind);
  }
}

TEST(Determinism, GoldenHashOfAShortSewingRun) {
  // Guards against silent drift: any change to the model, an integrator or the sewing schedule moves this
  // hash. Update it deliberately, with the reason in the commit message.
  SimSetup s = twoPanelSetup(5, 4, 0.03, 0.05);
  s.stop.maxFrames = 10;
  const FramePtr f = Solver(s).run();
  EXPECT_EQ(positionHash(f->positions), 6616331488175897790ULL) << std::hex << positionHash(f->positions);
}

}  // namespace
}  // namespace seamster::sim
