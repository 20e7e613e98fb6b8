// Plane sections against shapes whose loops are known exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "body/test_meshes.h"
#include "seamster/body/cross_section.h"

namespace seamster {
namespace {

TEST(CrossSection, BoxSectionIsItsRectangle) {
  const TriMesh box = test::box(Vec3(-0.2, 0, -0.1), Vec3(0.2, 1.7, 0.1));
  const std::vector<SectionLoop> loops = transverseSection(box, 0.9);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_NEAR(loopLength(loops[0]), 2 * (0.4 + 0.2), 1e-12);
  EXPECT_NEAR(convexHullPerimeter(loops[0], Vec3::UnitY()), 1.2, 1e-12);
  EXPECT_NEAR(loopMinX(loops[0]), -0.2, 1e-12);
  EXPECT_NEAR(loopMaxX(loops[0]), 0.2, 1e-12);
  EXPECT_TRUE(loopCentroid(loops[0]).isApprox(Vec3(0, 0.9, 0), 1e-12));
  EXPECT_TRUE(transverseSection(box, 2.0).empty());
  // Planes through vertices: those count as in front, so the top face gives its rim and the bottom
  // face (every vertex in front) nothing.
  const std::vector<SectionLoop> top = transverseSection(box, 1.7);
  ASSERT_EQ(top.size(), 1u);
  EXPECT_NEAR(loopLength(top[0]), 1.2, 1e-12);
  EXPECT_TRUE(transverseSection(box, 0.0).empty());
}

TEST(CrossSection, SphereSectionIsAPolygonInsideItsCircle) {
  const double r = 0.5;
  const TriMesh sphere = test::icosphere(r, 5);
  for (double y : {0.0, 0.2, -0.35}) {
    const std::vector<SectionLoop> loops = planeSection(sphere, Vec3(0, y, 0), Vec3::UnitY());
    ASSERT_EQ(loops.size(), 1u);
    const double circle = 2 * M_PI * std::sqrt(r * r - y * y);
    // The mesh lies inside the sphere by at most its chord depth (< 0.2 mm at level 5).
    EXPECT_LT(loopLength(loops[0]), circle);
    EXPECT_GT(loopLength(loops[0]), circle * (1 - 1e-3));
  }
  // An oblique plane cuts the same circle.
  const Vec3 n = Vec3(1, 1, 1).normalized();
  const std::vector<SectionLoop> loops = planeSection(sphere, 0.3 * n, n);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_NEAR(loopLength(loops[0]), 2 * M_PI * 0.4, 2 * M_PI * 0.4 * 1e-3);
}

TEST(CrossSection, TwoLegsGiveTwoLoopsAndHullBridgesHollows) {
  TriMesh legs = test::box(Vec3(-0.2, 0, -0.05), Vec3(-0.1, 1, 0.05));
  test::append(legs, test::box(Vec3(0.1, 0, -0.05), Vec3(0.2, 1, 0.05)));
  EXPECT_EQ(transverseSection(legs, 0.5).size(), 2u);

  // An L-shaped loop: its hull cuts the inner corner off with one diagonal.
  const SectionLoop ell{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 0, 1), Vec3(1, 0, 1), Vec3(1, 0, 2), Vec3(0, 0, 2)};
  EXPECT_NEAR(loopLength(ell), 8.0, 1e-12);
  EXPECT_NEAR(convexHullPerimeter(ell, Vec3::UnitY()), 2 + 1 + std::sqrt(2.0) + 1 + 2, 1e-12);
}

}  // namespace
}  // namespace seamster
