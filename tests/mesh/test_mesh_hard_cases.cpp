// Meshing under numerically awkward input: slivers, needle corners, seam ends a hair from a corner, edge
// lengths far larger or smaller than the panel. Each must give a valid mesh (every triangle counter-clockwise,
// the exact area of a straight-sided panel, equal seam counts) or a clear error, never a crash.
#include <gtest/gtest.h>

#include "mesh_fixtures.h"
#include "seamster/geometry/polygon.h"
#include "seamster/mesh/mesh_pattern.h"

namespace seamster {
namespace {

using test::documentWith;
using test::polygonPanel;

double checkedArea(const GarmentMesh& mesh) {
  double area = 0.0;
  for (const Triangle& t : mesh.triangles) {
    const double twice = orient2d(mesh.points[static_cast<std::size_t>(t[0])], mesh.points[static_cast<std::size_t>(t[1])],
                                  mesh.points[static_cast<std::size_t>(t[2])]);
    EXPECT_GT(twice, 0.0);
    area += 0.5 * twice;
  }
  return area;
}

GarmentMesh meshOrFail(const PatternDocument& doc, double h) {
  Diagnostics diag;
  MeshOptions options;
  options.edgeLength_mm = h;
  GarmentMesh mesh = meshPattern(doc, options, &diag);
  EXPECT_FALSE(diag.hasErrors()) << (diag.items().empty() ? "" : diag.items().front().message);
  return mesh;
}

TEST(MeshHardCases, SliverStripNarrowerThanTheEdgeLength) {
  const GarmentMesh mesh = meshOrFail(documentWith({polygonPanel("strip", {{0, 0}, {300, 0}, {300, 4}, {0, 4}})}), 10.0);
  EXPECT_NEAR(checkedArea(mesh), 1200.0, 1e-9);
}

TEST(MeshHardCases, NeedleCornerOfFiveDegrees) {
  const GarmentMesh mesh = meshOrFail(documentWith({polygonPanel("wedge", {{0, 0}, {200, 0}, {200, 17.5}})}), 10.0);
  EXPECT_NEAR(checkedArea(mesh), 0.5 * 200 * 17.5, 1e-9);
}

TEST(MeshHardCases, EdgeLengthLargerThanThePanel) {
  const GarmentMesh mesh = meshOrFail(documentWith({polygonPanel("square", {{0, 0}, {100, 0}, {100, 100}, {0, 100}})}), 500.0);
  EXPECT_EQ(mesh.panels[0].boundary.size(), 4u);
  EXPECT_NEAR(checkedArea(mesh), 10000.0, 1e-9);
}

TEST(MeshHardCases, FineEdgeLengthOnASmallPanel) {
  const GarmentMesh mesh = meshOrFail(documentWith({polygonPanel("square", {{0, 0}, {20, 0}, {20, 20}, {0, 20}})}), 0.5);
  EXPECT_NEAR(checkedArea(mesh), 400.0, 1e-9);
  EXPECT_GT(mesh.vertexCount(), 1500);
}

TEST(MeshHardCases, SeamEndAHairFromACorner) {
  // The seam starts 1 µm along segment 1: a 1 µm boundary edge next to the corner, still a valid mesh.
  const std::vector<Vec2> square{{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  const PatternDocument doc = documentWith(
      {polygonPanel("a", square), polygonPanel("b", square)},
      {test::seam("s", SeamKind::Sewing, {"a", 1.00001, 2.0, SeamDirection::Forward}, {"b", 3.0, 4.0, SeamDirection::Reverse})});
  const GarmentMesh mesh = meshOrFail(doc, 10.0);
  EXPECT_NEAR(checkedArea(mesh), 20000.0, 1e-6);
  EXPECT_EQ(mesh.seams[0].sideA.size(), mesh.seams[0].sideB.size());
}

TEST(MeshHardCases, AbsurdlyFineEdgeLengthIsRefused) {
  Diagnostics diag;
  MeshOptions options;
  options.edgeLength_mm = 0.001;  // metres typed as millimetres: billions of vertices
  const GarmentMesh mesh =
      meshPattern(documentWith({polygonPanel("square", {{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}})}), options, &diag);
  EXPECT_TRUE(diag.hasErrors());
  EXPECT_EQ(mesh.vertexCount(), 0);
}

}  // namespace
}  // namespace seamster
