// Bodice, sleeve and dress blocks: bust line = bust + ease, seams that must match do, and the sleeve
// head is the armhole plus the sleeve-head ease, shared in proportion between front and back.
#include <gtest/gtest.h>

#include "block_test_util.h"
#include "seamster/blocks/bodice_block.h"
#include "seamster/blocks/sleeve_block.h"
#include "seamster/body/size_chart.h"
#include "seamster/pattern/validation.h"

namespace seamster {
namespace {

using test::findSeam;
using test::sideLength;

TEST(BodiceBlock, BustLineIsBustPlusEase) {
  const BodiceBlockOptions ease;
  for (const SizeChartEntry& e : womenSizeChart()) {
    const Measurements& m = e.measurements;
    const PatternDocument doc = draftBodiceBlock(m);
    const double underarm = m.back_waist_length - proportionsFor(m).armscye_depth - ease.armhole_ease_mm;
    // Just below the underarm point the panels are as wide as their bust line.
    const double width =
        test::widthAt(*doc.findPanel("bodice_front"), underarm - 1e-6) + test::widthAt(*doc.findPanel("bodice_back"), underarm - 1e-6);
    EXPECT_NEAR(width, m.bust_girth + ease.bust_ease_mm, 0.01) << "size " << e.size;
    const double waist = test::lengthAlongLevel(*doc.findPanel("bodice_front"), 0.0) +
                         test::lengthAlongLevel(*doc.findPanel("bodice_back"), 0.0);
    EXPECT_NEAR(waist, m.waist_girth + ease.waist_ease_mm, 1e-6) << "size " << e.size;
  }
}

TEST(BodiceBlock, SideAndShoulderSeamsAndDartsMatch) {
  const PatternDocument doc = draftBodiceBlock(defaultMeasurements());
  EXPECT_EQ(doc.seams.size(), 8u);
  for (const Seam& s : doc.seams) EXPECT_NEAR(sideLength(doc, s.a), sideLength(doc, s.b), 1e-6) << s.name;
  const Seam* shoulder = findSeam(doc, "left shoulder seam");
  ASSERT_NE(shoulder, nullptr);
  EXPECT_NEAR(sideLength(doc, shoulder->a), proportionsFor(defaultMeasurements()).shoulder_length, 1e-6);
}

TEST(BodiceBlock, NecklineIsNeckGirthPlusALittleEase) {
  // Aldrich's neck drafted from a fifth of the neck girth sits just outside the neck base.
  const Measurements m = defaultMeasurements();
  const PatternDocument doc = draftBodiceBlock(m);
  double neck = 0.0;
  for (const Panel& p : doc.panels) {
    const int n = static_cast<int>(p.outline.size());
    neck += arcLength(p.outline[n / 2 - 1]) + arcLength(p.outline[n / 2]);  // the two neck curves
  }
  EXPECT_GT(neck, m.neck_base_girth);
  EXPECT_LT(neck, m.neck_base_girth + 60.0);
}

TEST(SleeveBlock, HeadIsArmholePlusEaseAndUnderarmSeamMatches) {
  const Measurements m = defaultMeasurements();
  const SleeveBlockOptions o;
  const PatternDocument dress = draftDressBlock(m, o);
  double armholeLeft = 0.0, headLeft = 0.0;
  for (const Seam& s : dress.seams) {
    if (s.name.rfind("left armhole", 0) != 0) continue;
    headLeft += sideLength(dress, s.a);
    armholeLeft += sideLength(dress, s.b);
  }
  EXPECT_NEAR(headLeft - armholeLeft, o.head_ease_mm, 0.5);
  const PatternDocument sleeve = draftSleeveBlock(m, o);
  ASSERT_EQ(sleeve.seams.size(), 1u);
  EXPECT_NEAR(sideLength(sleeve, sleeve.seams[0].a), sideLength(sleeve, sleeve.seams[0].b), 1e-6);
  // Sleeve length from wrist to crown is the arm length.
  EXPECT_NEAR(test::highestY(sleeve.panels[0]), m.arm_length, 1e-9);
}

TEST(DressBlock, BothArmholePartsCarryTheSameRelativeEase) {
  const PatternDocument doc = draftDressBlock(defaultMeasurements());
  EXPECT_EQ(doc.panels.size(), 4u);
  std::vector<double> ratios;
  for (const Seam& s : doc.seams)
    if (s.name.find("armhole") != std::string::npos) ratios.push_back(sideLength(doc, s.a) / sideLength(doc, s.b));
  ASSERT_EQ(ratios.size(), 4u);
  for (double r : ratios) {
    EXPECT_NEAR(r, ratios.front(), 1e-6);
    EXPECT_GT(r, 1.0);
    EXPECT_LT(r, 1.1);  // eased, but within what the validator accepts without a warning
  }
  EXPECT_TRUE(validateDocument(doc).empty());
}

TEST(DressBlock, SleevesHangAlongTheArmsOutsideTheShoulders) {
  const PatternDocument doc = draftDressBlock(defaultMeasurements());
  const Panel& left = *doc.findPanel("sleeve_left");
  const Panel& right = *doc.findPanel("sleeve_right");
  const double length = test::highestY(left);
  const Vec3 leftCrown = placePoint(left.placement, Vec2(0.0, length));
  const Vec3 leftWrist = placePoint(left.placement, Vec2(0.0, 0.0));
  EXPECT_GT(leftCrown.x(), 0.0);
  EXPECT_GT(leftWrist.x(), leftCrown.x());  // the A-pose arm goes out and down
  EXPECT_LT(leftWrist.y(), leftCrown.y());
  EXPECT_NEAR(placePoint(right.placement, Vec2(0.0, length)).x(), -leftCrown.x(), 1e-9);
}

}  // namespace
}  // namespace seamster
