// The size chart: the published relation bust = 2 × (size + 6) cm, a grading that grows with the size at
// a constant height, and proportions that put the waist at inside leg + body rise.
#include <gtest/gtest.h>

#include "seamster/body/size_chart.h"

namespace seamster {
namespace {

TEST(SizeChart, CoversSizes34To48WithBustTwiceSizePlusSix) {
  const auto& chart = womenSizeChart();
  ASSERT_EQ(chart.size(), 8u);
  EXPECT_EQ(chart.front().size, 34);
  EXPECT_EQ(chart.back().size, 48);
  for (const SizeChartEntry& e : chart) {
    EXPECT_DOUBLE_EQ(e.measurements.bust_girth, 20.0 * (e.size + 6)) << e.size;
    EXPECT_DOUBLE_EQ(e.measurements.height, 1680.0);
  }
}

TEST(SizeChart, GirthsAndUpperBodyLengthsGrowWithTheSize) {
  const auto& chart = womenSizeChart();
  for (std::size_t i = 1; i < chart.size(); ++i) {
    const Measurements& a = chart[i - 1].measurements;
    const Measurements& b = chart[i].measurements;
    EXPECT_GT(b.bust_girth, a.bust_girth);
    EXPECT_GT(b.waist_girth, a.waist_girth);
    EXPECT_GT(b.hip_girth, a.hip_girth);
    EXPECT_GT(b.neck_base_girth, a.neck_base_girth);
    EXPECT_GT(b.back_waist_length, a.back_waist_length);
    EXPECT_LT(b.inside_leg_length, a.inside_leg_length);  // the crotch drops, the waist stays
    EXPECT_DOUBLE_EQ(proportionsFor(b).waist_height, proportionsFor(a).waist_height);
    EXPECT_GT(b.arm_length, a.arm_length);
  }
}

TEST(SizeChart, DefaultIsSize38) {
  const Measurements m = defaultMeasurements();
  EXPECT_DOUBLE_EQ(m.bust_girth, 880.0);
  EXPECT_DOUBLE_EQ(m.waist_girth, 700.0);
  EXPECT_DOUBLE_EQ(m.hip_girth, 940.0);
  EXPECT_FALSE(measurementsForSize(37).has_value());
}

TEST(SizeChart, ProportionsAnchorAtSize38) {
  const Measurements m = defaultMeasurements();
  const BodyProportions p = proportionsFor(m);
  EXPECT_DOUBLE_EQ(p.waist_to_hip, 206.0);
  EXPECT_DOUBLE_EQ(p.armscye_depth, 210.0);
  EXPECT_DOUBLE_EQ(p.waist_height, m.inside_leg_length + p.body_rise);
  // The waist sits near 5/8 of the height, as on a standing adult woman.
  EXPECT_NEAR(p.waist_height / m.height, 0.625, 0.01);
}

}  // namespace
}  // namespace seamster
