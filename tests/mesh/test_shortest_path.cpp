// Dijkstra on known meshes: grid paths with known lengths, paths through picks, the boundary-restricted path
// along a convex arc, and a path on a curved 3D surface.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grid_mesh.h"
#include "mesh_fixtures.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/mesh/shortest_path.h"
#include "seamster/pattern/panel_geometry.h"

namespace seamster {
namespace {

using test::gridMesh;
using test::gridVertex;

TEST(ShortestPath, GridPathsHaveTheDiagonalAndManhattanLengths) {
  const TriMesh grid = gridMesh(10, 10);
  // Along the diagonals: (0,0) → (6,6) is six diagonal steps.
  std::vector<int> p = shortestPath(grid, gridVertex(10, 0, 0), gridVertex(10, 6, 6));
  EXPECT_EQ(p.size(), 7u);
  EXPECT_NEAR(pathLength(grid, p), 6.0 * std::sqrt(2.0), 1e-12);
  // (0,0) → (8,3): three diagonals and five axis steps.
  p = shortestPath(grid, gridVertex(10, 0, 0), gridVertex(10, 8, 3));
  EXPECT_NEAR(pathLength(grid, p), 3.0 * std::sqrt(2.0) + 5.0, 1e-12);
  // Against the diagonals, (7,0) → (0,7) can only go by axis steps: the Manhattan distance 14.
  p = shortestPath(grid, gridVertex(10, 7, 0), gridVertex(10, 0, 7));
  EXPECT_NEAR(pathLength(grid, p), 14.0, 1e-12);
  EXPECT_EQ(p.front(), gridVertex(10, 7, 0));
  EXPECT_EQ(p.back(), gridVertex(10, 0, 7));
  for (std::size_t i = 1; i < p.size(); ++i)
    EXPECT_NEAR((grid.vertices[static_cast<std::size_t>(p[i])] - grid.vertices[static_cast<std::size_t>(p[i - 1])]).norm(), 1.0, 1e-12);
}

TEST(ShortestPath, ThroughPicksConcatenatesTheLegs) {
  const TriMesh grid = gridMesh(10, 10);
  const std::vector<int> picks{gridVertex(10, 0, 0), gridVertex(10, 5, 0), gridVertex(10, 5, 5)};
  const std::vector<int> p = shortestPathThrough(grid, picks);
  EXPECT_NEAR(pathLength(grid, p), 10.0, 1e-12);  // 5 along x, then 5 along y
  EXPECT_EQ(p.size(), 11u);                       // the joint (5,0) once
  EXPECT_EQ(p[5], gridVertex(10, 5, 0));
}

TEST(ShortestPath, UnreachableOrInvalidGivesNothing) {
  TriMesh two = gridMesh(1, 1);
  two.vertices.emplace_back(5, 5, 0);  // an isolated vertex
  EXPECT_TRUE(shortestPath(two, 0, 4).empty());
  EXPECT_TRUE(shortestPath(two, 0, 99).empty());
  EXPECT_EQ(shortestPath(two, 2, 2), std::vector<int>{2});
}

TEST(ShortestPath, BoundaryRestrictedPathFollowsAConvexArc) {
  // A disk of radius 100 from four cubic quarter arcs. Between the ends of one quarter the free path cuts
  // across the inside (≈ chord 141 mm); along the boundary it must be the arc itself (157 mm).
  constexpr double k = 0.5522847498 * 100.0;
  Panel disk;
  disk.name = "disk";
  disk.fabric = "cotton";
  disk.outline = {Bezier{{{100, 0}, {100, k}, {k, 100}, {0, 100}}}, Bezier{{{0, 100}, {-k, 100}, {-100, k}, {-100, 0}}},
                  Bezier{{{-100, 0}, {-100, -k}, {-k, -100}, {0, -100}}}, Bezier{{{0, -100}, {k, -100}, {100, -k}, {100, 0}}}};
  Diagnostics diag;
  const GarmentMesh mesh = meshPattern(test::documentWith({disk}), {}, &diag);
  ASSERT_FALSE(diag.hasErrors());
  const auto& boundary = mesh.panels[0].boundary;
  const auto vertexAt = [&](double at) {
    for (const BoundaryVertex& b : boundary)
      if (std::abs(b.at - at) < 1e-9) return b.vertex;
    return -1;
  };
  const int a = vertexAt(0.0), b = vertexAt(1.0);
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  const std::vector<int> free = shortestPath(mesh.points, mesh.triangles, a, b);
  const std::vector<int> along = shortestPath(mesh.points, mesh.triangles, a, b, PathEdges::Boundary);
  const double arc = std::numbers::pi * 50.0;
  EXPECT_LT(pathLength(mesh.points, free), arc - 5.0);
  // The inscribed polygon of a 157 mm arc in ~10 mm chords is shorter by ≈ L·h²/(24 R²) ≈ 0.07 mm.
  EXPECT_NEAR(pathLength(mesh.points, along), arc, 0.2);
  // Vertex for vertex, the outline vertices of the first quarter.
  std::vector<int> expected;
  for (const BoundaryVertex& v : boundary)
    if (v.at <= 1.0 + 1e-9) expected.push_back(v.vertex);
  EXPECT_EQ(along, expected);
}

TEST(ShortestPath, WorksOnACurvedSurface) {
  // A grid bent onto a cylinder of radius 10 about the y axis: the shortest path between two points on the
  // same generator line runs straight along it.
  TriMesh grid = gridMesh(20, 10);
  for (Vec3& v : grid.vertices) {
    const double angle = v.x() * 0.1;
    v = Vec3(10.0 * std::sin(angle), v.y(), 10.0 * std::cos(angle));
  }
  const std::vector<int> p = shortestPath(grid, gridVertex(20, 7, 0), gridVertex(20, 7, 10));
  EXPECT_NEAR(pathLength(grid, p), 10.0, 1e-12);
}

}  // namespace
}  // namespace seamster
