// The zipper (SewingSettings::zipper*): seam pairs that the sewing springs cannot close on their own are
// drawn shut by a shrinking gap limit, so they weld. The scene: two panels held by their outer sides, a
// seam between their inner sides 30 mm apart. Closing it stretches the cloth by 30 mm over 160 mm, which
// springs of the cloth's own stiffness cannot do: they stop with part of the gap left.
#include <gtest/gtest.h>

#include "seamster/sim/solver.h"
#include "sim_test_scenes.h"

namespace seamster::sim {
namespace {

SimSetup heldApartPanels() {
  const int nx = 4, ny = 4;
  SimSetup s = testing::twoPanelSetup(nx, ny, 0.02, 0.03);
  const int offset = (nx + 1) * (ny + 1);
  for (int j = 0; j <= ny; ++j) {
    s.pinned.push_back(j * (nx + 1));               // the left panel's outer side
    s.pinned.push_back(offset + j * (nx + 1) + nx);  // the right panel's outer side
  }
  s.gravity = Vec3::Zero();
  s.collision.selfCollision = false;
  s.stop.maxFrames = 150;
  return s;
}

TEST(SeamZipper, SpringsAloneLeaveAStretchedSeamOpen) {
  SimSetup s = heldApartPanels();
  s.sewing.zipperRate = 0.0;
  Solver solver(s);
  const FramePtr f = solver.run();
  EXPECT_GT(f->measures.openSeamPairs, 0);
  EXPECT_GT(f->measures.seamGapMax, 2e-3);
}

TEST(SeamZipper, ClosesWhatTheSpringsCannotAndWeldsEveryPair) {
  SimSetup s = heldApartPanels();
  Solver solver(s);
  double widest = 0.0;
  int closedAt = -1;
  const FramePtr f = solver.run([&](const FramePtr& frame) {
    widest = std::max(widest, frame->measures.seamGapMax);
    if (closedAt < 0 && frame->measures.openSeamPairs == 0) closedAt = frame->frame;
    return true;
  });
  EXPECT_NE(f->status, SimStatus::Failed);
  EXPECT_EQ(f->measures.openSeamPairs, 0);
  // The zipper starts after the ramp (45 frames) has held full stiffness 15 frames, and closes at most
  // 1 mm a frame from the gap the springs left (under 30 mm): shut within 30 frames of its start.
  EXPECT_GT(closedAt, static_cast<int>(s.sewing.schedule.rampFrames) + s.sewing.zipperAfterFrames);
  EXPECT_LE(closedAt, static_cast<int>(s.sewing.schedule.rampFrames) + s.sewing.zipperAfterFrames + 30);
  EXPECT_LE(widest, 0.03 + 1e-9);  // never opened wider than it started
  const auto roots = solver.weldRoot();
  for (size_t i = 0; i < s.seams[0].sideA.size(); ++i) EXPECT_EQ(roots[s.seams[0].sideA[i]], roots[s.seams[0].sideB[i]]);
  for (const Vec3& p : f->positions) EXPECT_TRUE(p.allFinite());
}

}  // namespace
}  // namespace seamster::sim
