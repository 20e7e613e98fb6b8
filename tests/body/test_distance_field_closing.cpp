// The closing of the distance field (the body as a layer of cloth sees it): a crease narrower than twice
// the radius is bridged, and a body without creases keeps its distances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "body/test_meshes.h"
#include "seamster/body/distance_field.h"

namespace seamster {
namespace {

// Two balls of 10 cm radius whose surfaces are `gap` apart along x, as one mesh of two closed parts.
TriMesh twoBalls(double gap) {
  const double r = 0.1, c = r + 0.5 * gap;
  TriMesh mesh = test::icosphere(r, 4, Vec3(-c, 0, 0));
  const TriMesh right = test::icosphere(r, 4, Vec3(c, 0, 0));
  const int offset = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), right.vertices.begin(), right.vertices.end());
  for (Triangle t : right.triangles) mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return mesh;
}

TEST(DistanceFieldClosing, BridgesACreaseNarrowerThanTwiceTheRadius) {
  const DistanceField field = DistanceField::build(twoBalls(0.006), 0.002);
  const DistanceField bridged = field.closed(0.004);
  // Midway between the balls: 3 mm from either surface before, inside the bridge after.
  EXPECT_NEAR(field.exactDistance(Vec3::Zero()), 0.003, 0.1e-3);
  EXPECT_GT(field.distance(Vec3::Zero()), 0.001);  // the grid cuts the ridge between the balls by a cell/2
  EXPECT_LT(bridged.distance(Vec3::Zero()), 0.0);
  // The balls grown by 4 mm overlap in a lens of radius √(104² − 103²) = 14.4 mm around the axis: 8 mm
  // off the axis (3.3 mm from either ball) is 6.4 mm from its rim, more than the radius, so bridged too.
  EXPECT_LT(bridged.distance(Vec3(0, 0.008, 0)), 0.0);
  // The far sides of the balls are not moved at all.
  for (const Vec3& p : {Vec3(-0.205, 0, 0), Vec3(0.205, 0, 0), Vec3(-0.1, 0.103, 0)})
    EXPECT_NEAR(bridged.distance(p), field.distance(p), 0.25e-3) << p.transpose();
}

TEST(DistanceFieldClosing, LeavesACreaseWiderThanTwiceTheRadiusOpen) {
  const DistanceField field = DistanceField::build(twoBalls(0.012), 0.002);
  const DistanceField bridged = field.closed(0.004);
  EXPECT_NEAR(bridged.distance(Vec3::Zero()), field.distance(Vec3::Zero()), 0.25e-3);
  EXPECT_GT(bridged.distance(Vec3::Zero()), 0.005);
}

TEST(DistanceFieldClosing, MovesABallsSurfaceByAFractionOfAMillimetre) {
  const DistanceField field = DistanceField::build(test::icosphere(0.1, 4), 0.004);
  const DistanceField bridged = field.closed(0.004);
  const Eigen::Vector3i n = field.nodeCounts();
  double largest = 0.0;
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) {
        const Vec3 p = field.origin() + field.cellSize() * Vec3(i, j, k);
        largest = std::max(largest, std::abs(bridged.distance(p) - field.distance(p)));
      }
  ::testing::Test::RecordProperty("largest_change_m", std::to_string(largest));
  EXPECT_LE(largest, 0.25e-3) << largest;
}

}  // namespace
}  // namespace seamster
