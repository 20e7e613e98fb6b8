// Cloth–cloth proximity with candidate lists kept between passes: a pass that reuses the lists of an earlier
// one must push exactly the pairs, in exactly the order, that a fresh search of every pair pushes, so the
// positions and velocities agree to the bit. Two sheets a little more than the thickness apart, turned 30°
// against each other (edges cross at interior points), are moved so that many vertex–triangle and edge–edge
// pairs fall just under or just over the thickness: once by less than the skin (the lists are kept) and once
// by more (they are built again). White-box, like bench/bench_self_collision.cpp: the lists are private to
// the solver, so this includes its private headers.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "cloth_model.h"
#include "seam_welds.h"
#include "self_collision.h"
#include "sim_test_scenes.h"
#include "worker_pool.h"

namespace seamster::sim {
namespace {

constexpr double kSkin = 2e-3;

struct TwoSheets {
  SimSetup setup;
  ClothModel model;
  int firstTop = 0;  ///< the top sheet's first vertex
};

// A 20 × 20 grid of 1 cm squares at y = 0 and another `gap` above it, turned 30° about the vertical.
TwoSheets twoSheets(double gap) {
  TwoSheets s;
  s.setup = testing::gridSetup(20, 20, 0.01, 0.0);
  const SimSetup top = testing::gridSetup(20, 20, 0.01, 0.0);
  s.firstTop = s.setup.vertexCount();
  const Eigen::AngleAxisd turn(M_PI / 6.0, Vec3::UnitY());
  for (int v = 0; v < top.vertexCount(); ++v) {
    s.setup.flat.push_back(top.flat[v]);
    s.setup.positions.push_back(turn * (top.positions[v] - Vec3(0.1, 0.0, -0.1)) + Vec3(0.1, gap, -0.1));
    s.setup.panelOf.push_back(1);
  }
  for (const Triangle& t : top.triangles)
    s.setup.triangles.push_back({t[0] + s.firstTop, t[1] + s.firstTop, t[2] + s.firstTop});
  s.setup.panelFabrics.push_back(defaultFabric());
  s.setup.panelGrain.emplace_back(0.0, 1.0);
  s.model = buildClothModel(s.setup);
  return s;
}

// Moves the top sheet by `shift` plus a ripple of `ripple` (m) up and down, different at every vertex, and
// gives it a velocity towards the bottom one, so the response has velocities to remove too.
ClothState moved(const TwoSheets& s, const ClothState& from, const Vec3& shift, double ripple) {
  ClothState state = from;
  for (int v = s.firstTop; v < s.setup.vertexCount(); ++v) {
    state.x[v] += shift + Vec3(0.0, ripple * std::sin(1.7 * v), 0.0);
    state.v[v] = Vec3(0.0, -0.05, 0.0);
  }
  return state;
}

struct PassResult {
  ClothState state;
  int pushed = 0;
};

PassResult resolved(SelfCollision& collision, const ClothState& state, const TwoSheets& s) {
  PassResult r{state, 0};
  SeamWelds welds(s.model.vertexCount());
  WorkerPool pool(1);
  r.pushed = collision.resolve(r.state, welds, pool);
  return r;
}

// The kept lists' pass against a fresh search's on the same state.
void expectSameAsFreshSearch(SelfCollision& kept, const ClothState& state, const TwoSheets& s) {
  SelfCollision fresh(s.setup, s.model, kSkin);
  const PassResult a = resolved(kept, state, s);
  const PassResult b = resolved(fresh, state, s);
  EXPECT_GT(b.pushed, 100);  // many pairs under the thickness: the test has something to compare
  EXPECT_EQ(a.pushed, b.pushed);
  EXPECT_TRUE(a.state.x == b.state.x);
  EXPECT_TRUE(a.state.v == b.state.v);
}

ClothState atRest(const SimSetup& setup) {
  return {setup.positions, std::vector<Vec3>(setup.positions.size(), Vec3::Zero())};
}

TEST(ProximityCandidateLists, APassAfterAMotionSmallerThanTheSkinKeepsTheListsAndFindsWhatAFreshSearchFinds) {
  // 2.5 mm apart: no pair under the 2 mm thickness, every crossing within thickness + skin. Then the top
  // sheet comes down 0.4 mm and ripples by ±0.3 mm: gaps from 1.8 to 2.4 mm.
  const TwoSheets s = twoSheets(2.5e-3);
  SelfCollision kept(s.setup, s.model, kSkin);
  const PassResult first = resolved(kept, atRest(s.setup), s);
  EXPECT_EQ(first.pushed, 0);
  expectSameAsFreshSearch(kept, moved(s, first.state, Vec3(0.0, -0.4e-3, 0.0), 0.3e-3), s);
  EXPECT_EQ(kept.counts().passes, 2);
  EXPECT_EQ(kept.counts().vertexTriangleBuilds, 1);  // both passes used the first pass's lists
  EXPECT_EQ(kept.counts().edgeEdgeBuilds, 1);
}

TEST(ProximityCandidateLists, APassAfterAMotionLargerThanTheSkinBuildsTheListsAgain) {
  // 2.5 mm apart, then the top sheet slides 6 mm sideways and comes down 0.4 mm: crossings that were
  // farther than thickness + skin are now under the thickness.
  const TwoSheets s = twoSheets(2.5e-3);
  SelfCollision kept(s.setup, s.model, kSkin);
  const PassResult first = resolved(kept, atRest(s.setup), s);
  expectSameAsFreshSearch(kept, moved(s, first.state, Vec3(6e-3, -0.4e-3, 3e-3), 0.3e-3), s);
  EXPECT_EQ(kept.counts().vertexTriangleBuilds, 2);
  EXPECT_EQ(kept.counts().edgeEdgeBuilds, 2);
}

TEST(ProximityCandidateLists, PassesAfterPassesOfSmallMotionsFindWhatFreshSearchesFind) {
  // Ten passes, each after the top sheet came down 0.15 mm with a new ripple, starting 2.3 mm apart and
  // ending pressed into the bottom sheet: the lists are kept for some passes and built again for others,
  // and each pass pushes what a fresh search would.
  const TwoSheets s = twoSheets(2.3e-3);
  SelfCollision kept(s.setup, s.model, kSkin);
  ClothState state = atRest(s.setup);
  for (int pass = 0; pass < 10; ++pass) {
    state = moved(s, state, Vec3(0.0, -0.15e-3, 0.0), 0.05e-3 * (pass % 3));
    SelfCollision fresh(s.setup, s.model, kSkin);
    const PassResult a = resolved(kept, state, s);
    const PassResult b = resolved(fresh, state, s);
    ASSERT_EQ(a.pushed, b.pushed) << "pass " << pass;
    ASSERT_TRUE(a.state.x == b.state.x) << "pass " << pass;
    ASSERT_TRUE(a.state.v == b.state.v) << "pass " << pass;
    state = a.state;
  }
  EXPECT_LT(kept.counts().vertexTriangleBuilds, 10);
  EXPECT_LT(kept.counts().edgeEdgeBuilds, 10);
}

}  // namespace
}  // namespace seamster::sim
