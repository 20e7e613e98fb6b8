// Topology checks and repairs, unit detection and body preparation on meshes with known answers.
#include <gtest/gtest.h>

#include "body/test_meshes.h"
#include "seamster/body/body.h"
#include "seamster/body/body_topology.h"

namespace seamster {
namespace {

TEST(BodyTopology, ClosedBoxHasNoOpenOrNonManifoldEdges) {
  const TriMesh cube = test::box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const EdgeTopology topo = edgeTopology(cube);
  EXPECT_EQ(topo.boundaryEdges, 0);
  EXPECT_EQ(topo.nonManifoldEdges, 0);
  EXPECT_EQ(topo.holes, 0);
  EXPECT_NEAR(signedVolume(cube), 8.0, 1e-12);
  EXPECT_NEAR(surfaceArea(cube), 24.0, 1e-12);
}

TEST(BodyTopology, MissingFaceIsOneHoleOfFourEdges) {
  TriMesh cube = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  cube.triangles.erase(cube.triangles.begin(), cube.triangles.begin() + 2);  // one quad
  const EdgeTopology topo = edgeTopology(cube);
  EXPECT_EQ(topo.boundaryEdges, 4);
  EXPECT_EQ(topo.holes, 1);
  EXPECT_EQ(topo.nonManifoldEdges, 0);
}

TEST(BodyTopology, FinMakesNonManifoldEdge) {
  TriMesh cube = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  cube.vertices.emplace_back(0.5, 2.0, 0.5);
  cube.triangles.push_back({2, 3, 8});  // on the edge (2, 3), already shared by two faces
  EXPECT_EQ(edgeTopology(cube).nonManifoldEdges, 1);
}

TEST(BodyTopology, OrientOutwardFixesSingleAndGlobalFlips) {
  TriMesh cube = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  std::swap(cube.triangles[5][1], cube.triangles[5][2]);
  EXPECT_EQ(orientOutward(cube), 1);
  EXPECT_NEAR(signedVolume(cube), 1.0, 1e-12);

  for (Triangle& t : cube.triangles) std::swap(t[1], t[2]);  // inside out
  EXPECT_EQ(orientOutward(cube), 12);
  EXPECT_NEAR(signedVolume(cube), 1.0, 1e-12);
  EXPECT_EQ(orientOutward(cube), 0);
}

TEST(BodyTopology, KeepsLargestComponentByArea) {
  TriMesh mesh = test::box(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1));
  test::append(mesh, test::box(Vec3(1, 0, 0), Vec3(2, 1, 1)));
  EXPECT_EQ(keepLargestComponent(mesh), 2);
  EXPECT_EQ(mesh.vertexCount(), 8);
  EXPECT_NEAR(signedVolume(mesh), 1.0, 1e-12);
}

TEST(BodyTopology, SplitsVertexWhereTwoBoxesTouch) {
  // Two boxes sharing only the corner (1, 1, 1): one vertex with two separate fans of triangles.
  TriMesh mesh = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  TriMesh other = test::box(Vec3(1, 1, 1), Vec3(2, 2, 2));
  test::append(mesh, other);
  for (Triangle& t : mesh.triangles)
    for (int& v : t)
      if (v == 8) v = 7;  // weld the second box's corner (1, 1, 1) onto the first's
  EXPECT_EQ(splitPinchedVertices(mesh), 1);
  EXPECT_EQ(splitPinchedVertices(mesh), 0);
  EXPECT_EQ(edgeTopology(mesh).boundaryEdges, 0);
}

TEST(BodyTopology, RemovesDegenerateTriangles) {
  TriMesh cube = test::box(Vec3(0, 0, 0), Vec3(1, 1, 1));
  cube.triangles.push_back({0, 0, 1});
  cube.vertices.emplace_back(5, 5, 5);  // unused
  EXPECT_EQ(removeDegenerateTriangles(cube), 1);
  EXPECT_EQ(cube.vertexCount(), 8);
  EXPECT_EQ(cube.triangleCount(), 12);
}

TEST(LengthUnit, DetectedFromAStandingHeight) {
  EXPECT_EQ(detectLengthUnit(1.72), LengthUnit::Metre);
  EXPECT_EQ(detectLengthUnit(16.66), LengthUnit::Decimetre);
  EXPECT_EQ(detectLengthUnit(172.0), LengthUnit::Centimetre);
  EXPECT_EQ(detectLengthUnit(1720.0), LengthUnit::Millimetre);
  EXPECT_EQ(detectLengthUnit(67.0), LengthUnit::Inch);
  EXPECT_FALSE(detectLengthUnit(3.0).has_value());
  EXPECT_FALSE(detectLengthUnit(0.0).has_value());
  EXPECT_EQ(parseLengthUnit("cm"), LengthUnit::Centimetre);
  EXPECT_FALSE(parseLengthUnit("furlong").has_value());
  EXPECT_DOUBLE_EQ(metresPerUnit(LengthUnit::Inch), 0.0254);
}

TEST(PrepareBody, ScalesCentimetresAndPutsFeetOnTheFloor) {
  // A 170 cm tall, 40 cm wide, 25 cm deep slab standing with its feet at y = -85 cm.
  TriMesh slab = test::box(Vec3(-20, -85, -12.5), Vec3(20, 85, 12.5));
  Diagnostics diag;
  const auto body = prepareBody(slab, {}, diag);
  ASSERT_TRUE(body.has_value());
  EXPECT_EQ(body->unit, LengthUnit::Centimetre);
  EXPECT_TRUE(body->unitDetected);
  double lo = 1e9, hi = -1e9;
  for (const Vec3& p : body->mesh.vertices) {
    lo = std::min(lo, p.y());
    hi = std::max(hi, p.y());
  }
  EXPECT_NEAR(lo, 0.0, 1e-12);
  EXPECT_NEAR(hi, 1.70, 1e-12);
}

TEST(PrepareBody, GivenUnitOverridesDetection) {
  Diagnostics diag;
  const auto body = prepareBody(test::box(Vec3(-2, 0, -1), Vec3(2, 17, 1)), {LengthUnit::Decimetre, true}, diag);
  ASSERT_TRUE(body.has_value());
  EXPECT_FALSE(body->unitDetected);
  EXPECT_EQ(body->unit, LengthUnit::Decimetre);
}

TEST(PrepareBody, RejectsEmptyOpenAndCubicMeshes) {
  Diagnostics empty;
  EXPECT_FALSE(prepareBody(TriMesh{}, {}, empty).has_value());
  EXPECT_NE(empty.items().at(0).message.find("no triangles"), std::string::npos);

  TriMesh open = test::box(Vec3(-0.2, 0, -0.1), Vec3(0.2, 1.7, 0.1));
  open.triangles.pop_back();
  Diagnostics holes;
  EXPECT_FALSE(prepareBody(open, {}, holes).has_value());
  EXPECT_NE(holes.items().at(0).message.find("not watertight"), std::string::npos);

  Diagnostics cube;
  EXPECT_FALSE(prepareBody(test::box(Vec3(0, 0, 0), Vec3(2, 2, 2)), {}, cube).has_value());
  EXPECT_NE(cube.items().back().message.find("not a standing body"), std::string::npos);

  Diagnostics tiny;
  EXPECT_FALSE(prepareBody(test::box(Vec3(0, 0, 0), Vec3(0.1, 0.3, 0.1)), {}, tiny).has_value());
  EXPECT_NE(tiny.items().back().message.find("cannot tell the unit"), std::string::npos);
}

TEST(PrepareBody, WarnsAboutExtraPartsAndFlippedTriangles) {
  TriMesh mesh = test::box(Vec3(-0.2, 0, -0.1), Vec3(0.2, 1.7, 0.1));
  std::swap(mesh.triangles[3][1], mesh.triangles[3][2]);
  test::append(mesh, test::box(Vec3(1, 0, 0), Vec3(1.01, 0.01, 0.01)));
  Diagnostics diag;
  const auto body = prepareBody(mesh, {}, diag);
  ASSERT_TRUE(body.has_value());
  EXPECT_FALSE(diag.hasErrors());
  ASSERT_EQ(diag.items().size(), 2u);
  EXPECT_NE(diag.items()[0].message.find("2 separate parts"), std::string::npos);
  EXPECT_NE(diag.items()[1].message.find("fixed 1 triangle"), std::string::npos);
  EXPECT_GT(signedVolume(body->mesh), 0.0);
}

}  // namespace
}  // namespace seamster
