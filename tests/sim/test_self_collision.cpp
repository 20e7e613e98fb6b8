// Cloth–cloth edge–edge proximity with known answers: two triangles whose edges cross a millimetre apart
// (every vertex far from the other triangle, so only the edge test can see them) are pushed apart to the
// cloth thickness with their centre of mass kept, wherever they lie in the broad phase's grid; edges farther
// apart than the thickness, or edges whose ends are to be sewn together, do not move; and two crossing
// layers give the same bits on any thread count.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "seamster/sim/fabric_presets.h"
#include "seamster/sim/solver.h"
#include "sim_test_scenes.h"

namespace seamster::sim {
namespace {

// Triangle A in the plane z = 0 hangs below its edge a0–a1 along x at y = 0; triangle B in the plane x = 0
// stands above its edge b0–b1 along z at y = gap. The edges cross over the origin, `gap` apart, at the
// fractions sA and sB of their lengths. B is `scaleB` times A's size (so its vertices are heavier).
SimSetup crossingEdges(double gap, double sA = 0.5, double sB = 0.5, double scaleB = 1.0) {
  const double L = 0.05;
  SimSetup s;
  const double bL = scaleB * L;
  const Vec3 a0(-2.0 * sA * L, 0, 0), a1(2.0 * (1.0 - sA) * L, 0, 0), a2(0, -L, 0);
  const Vec3 b0(0, gap, -2.0 * sB * bL), b1(0, gap, 2.0 * (1.0 - sB) * bL), b2(0, gap + bL, 0);
  s.positions = {a0, a1, a2, b0, b1, b2};
  // Flat shapes: A as it lies (x, y); B unrolled from its plane (z, y − gap). Both counter-clockwise.
  s.flat = {Vec2(a0.x(), a0.y()), Vec2(a1.x(), a1.y()), Vec2(a2.x(), a2.y()),
            Vec2(b0.z(), 0.0),    Vec2(b1.z(), 0.0),    Vec2(0.0, bL)};
  s.triangles = {{0, 2, 1}, {3, 4, 5}};
  s.panelOf = {0, 0, 0, 1, 1, 1};
  s.panelFabrics = {defaultFabric(), defaultFabric()};
  s.panelGrain = {Vec2(0, 1), Vec2(0, 1)};
  s.gravity = Vec3::Zero();
  s.stop.maxFrames = 1;
  s.integrator.substeps = 1;  // one step, so one proximity pass and nothing moving the cloth after it
  return s;
}

// Distance between two segments, found independently of the solver: the distance from a point of the first
// segment to the second is convex along the first, so a ternary search finds its minimum.
double segmentDistance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  const auto toSecond = [&](double s) {
    const Vec3 a = p1 + s * (q1 - p1), d = q2 - p2;
    const double t = std::clamp((a - p2).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (a - (p2 + t * d)).norm();
  };
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
    if (toSecond(m1) < toSecond(m2))
      hi = m2;
    else
      lo = m1;
  }
  return toSecond(0.5 * (lo + hi));
}

Vec3 centreOfMass(const std::vector<Vec3>& x, double scaleB) {
  // Vertex masses are a third of the triangle's mass each; B's triangle has scaleB² times A's area.
  Vec3 sum = Vec3::Zero();
  double total = 0.0;
  for (int v = 0; v < 6; ++v) {
    const double m = v < 3 ? 1.0 : scaleB * scaleB;
    sum += m * x[v];
    total += m;
  }
  return sum / total;
}

TEST(EdgeEdgeProximity, CrossingEdgesArePushedApartToTheThickness) {
  const SimSetup s = crossingEdges(1e-3);
  const double thickness = s.collision.clothThickness;
  const FramePtr f = Solver(s).run();
  const auto& x = f->positions;
  // Symmetric crossing, equal masses: each edge moves rigidly by half the missing millimetre.
  EXPECT_GE(segmentDistance(x[0], x[1], x[3], x[4]), thickness * (1.0 - 1e-9));
  EXPECT_NEAR(x[0].y(), -0.5e-3, 1e-12);
  EXPECT_NEAR(x[1].y(), -0.5e-3, 1e-12);
  EXPECT_NEAR(x[3].y(), 1.5e-3, 1e-12);
  EXPECT_NEAR(x[4].y(), 1.5e-3, 1e-12);
  EXPECT_EQ(x[2], s.positions[2]);  // the far corners are not part of the contact
  EXPECT_EQ(x[5], s.positions[5]);
}

TEST(EdgeEdgeProximity, CrossingEdgesAnywhereInTheGridArePushedApartToTheThickness) {
  // The same crossing moved to negative and positive grid cells far from the origin, where the edges' boxes
  // straddle several cells: the pair is still found, and pushed apart once, by half the missing millimetre.
  for (const Vec3& shift : {Vec3(-3.71, -0.052, 12.05), Vec3(7.3, 2.049, -0.301)}) {
    SimSetup s = crossingEdges(1e-3);
    for (Vec3& p : s.positions) p += shift;
    const FramePtr f = Solver(s).run();
    const auto& x = f->positions;
    EXPECT_GE(segmentDistance(x[0], x[1], x[3], x[4]), s.collision.clothThickness * (1.0 - 1e-9));
    EXPECT_NEAR(x[0].y() - shift.y(), -0.5e-3, 1e-9);
    EXPECT_NEAR(x[3].y() - shift.y(), 1.5e-3, 1e-9);
  }
}

TEST(EdgeEdgeProximity, AnOffCentreCrossingOfUnequalMassesKeepsTheCentreOfMass) {
  const double scaleB = 1.6;
  const SimSetup s = crossingEdges(0.4e-3, 0.3, 0.7, scaleB);
  const double thickness = s.collision.clothThickness;
  const FramePtr f = Solver(s).run();
  const auto& x = f->positions;
  // The points at the closest parameters end exactly one thickness apart; the edges tilt a little, so the
  // segments' own distance is within a part in a thousand of it.
  EXPECT_NEAR(segmentDistance(x[0], x[1], x[3], x[4]), thickness, 1e-3 * thickness);
  EXPECT_LT(((0.7 * x[0] + 0.3 * x[1]) - (0.3 * x[3] + 0.7 * x[4])).norm() - thickness, 1e-12);
  const Vec3 before = centreOfMass(s.positions, scaleB), after = centreOfMass(x, scaleB);
  EXPECT_LT((after - before).norm(), 1e-12);
  EXPECT_GT((x[0] - s.positions[0]).norm(), 1e-4);  // and it did move
}

TEST(EdgeEdgeProximity, EdgesFartherThanTheThicknessDoNotMove) {
  const SimSetup s = crossingEdges(2.5e-3);
  const FramePtr f = Solver(s).run();
  for (int v = 0; v < 6; ++v) EXPECT_LT((f->positions[v] - s.positions[v]).norm(), 1e-15) << v;
}

TEST(EdgeEdgeProximity, EdgesWhoseEndsAreSewnTogetherAreNotPushedApart) {
  // a0 is to be sewn to b0: pushing the two edges apart would fight the seam (its springs close it).
  SimSetup s = crossingEdges(1e-3);
  s.seams.push_back({"a0-b0", SeamKind::Sewing, {0}, {3}});
  const FramePtr f = Solver(s).run();
  for (int v = 0; v < 6; ++v) EXPECT_LT((f->positions[v] - s.positions[v]).norm(), 1e-15) << v;
}

TEST(EdgeEdgeProximity, TwoLayersOneMillimetreApartGiveTheSameBitsOnAnyThreadCount) {
  // Two 14 × 14 grids (over 600 edges each: several chunks of the worker pool), 1 mm apart and turned 45°
  // against each other so their edges cross at interior points: both proximity tests fire every frame.
  SimSetup s = testing::gridSetup(14, 14, 0.02, 0.0);
  const SimSetup top = testing::gridSetup(14, 14, 0.02, 0.0);
  const int offset = s.vertexCount();
  const Eigen::AngleAxisd turn(0.25 * M_PI, Vec3::UnitY());
  for (int v = 0; v < top.vertexCount(); ++v) {
    s.flat.push_back(top.flat[v]);
    s.positions.push_back(turn * top.positions[v] + Vec3(0.05, 1e-3, -0.1));
    s.panelOf.push_back(1);
  }
  for (const Triangle& t : top.triangles) s.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  s.panelFabrics.push_back(defaultFabric());
  s.panelGrain.emplace_back(0.0, 1.0);
  s.gravity = Vec3::Zero();
  s.stop.maxFrames = 3;
  std::vector<std::vector<Vec3>> results;
  for (int threads : {1, 2, 3}) {
    s.threads = threads;
    results.push_back(Solver(s).run()->positions);
  }
  EXPECT_TRUE(results[0] == results[1]);
  EXPECT_TRUE(results[0] == results[2]);
  // The layers were pushed to the thickness where they overlap.
  double moved = 0.0;
  for (int v = 0; v < s.vertexCount(); ++v) moved = std::max(moved, (results[0][v] - s.positions[v]).norm());
  EXPECT_GT(moved, 0.4e-3);
}

}  // namespace
}  // namespace seamster::sim
