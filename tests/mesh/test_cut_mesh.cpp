// Cutting a mesh along an edge path: two sides with equal vertex counts along the cut, every triangle kept.
#include <gtest/gtest.h>

#include "grid_mesh.h"
#include "seamster/mesh/cut_mesh.h"
#include "seamster/mesh/shortest_path.h"

namespace seamster {
namespace {

using test::gridMesh;
using test::gridVertex;

TEST(CutMesh, GridCutDownTheMiddleGivesTwoEqualHalves) {
  const TriMesh grid = gridMesh(6, 4);
  // The vertical line x = 3, from the bottom edge to the top edge.
  const std::vector<int> path = shortestPath(grid, gridVertex(6, 3, 0), gridVertex(6, 3, 4));
  ASSERT_EQ(path.size(), 5u);
  std::string error;
  const std::optional<MeshCut> cut = cutAlongPath(grid, path, 5, 0.5, &error);
  ASSERT_TRUE(cut) << error;
  EXPECT_EQ(cut->left.triangleCount(), 24);
  EXPECT_EQ(cut->right.triangleCount(), 24);
  EXPECT_EQ(cut->left.vertexCount(), 20);  // 4 columns × 5 rows each, the cut shared
  EXPECT_EQ(cut->right.vertexCount(), 20);
  ASSERT_EQ(cut->leftCut.size(), cut->rightCut.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_EQ(cut->left.vertices[static_cast<std::size_t>(cut->leftCut[i])], grid.vertices[static_cast<std::size_t>(path[i])]);
    EXPECT_EQ(cut->right.vertices[static_cast<std::size_t>(cut->rightCut[i])], grid.vertices[static_cast<std::size_t>(path[i])]);
  }
  // Walking up x = 3, the left side is x ≤ 3.
  for (const Vec3& v : cut->left.vertices) EXPECT_LE(v.x(), 3.0 + 1e-12);
  for (const Vec3& v : cut->right.vertices) EXPECT_GE(v.x(), 3.0 - 1e-12);
}

TEST(CutMesh, PathThatDoesNotSeparateIsRefused) {
  const TriMesh grid = gridMesh(6, 4);
  std::string error;
  const std::vector<int> inside = shortestPath(grid, gridVertex(6, 2, 1), gridVertex(6, 4, 1));
  EXPECT_FALSE(cutAlongPath(grid, inside, 0, 0.5, &error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(cutAlongPath(grid, {gridVertex(6, 0, 0), gridVertex(6, 5, 3)}, 0, 0.5, &error));
}

}  // namespace
}  // namespace seamster
