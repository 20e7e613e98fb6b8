// The four preview views look the way their names say, and framing fits the scene into the picture.
#include <gtest/gtest.h>

#include "seamster/render/camera.h"

namespace seamster {
namespace {

TEST(Camera, ViewNamesRoundTripAndUnknownNamesAreRejected) {
  for (View view : {View::Front, View::Side, View::Back, View::ThreeQuarter})
    EXPECT_EQ(parseView(toString(view)), view);
  EXPECT_FALSE(parseView("bogus"));
  EXPECT_FALSE(parseView(""));
  EXPECT_FALSE(parseView("Front"));
}

TEST(Camera, ViewsLookAlongTheirAxesAtABodyFacingPlusZ) {
  const std::vector<Vec3> points = {Vec3(-0.3, 0.0, -0.2), Vec3(0.3, 1.7, 0.2)};
  const auto forward = [&](View v) { return frameView(v, points, 100, 140).forward(); };
  EXPECT_TRUE(forward(View::Front).isApprox(Vec3(0, 0, -1)));
  EXPECT_TRUE(forward(View::Side).isApprox(Vec3(-1, 0, 0)));
  EXPECT_TRUE(forward(View::Back).isApprox(Vec3(0, 0, 1)));
  EXPECT_TRUE(forward(View::ThreeQuarter).isApprox(Vec3(-1, 0, -1).normalized()));
  // Seen from the front, the body's left (+X) is on the picture's right and up is up.
  const Camera front = frameView(View::Front, points, 100, 140);
  EXPECT_GT(front.project(Vec3(0.3, 0.8, 0)).x(), front.project(Vec3(-0.3, 0.8, 0)).x());
  EXPECT_LT(front.project(Vec3(0, 1.7, 0)).y(), front.project(Vec3(0, 0, 0)).y());
  // From the back, left and right swap.
  const Camera back = frameView(View::Back, points, 100, 140);
  EXPECT_LT(back.project(Vec3(0.3, 0.8, 0)).x(), back.project(Vec3(-0.3, 0.8, 0)).x());
}

TEST(Camera, FramingFitsEveryPointWithinTheMarginAndIsTightOnOneSide) {
  const std::vector<Vec3> points = {Vec3(-0.25, 0.0, -0.15), Vec3(0.25, 0.0, 0.15), Vec3(0.0, 1.75, 0.0),
                                    Vec3(0.2, 1.0, 0.18)};
  for (bool orthographic : {false, true})
    for (View view : {View::Front, View::Side, View::Back, View::ThreeQuarter}) {
      Framing framing;
      framing.orthographic = orthographic;
      const Camera camera = frameView(view, points, 500, 700, framing);
      double minY = 1e9, maxY = -1e9;
      for (const Vec3& p : points) {
        const Vec3 q = camera.project(p);
        EXPECT_GT(q.z(), 0.0);
        EXPECT_GE(q.x(), 0.05 * 500 - 1e-6);
        EXPECT_LE(q.x(), 0.95 * 500 + 1e-6);
        minY = std::min(minY, q.y()), maxY = std::max(maxY, q.y());
      }
      // The figure is tall: height is the tight side, 90 % of the picture.
      EXPECT_NEAR(minY, 0.05 * 700, 1e-6);
      EXPECT_NEAR(maxY, 0.95 * 700, 1e-6);
    }
}

TEST(Camera, PerspectiveIsMildAndOrthographicHasNone) {
  // Two equal bars at different depths: under perspective the nearer looks larger, by less than the
  // depth ratio of a 20° lens would allow for a body-sized scene.
  const std::vector<Vec3> points = {Vec3(-0.3, 0.0, -0.3), Vec3(0.3, 1.8, 0.3)};
  const Camera persp = frameView(View::Front, points, 400, 400);
  const auto height = [](const Camera& c, double z) {
    return c.project(Vec3(0, 0, z)).y() - c.project(Vec3(0, 1, z)).y();
  };
  const double ratio = height(persp, 0.3) / height(persp, -0.3);
  EXPECT_GT(ratio, 1.05);
  EXPECT_LT(ratio, 1.25);
  Framing ortho;
  ortho.orthographic = true;
  const Camera flat = frameView(View::Front, points, 400, 400, ortho);
  EXPECT_NEAR(height(flat, 0.3), height(flat, -0.3), 1e-9);
}

}  // namespace
}  // namespace seamster
