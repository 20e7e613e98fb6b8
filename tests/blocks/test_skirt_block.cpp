// The skirt block's lines against the body it is drafted for: waist and hip lines equal the girths plus
// the method's ease, side seams and dart legs pair with equal lengths.
#include <gtest/gtest.h>

#include "block_test_util.h"
#include "seamster/blocks/skirt_block.h"
#include "seamster/body/size_chart.h"
#include "seamster/pattern/validation.h"

namespace seamster {
namespace {

using test::findSeam;
using test::sideLength;

TEST(SkirtBlock, WaistAndHipLinesAreGirthPlusEaseForEverySize) {
  const SkirtBlockOptions ease;
  for (const SizeChartEntry& e : womenSizeChart()) {
    const Measurements& m = e.measurements;
    const PatternDocument doc = draftSkirtBlock(m);
    ASSERT_EQ(doc.panels.size(), 2u);
    const Panel& front = *doc.findPanel("skirt_front");
    const Panel& back = *doc.findPanel("skirt_back");
    const double waistY = test::highestY(front);
    EXPECT_NEAR(test::lengthAlongLevel(front, waistY) + test::lengthAlongLevel(back, waistY),
                m.waist_girth + ease.waist_ease_mm, 1e-6)
        << "size " << e.size;
    const double hipY = waistY - proportionsFor(m).waist_to_hip;
    EXPECT_NEAR(test::widthAt(front, hipY) + test::widthAt(back, hipY), m.hip_girth + ease.hip_ease_mm, 1e-6)
        << "size " << e.size;
    EXPECT_NEAR(waistY, proportionsFor(m).waist_to_knee, 1e-9);
  }
}

TEST(SkirtBlock, SideSeamsAndDartLegsHaveEqualSides) {
  const PatternDocument doc = draftSkirtBlock(defaultMeasurements());
  int darts = 0, sides = 0;
  for (const Seam& s : doc.seams) {
    EXPECT_NEAR(sideLength(doc, s.a), sideLength(doc, s.b), 1e-6) << s.name;
    (s.kind == SeamKind::Dart ? darts : sides)++;
  }
  EXPECT_EQ(darts, 4);
  EXPECT_EQ(sides, 2);
  // The side seam runs from the hem to the waist: a skirt length and a little for the hip curve.
  const Seam* left = findSeam(doc, "left side seam");
  ASSERT_NE(left, nullptr);
  EXPECT_GT(sideLength(doc, left->a), proportionsFor(defaultMeasurements()).waist_to_knee);
}

TEST(SkirtBlock, BackDartIsDeeperAndWiderThanFront) {
  // Aldrich takes more suppression at the back, over the seat.
  const PatternDocument doc = draftSkirtBlock(defaultMeasurements());
  const Seam* f = findSeam(doc, "skirt_front left dart");
  const Seam* b = findSeam(doc, "skirt_back left dart");
  ASSERT_TRUE(f && b);
  EXPECT_GT(sideLength(doc, b->a), sideLength(doc, f->a));
  const Panel& front = *doc.findPanel("skirt_front");
  const Panel& back = *doc.findPanel("skirt_back");
  const double frontIntake = boundaryPoint(front, f->a.from).x() - boundaryPoint(front, f->b.to).x();
  const double backIntake = boundaryPoint(back, b->a.from).x() - boundaryPoint(back, b->b.to).x();
  EXPECT_GT(std::abs(backIntake), std::abs(frontIntake));
}

TEST(SkirtBlock, NoFrontDartWhenTheSideSeamTakesAllItsSuppression) {
  // A straight figure (waist close to hip): the side seams alone shape the front waist, no slit dart;
  // the back keeps the 10 mm dart the method always takes over the seat.
  Measurements m = defaultMeasurements();
  m.waist_girth = m.hip_girth - 60.0;
  const PatternDocument doc = draftSkirtBlock(m);
  EXPECT_EQ(findSeam(doc, "skirt_front left dart"), nullptr);
  const Seam* back = findSeam(doc, "skirt_back left dart");
  ASSERT_NE(back, nullptr);
  const Panel& p = *doc.findPanel("skirt_back");
  EXPECT_NEAR(boundaryPoint(p, back->a.from).x() - boundaryPoint(p, back->b.to).x(), 10.0, 1e-9);
  EXPECT_FALSE(validateDocument(doc).hasErrors());
}

TEST(SkirtBlock, PlacedInFrontOfAndBehindTheBodyAtWaistHeight) {
  const Measurements m = defaultMeasurements();
  const PatternDocument doc = draftSkirtBlock(m);
  const Panel& front = *doc.findPanel("skirt_front");
  const Panel& back = *doc.findPanel("skirt_back");
  const double waistY = test::highestY(front);
  EXPECT_NEAR(placePoint(front.placement, Vec2(0.0, waistY)).y(), proportionsFor(m).waist_height, 1e-9);
  EXPECT_GT(front.placement.translation_mm.z(), m.hip_girth / (2.0 * 3.14159) * 0.8);
  EXPECT_LT(back.placement.translation_mm.z(), 0.0);
  // The back panel faces backwards: its normal (panel +z) turns to −z.
  EXPECT_NEAR((rotationMatrix(back.placement) * Vec3::UnitZ()).z(), -1.0, 1e-12);
}

}  // namespace
}  // namespace seamster
