// Trousers block: hip line = hip + ease, the leg seams and the rise seams pair with equal lengths.
#include <gtest/gtest.h>

#include "block_test_util.h"
#include "seamster/blocks/trousers_block.h"
#include "seamster/body/size_chart.h"

namespace seamster {
namespace {

// Distance between the leftmost and rightmost segment end points lying on the line y.
double frameWidthAt(const Panel& panel, double y) {
  double lo = 1e9, hi = -1e9;
  for (const Bezier& s : panel.outline)
    if (std::abs(s.start().y() - y) < 1e-6) {
      lo = std::min(lo, s.start().x());
      hi = std::max(hi, s.start().x());
    }
  return hi - lo;
}

TEST(TrousersBlock, LegAndRiseSeamsHaveEqualSidesForEverySize) {
  for (const SizeChartEntry& e : womenSizeChart()) {
    const PatternDocument doc = draftTrousersBlock(e.measurements);
    ASSERT_EQ(doc.panels.size(), 4u);
    int sewing = 0;
    for (const Seam& s : doc.seams) {
      EXPECT_NEAR(test::sideLength(doc, s.a), test::sideLength(doc, s.b), 1e-6) << s.name << " size " << e.size;
      sewing += s.kind == SeamKind::Sewing;
    }
    EXPECT_EQ(sewing, 6);
  }
}

TEST(TrousersBlock, HipLineIsHipPlusEaseAndWaistIsWaistPlusEase) {
  const Measurements m = defaultMeasurements();
  const TrousersBlockOptions o;
  const PatternDocument doc = draftTrousersBlock(m, o);
  const BodyProportions p = proportionsFor(m);
  const double waistY = m.inside_leg_length - o.hem_above_floor_mm + p.body_rise;
  const double hipY = waistY - p.waist_to_hip;
  // The hip line runs between the drafted points on it: the centre line and the side seam.
  double hip = 0.0;
  for (const Panel& panel : doc.panels) hip += frameWidthAt(panel, hipY);
  EXPECT_NEAR(hip, m.hip_girth + o.hip_ease_mm, 0.01);
  const double frontWaist = test::lengthAlongLevel(*doc.findPanel("trousers_front_left"), waistY);
  EXPECT_NEAR(2.0 * frontWaist, 0.5 * (m.waist_girth + o.waist_ease_mm), 1e-6);
}

TEST(TrousersBlock, InsideLegIsTheBodyInsideLegAboveTheHem) {
  const Measurements m = defaultMeasurements();
  const TrousersBlockOptions o;
  const PatternDocument doc = draftTrousersBlock(m, o);
  const Seam* inside = test::findSeam(doc, "left inside leg seam");
  ASSERT_NE(inside, nullptr);
  const double len = test::sideLength(doc, inside->a);
  EXPECT_GT(len, m.inside_leg_length - o.hem_above_floor_mm);
  EXPECT_LT(len, 1.01 * (m.inside_leg_length - o.hem_above_floor_mm));
}

}  // namespace
}  // namespace seamster
