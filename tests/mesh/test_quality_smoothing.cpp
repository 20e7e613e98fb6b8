// Triangle quality against closed forms; Laplacian smoothing that never lowers Q and keeps fixed vertices.
#include <gtest/gtest.h>

#include <cmath>

#include "grid_mesh.h"
#include "mesh_fixtures.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/mesh/mesh_quality.h"
#include "seamster/mesh/smoothing.h"

namespace seamster {
namespace {

TEST(Quality, KnownTriangles) {
  EXPECT_NEAR(triangleQuality({0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(3.0) / 2.0, 0}), 1.0, 1e-12);
  // Right isosceles with legs 1: A = ½, a² + b² + c² = 4, q = 4√3·½ / 4 = √3/2.
  EXPECT_NEAR(triangleQuality({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_EQ(triangleQuality({0, 0, 0}, {1, 0, 0}, {2, 0, 0}), 0.0);
  EXPECT_NEAR(triangleMinAngle_deg({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 45.0, 1e-12);
  const MeshQuality q = meshQuality(test::gridMesh(3, 3));
  EXPECT_EQ(q.triangles, 18);
  EXPECT_NEAR(q.mean, std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(q.min, std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(q.minAngle_deg, 45.0, 1e-12);
}

TEST(Smoothing, NeverLowersQualityOnTheExamples) {
  for (const std::string& file : test::exampleFiles()) {
    const PatternDocument doc = test::loadExample(file);
    for (int relax : {0, 5}) {
      MeshOptions options;
      options.relaxIterations = relax;
      const GarmentMesh raw = meshPattern(doc, options);
      options.smoothIterations = 10;
      const GarmentMesh smooth = meshPattern(doc, options);
      ASSERT_EQ(raw.panels.size(), smooth.panels.size());
      EXPECT_GE(meshQuality(smooth.points, smooth.triangles).mean, meshQuality(raw.points, raw.triangles).mean) << file;
      // Boundary and internal-line vertices stay put.
      for (const PanelMeshInfo& info : smooth.panels)
        for (const BoundaryVertex& b : info.boundary)
          EXPECT_EQ(smooth.points[static_cast<std::size_t>(b.vertex)], raw.points[static_cast<std::size_t>(b.vertex)]);
    }
  }
}

TEST(Smoothing, PullsADisplacedVertexBackToItsNeighboursCentre) {
  TriMesh grid = test::gridMesh(2, 2);
  std::vector<bool> fixed(grid.vertices.size(), true);
  fixed[4] = false;  // the centre (1, 1)
  grid.vertices[4] = Vec3(1.3, 0.8, 0.0);
  const double before = meshQuality(grid).mean;
  smoothLaplacian(grid, fixed, 0.5, 40);
  EXPECT_NEAR(grid.vertices[4].x(), 1.0, 1e-3);
  EXPECT_NEAR(grid.vertices[4].y(), 1.0, 1e-3);
  EXPECT_GT(meshQuality(grid).mean, before);
  EXPECT_EQ(grid.vertices[0], Vec3(0, 0, 0));
}

TEST(Smoothing, CurveSmoothingKeepsEndsAndStraightensAZigzag) {
  std::vector<Vec2> zigzag;
  for (int i = 0; i <= 10; ++i) zigzag.emplace_back(i, i % 2 == 0 ? 0.0 : 1.0);
  zigzag.back().y() = 0.0;
  smoothCurve(zigzag, 0.5, 600);  // slowest mode decays by 1 − λ(1 − cos π/10) ≈ 0.976 a pass
  EXPECT_EQ(zigzag.front(), Vec2(0, 0));
  EXPECT_EQ(zigzag.back(), Vec2(10, 0));
  for (const Vec2& p : zigzag) EXPECT_NEAR(p.y(), 0.0, 1e-3);
  // A straight, evenly spaced line is a fixed point.
  std::vector<Vec3> line{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  smoothCurve(line, 0.5, 10);
  EXPECT_NEAR((line[1] - Vec3(1, 1, 1)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace seamster
