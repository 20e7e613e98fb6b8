// The end-of-run measures name each seam still open: how many pairs, how wide, and where, in the report.
#include <gtest/gtest.h>

#include "seamster/sim/garment_measures.h"
#include "seamster/sim/sew_report.h"
#include "sim_test_scenes.h"

namespace seamster::sim {
namespace {

TEST(GarmentMeasures, NameTheOpenSeamItsWidestGapAndWhereItIs) {
  // Two 6 x 6 panels 60 mm apart: after one frame of the ramp's weakest stiffness no pair has closed.
  SimSetup s = testing::twoPanelSetup(6, 6, 0.03, 0.06);
  s.gravity = Vec3::Zero();
  s.stop.maxFrames = 1;
  Solver solver(s);
  const FramePtr f = solver.run();
  const GarmentMeasures m = measureGarment(solver, *f);
  ASSERT_EQ(m.openSeams.size(), 1u);
  const OpenSeam& open = m.openSeams.front();
  EXPECT_EQ(open.name, "middle");
  EXPECT_EQ(open.openPairs, 7);  // every pair of the 7 along the facing sides
  double widest = 0.0;
  Vec3 middle = Vec3::Zero();
  for (size_t i = 0; i < s.seams[0].sideA.size(); ++i) {
    const Vec3 a = f->positions[s.seams[0].sideA[i]], b = f->positions[s.seams[0].sideB[i]];
    if ((a - b).norm() > widest) {
      widest = (a - b).norm();
      middle = 0.5 * (a + b);
    }
  }
  EXPECT_GT(widest, 0.04);
  EXPECT_DOUBLE_EQ(open.gapMax, widest);
  EXPECT_LT((open.widestAt - middle).norm(), 1e-12);
  EXPECT_NEAR(open.widestAt.x(), 6 * 0.03 + 0.03, 1e-6);  // halfway between the panels, by symmetry

  SewReport report;
  report.measures = m;
  const std::string json = reportJson(report);
  EXPECT_NE(json.find("\"open_seams\": [\n      {\"name\": \"middle\", \"open_pairs\": 7, \"gap_max_mm\": "), std::string::npos)
      << json;
}

TEST(GarmentMeasures, ASewnGarmentHasNoOpenSeam) {
  SimSetup s = testing::twoPanelSetup(6, 6, 0.03, 0.06);
  s.gravity = Vec3::Zero();
  s.stop.maxFrames = 300;
  Solver solver(s);
  const FramePtr f = solver.run();
  const GarmentMeasures m = measureGarment(solver, *f);
  EXPECT_EQ(m.openSeamPairs, 0);
  EXPECT_TRUE(m.openSeams.empty());
  SewReport report;
  report.measures = m;
  EXPECT_NE(reportJson(report).find("\"open_seams\": [],"), std::string::npos);
}

}  // namespace
}  // namespace seamster::sim
