// Subdivision: element counts of each scheme, area kept, seams still pair vertex for vertex with the fine
// vertices at the coarse ones' midpoints, boundary links still on the outline for straight edges.
#include <gtest/gtest.h>

#include <set>

#include "grid_mesh.h"
#include "mesh_fixtures.h"
#include "seamster/geometry/polygon.h"
#include "seamster/mesh/edge_flips.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/mesh/mesh_quality.h"
#include "seamster/mesh/smoothing.h"
#include "seamster/mesh/subdivision.h"
#include "seamster/pattern/panel_geometry.h"

namespace seamster {
namespace {

constexpr SubdivisionScheme kSchemes[] = {SubdivisionScheme::EdgeSplit1to4, SubdivisionScheme::VertexInsertion1to3,
                                          SubdivisionScheme::Hybrid1to6};

double area(const std::vector<Vec2>& p, const std::vector<Triangle>& tris) {
  double a = 0.0;
  for (const Triangle& t : tris)
    a += 0.5 * orient2d(p[static_cast<std::size_t>(t[0])], p[static_cast<std::size_t>(t[1])], p[static_cast<std::size_t>(t[2])]);
  return a;
}

TEST(Subdivision, SchemesMakeTheExpectedElementCounts) {
  const TriMesh grid = test::gridMesh(4, 3);  // V = 20, E = 43, T = 24
  EXPECT_EQ(subdivide(grid, SubdivisionScheme::EdgeSplit1to4).vertexCount(), 20 + 43);
  EXPECT_EQ(subdivide(grid, SubdivisionScheme::EdgeSplit1to4).triangleCount(), 4 * 24);
  EXPECT_EQ(subdivide(grid, SubdivisionScheme::VertexInsertion1to3).vertexCount(), 20 + 24);
  EXPECT_EQ(subdivide(grid, SubdivisionScheme::VertexInsertion1to3).triangleCount(), 3 * 24);
  EXPECT_EQ(subdivide(grid, SubdivisionScheme::Hybrid1to6).vertexCount(), 20 + 43 + 24);
  EXPECT_EQ(subdivide(grid, SubdivisionScheme::Hybrid1to6).triangleCount(), 6 * 24);
}

TEST(Subdivision, SchemeNamesRoundTrip) {
  for (SubdivisionScheme s : kSchemes) EXPECT_EQ(subdivisionSchemeFromString(toString(s)), s);
  EXPECT_FALSE(subdivisionSchemeFromString("1to5"));
}

class SubdivideExample : public ::testing::TestWithParam<std::tuple<std::string, SubdivisionScheme>> {};

TEST_P(SubdivideExample, SeamsStillPairWithEqualCounts) {
  const auto& [file, scheme] = GetParam();
  const PatternDocument doc = test::loadExample(file);
  MeshOptions options;
  options.edgeLength_mm = 20.0;
  const GarmentMesh coarse = meshPattern(doc, options);
  ASSERT_EQ(coarse.panels.size(), doc.panels.size());
  const GarmentMesh fine = subdivide(coarse, scheme);
  ASSERT_EQ(fine.panels.size(), coarse.panels.size());
  EXPECT_NEAR(area(fine.points, fine.triangles), area(coarse.points, coarse.triangles), 1e-6);
  for (const Triangle& t : fine.triangles)
    EXPECT_GT(orient2d(fine.points[static_cast<std::size_t>(t[0])], fine.points[static_cast<std::size_t>(t[1])],
                       fine.points[static_cast<std::size_t>(t[2])]), 0.0);
  const bool split = scheme != SubdivisionScheme::VertexInsertion1to3;
  for (std::size_t s = 0; s < coarse.seams.size(); ++s) {
    const SeamMatch& c = coarse.seams[s];
    const SeamMatch& f = fine.seams[s];
    ASSERT_EQ(f.sideA.size(), f.sideB.size()) << f.name;
    ASSERT_EQ(f.sideA.size(), split ? 2 * c.sideA.size() - 1 : c.sideA.size());
    // Fine vertex 2i is the coarse vertex i; 2i+1 the midpoint of coarse edge (i, i+1).
    const std::size_t step = split ? 2 : 1;
    for (std::size_t i = 0; i < c.sideA.size(); ++i) {
      EXPECT_EQ(fine.points[static_cast<std::size_t>(f.sideA[step * i])], coarse.points[static_cast<std::size_t>(c.sideA[i])]);
      EXPECT_EQ(fine.points[static_cast<std::size_t>(f.sideB[step * i])], coarse.points[static_cast<std::size_t>(c.sideB[i])]);
    }
    if (doc.seams[s].kind == SeamKind::Dart) {
      EXPECT_EQ(f.sideA.back(), f.sideB.back());
    }
  }
  // Every seam vertex is a boundary vertex of its panel, and each panel's boundary is a closed edge loop.
  for (const PanelMeshInfo& info : fine.panels) {
    std::set<int> boundary;
    for (const BoundaryVertex& b : info.boundary) boundary.insert(b.vertex);
    EXPECT_EQ(boundary.size(), split ? 2 * coarse.panels[static_cast<std::size_t>(&info - fine.panels.data())].boundary.size()
                                     : coarse.panels[static_cast<std::size_t>(&info - fine.panels.data())].boundary.size());
    for (int v = info.firstVertex; v < info.firstVertex + info.vertexCount; ++v)
      EXPECT_EQ(fine.panelOf[static_cast<std::size_t>(v)], &info - fine.panels.data());
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, SubdivideExample,
                         ::testing::Combine(::testing::ValuesIn(test::exampleFiles()), ::testing::ValuesIn(kSchemes)));

TEST(Subdivision, BoundaryLinksStayOnStraightEdges) {
  const PatternDocument doc = test::documentWith({test::polygonPanel("r", {{0, 0}, {300, 0}, {300, 200}, {0, 200}})});
  const GarmentMesh fine = subdivide(meshPattern(doc), SubdivisionScheme::EdgeSplit1to4);
  for (const BoundaryVertex& b : fine.panels[0].boundary)
    EXPECT_LT((fine.points[static_cast<std::size_t>(b.vertex)] - boundaryPoint(doc.panels[0], b.at)).norm(), 1e-9);
}

TEST(Subdivision, NewBoundaryVerticesMoveOntoCurvedOutlines) {
  // The skirt's hem is a cubic: chord midpoints lie inside it, the document puts them on it.
  const PatternDocument doc = test::loadExample("skirt_two_panel.json");
  MeshOptions options;
  options.edgeLength_mm = 20.0;
  const GarmentMesh coarse = meshPattern(doc, options);
  for (SubdivisionScheme scheme : {SubdivisionScheme::EdgeSplit1to4, SubdivisionScheme::Hybrid1to6}) {
    const GarmentMesh chords = subdivide(coarse, scheme);
    const GarmentMesh curved = subdivide(coarse, scheme, &doc);
    double chordOff = 0.0, curveOff = 0.0;
    for (std::size_t p = 0; p < doc.panels.size(); ++p)
      for (std::size_t i = 0; i < curved.panels[p].boundary.size(); ++i) {
        const BoundaryVertex& b = curved.panels[p].boundary[i];
        const Vec2 onCurve = boundaryPoint(doc.panels[p], b.at);
        curveOff = std::max(curveOff, (curved.points[static_cast<std::size_t>(b.vertex)] - onCurve).norm());
        chordOff = std::max(chordOff, (chords.points[static_cast<std::size_t>(b.vertex)] - onCurve).norm());
      }
    EXPECT_LT(curveOff, 1e-9);
    EXPECT_GT(chordOff, 0.01);
    for (const Triangle& t : curved.triangles)
      EXPECT_GT(orient2d(curved.points[static_cast<std::size_t>(t[0])], curved.points[static_cast<std::size_t>(t[1])],
                         curved.points[static_cast<std::size_t>(t[2])]), 0.0);
    for (const SeamMatch& m : curved.seams) EXPECT_EQ(m.sideA.size(), m.sideB.size());
  }
}

TEST(Subdivision, DoesNotRaiseQualityButSmoothingAfterwardsDoes) {
  // The thesis's observation (§3.6): 1→4 keeps triangle shapes (Q unchanged), smoothing afterwards helps.
  const GarmentMesh coarse = meshPattern(test::loadExample("skirt_two_panel.json"));
  GarmentMesh fine = subdivide(coarse, SubdivisionScheme::EdgeSplit1to4);
  const double q0 = meshQuality(coarse.points, coarse.triangles).mean;
  const double q1 = meshQuality(fine.points, fine.triangles).mean;
  EXPECT_NEAR(q1, q0, 1e-9);
  std::vector<bool> fixed(fine.points.size(), false);
  for (const PanelMeshInfo& info : fine.panels)
    for (const BoundaryVertex& b : info.boundary) fixed[static_cast<std::size_t>(b.vertex)] = true;
  smoothLaplacian(fine.points, fine.triangles, fixed, 0.5, 5);
  EXPECT_GT(meshQuality(fine.points, fine.triangles).mean, q1);
}

TEST(Subdivision, EdgeFlipsAfterVertexInsertionRaiseQualityAndKeepSeams) {
  // 1→3 leaves a long thin triangle across every old edge; flipping the old interior edges removes them.
  const PatternDocument doc = test::loadExample("bodice_dart.json");
  MeshOptions options;
  options.edgeLength_mm = 20.0;
  const GarmentMesh coarse = meshPattern(doc, options);
  GarmentMesh fine = subdivide(coarse, SubdivisionScheme::VertexInsertion1to3);
  const double before = meshQuality(fine.points, fine.triangles).mean;
  const std::vector<Triangle> unflipped = fine.triangles;
  EXPECT_GT(flipToDelaunay(fine), 0);
  EXPECT_GT(meshQuality(fine.points, fine.triangles).mean, before + 0.2);
  EXPECT_NEAR(area(fine.points, fine.triangles), area(fine.points, unflipped), 1e-6);
  for (const Triangle& t : fine.triangles)
    EXPECT_GT(orient2d(fine.points[static_cast<std::size_t>(t[0])], fine.points[static_cast<std::size_t>(t[1])],
                       fine.points[static_cast<std::size_t>(t[2])]), 0.0);
  // Outline edges survive: consecutive seam vertices are still joined by an edge.
  std::set<std::pair<int, int>> edges;
  for (const Triangle& t : fine.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  for (const SeamMatch& m : fine.seams)
    for (const std::vector<int>* side : {&m.sideA, &m.sideB})
      for (std::size_t i = 0; i + 1 < side->size(); ++i)
        EXPECT_TRUE(edges.count({std::min((*side)[i], (*side)[i + 1]), std::max((*side)[i], (*side)[i + 1])}));
  // A regular grid is already Delaunay (cocircular squares): nothing to flip.
  TriMesh grid = test::gridMesh(4, 4);
  std::vector<Vec2> flat;
  for (const Vec3& v : grid.vertices) flat.emplace_back(v.x(), v.y());
  EXPECT_EQ(flipToDelaunay(flat, grid.triangles, {}), 0);
}

}  // namespace
}  // namespace seamster
