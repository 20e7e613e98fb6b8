// meshPattern on the shipped examples and on small patterns with known answers: areas, vertex density,
// equal seam counts, dart tips, junctions, internal lines as edges, refusal of bad outlines.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "mesh_fixtures.h"
#include "seamster/geometry/polygon.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/mesh/mesh_quality.h"
#include "seamster/mesh/mesh_report.h"
#include "seamster/pattern/panel_geometry.h"

namespace seamster {
namespace {

using test::documentWith;
using test::polygonPanel;

std::vector<Triangle> panelTriangles(const GarmentMesh& m, const PanelMeshInfo& info) {
  return {m.triangles.begin() + info.firstTriangle, m.triangles.begin() + info.firstTriangle + info.triangleCount};
}

double meshArea(const GarmentMesh& m, const PanelMeshInfo& info) {
  double a = 0.0;
  for (const Triangle& t : panelTriangles(m, info))
    a += 0.5 * orient2d(m.points[static_cast<std::size_t>(t[0])], m.points[static_cast<std::size_t>(t[1])],
                        m.points[static_cast<std::size_t>(t[2])]);
  return a;
}

bool hasEdge(const GarmentMesh& m, int a, int b) {
  for (const Triangle& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      if ((t[static_cast<std::size_t>(k)] == a && t[static_cast<std::size_t>((k + 1) % 3)] == b) ||
          (t[static_cast<std::size_t>(k)] == b && t[static_cast<std::size_t>((k + 1) % 3)] == a))
        return true;
  return false;
}

class ExampleMesh : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(ExampleMesh, MeshesWithEqualSeamCountsAndTheRightArea) {
  const auto& [file, h] = GetParam();
  const PatternDocument doc = test::loadExample(file);
  Diagnostics diag;
  MeshOptions options;
  options.edgeLength_mm = h;
  const GarmentMesh mesh = meshPattern(doc, options, &diag);
  ASSERT_FALSE(diag.hasErrors()) << diag.items().front().message;
  ASSERT_EQ(mesh.panels.size(), doc.panels.size());
  for (std::size_t p = 0; p < doc.panels.size(); ++p) {
    const PanelMeshInfo& info = mesh.panels[p];
    // The boundary polygon is inscribed in the curved outline: the area deficit is at most the sagitta
    // band, about perimeter · h² / (8 R); 1 % covers the examples' curves at 20 mm.
    EXPECT_NEAR(meshArea(mesh, info), panelArea(doc.panels[p]), 0.01 * panelArea(doc.panels[p])) << info.name;
    for (const Triangle& t : panelTriangles(mesh, info))
      EXPECT_GT(orient2d(mesh.points[static_cast<std::size_t>(t[0])], mesh.points[static_cast<std::size_t>(t[1])],
                         mesh.points[static_cast<std::size_t>(t[2])]), 0.0);
    for (const BoundaryVertex& b : info.boundary)
      EXPECT_LT((mesh.points[static_cast<std::size_t>(b.vertex)] - boundaryPoint(doc.panels[p], b.at)).norm(), 1e-9);
  }
  ASSERT_EQ(mesh.seams.size(), doc.seams.size());
  for (std::size_t s = 0; s < doc.seams.size(); ++s) {
    const SeamMatch& m = mesh.seams[s];
    EXPECT_EQ(m.sideA.size(), m.sideB.size()) << m.name;
    EXPECT_GE(m.sideA.size(), 2u);
    // Each side starts at its seam's start point, walking in the side's sewing direction.
    for (auto [side, verts] : {std::pair{&doc.seams[s].a, &m.sideA}, std::pair{&doc.seams[s].b, &m.sideB}}) {
      const Panel& panel = *doc.findPanel(side->panel);
      const Vec2 start = boundaryPoint(panel, side->direction == SeamDirection::Forward ? side->from : side->to);
      EXPECT_LT((mesh.points[static_cast<std::size_t>(verts->front())] - start).norm(), 1e-9) << m.name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleMesh,
                         ::testing::Combine(::testing::ValuesIn(test::exampleFiles()), ::testing::Values(5.0, 10.0, 20.0)));

TEST(MeshPattern, ExamplesReachQualityPointNineAtTenMillimetres) {
  for (const std::string& file : test::exampleFiles()) {
    const PatternDocument doc = test::loadExample(file);
    const GarmentMesh mesh = meshPattern(doc);
    ASSERT_EQ(mesh.panels.size(), doc.panels.size()) << file;
    for (const PanelMeshInfo& info : mesh.panels) {
      const MeshQuality q = meshQuality(mesh.points, panelTriangles(mesh, info));
      EXPECT_GE(q.mean, 0.9) << file << " " << info.name;
      EXPECT_GE(q.minAngle_deg, 20.0) << file << " " << info.name;
    }
  }
}

TEST(MeshPattern, RectangleHasExactAreaAndEquilateralDensity) {
  const PatternDocument doc = documentWith({polygonPanel("r", {{0, 0}, {300, 0}, {300, 200}, {0, 200}})});
  const double h = 10.0;
  const GarmentMesh mesh = meshPattern(doc);
  ASSERT_EQ(mesh.panels.size(), 1u);
  EXPECT_NEAR(meshArea(mesh, mesh.panels[0]), 60000.0, 1e-6);
  EXPECT_EQ(mesh.panels[0].boundary.size(), 100u);  // perimeter 1000 mm in 10 mm steps
  // Equilateral triangles of side h: one vertex per (√3/2)·h² of area, plus half a vertex per boundary step.
  const double expected = 60000.0 / (std::sqrt(3.0) / 2.0 * h * h) + 50.0;
  EXPECT_NEAR(mesh.vertexCount(), expected, 0.15 * expected);
  double sum = 0.0;
  int edges = 0;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k, ++edges)
      sum += (mesh.points[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])] -
              mesh.points[static_cast<std::size_t>(t[static_cast<std::size_t>((k + 1) % 3)])]).norm();
  EXPECT_NEAR(sum / edges, h, 0.15 * h);
}

TEST(MeshPattern, UnequalSeamSidesGetTheLongerSidesCount) {
  // A 200 mm side sewn to a 100 mm side at 10 mm: 20 edges on both, the short side spaced 5 mm.
  const PatternDocument doc = documentWith(
      {polygonPanel("long", {{0, 0}, {100, 0}, {100, 200}, {0, 200}}), polygonPanel("short", {{0, 0}, {100, 0}, {100, 100}, {0, 100}})},
      {test::seam("s", SeamKind::Sewing, {"long", 1.0, 2.0, SeamDirection::Forward}, {"short", 3.0, 4.0, SeamDirection::Reverse})});
  Diagnostics diag;
  const GarmentMesh mesh = meshPattern(doc, {}, &diag);
  ASSERT_FALSE(diag.hasErrors());
  const SeamMatch& m = mesh.seams[0];
  ASSERT_EQ(m.sideA.size(), 21u);
  ASSERT_EQ(m.sideB.size(), 21u);
  EXPECT_DOUBLE_EQ(m.lengthA_mm, 200.0);
  EXPECT_DOUBLE_EQ(m.lengthB_mm, 100.0);
  for (std::size_t i = 0; i < 21; ++i) {
    EXPECT_NEAR(mesh.points[static_cast<std::size_t>(m.sideA[i])].y(), 10.0 * i, 1e-9);
    EXPECT_NEAR(mesh.points[static_cast<std::size_t>(m.sideB[i])].y(), 5.0 * i, 1e-9);  // reversed: 0 → 100
  }
}

TEST(MeshPattern, SmoothJointsInsideASeamDoNotPullItsSamplesOutOfStep) {
  // The 200 mm side x = 100 is two straight segments meeting at y = 47 (a joint, not a corner). Its samples
  // stay at equal arc length, 10 mm apart like its partner's; snapping one onto the joint would leave that
  // pair 3 mm out of step, a pair that could never close.
  const PatternDocument doc = documentWith(
      {polygonPanel("split", {{0, 0}, {100, 0}, {100, 47}, {100, 200}, {0, 200}}),
       polygonPanel("plain", {{0, 0}, {100, 0}, {100, 200}, {0, 200}})},
      {test::seam("s", SeamKind::Sewing, {"split", 1.0, 3.0, SeamDirection::Forward}, {"plain", 3.0, 4.0, SeamDirection::Reverse})});
  Diagnostics diag;
  const GarmentMesh mesh = meshPattern(doc, {}, &diag);
  ASSERT_FALSE(diag.hasErrors());
  const SeamMatch& m = mesh.seams[0];
  ASSERT_EQ(m.sideA.size(), 21u);
  ASSERT_EQ(m.sideB.size(), 21u);
  for (std::size_t i = 0; i < 21; ++i) {
    EXPECT_NEAR(mesh.points[static_cast<std::size_t>(m.sideA[i])].y(), 10.0 * i, 1e-9);
    EXPECT_NEAR(mesh.points[static_cast<std::size_t>(m.sideB[i])].y(), 10.0 * i, 1e-9);
  }
}

TEST(MeshPattern, SeamRangeMayWrapPastTheLoopStart) {
  // Side from 3.5 to 0.5 crosses the loop start (the corner at 0), which snaps onto one of its samples.
  const PatternDocument doc = documentWith(
      {polygonPanel("a", {{0, 0}, {100, 0}, {100, 100}, {0, 100}}), polygonPanel("b", {{0, 0}, {100, 0}, {100, 100}, {0, 100}})},
      {test::seam("wrap", SeamKind::Sewing, {"a", 3.5, 0.5, SeamDirection::Forward}, {"b", 1.0, 2.0, SeamDirection::Reverse})});
  Diagnostics diag;
  const GarmentMesh mesh = meshPattern(doc, {}, &diag);
  ASSERT_FALSE(diag.hasErrors());
  const SeamMatch& m = mesh.seams[0];
  ASSERT_EQ(m.sideA.size(), 11u);
  EXPECT_EQ(m.sideB.size(), 11u);
  EXPECT_LT((mesh.points[static_cast<std::size_t>(m.sideA[5])] - Vec2(0, 0)).norm(), 1e-9);
  EXPECT_LT((mesh.points[static_cast<std::size_t>(m.sideA.front())] - Vec2(0, 50)).norm(), 1e-9);
  EXPECT_LT((mesh.points[static_cast<std::size_t>(m.sideA.back())] - Vec2(50, 0)).norm(), 1e-9);
}

TEST(MeshPattern, DartSidesShareTheirTip) {
  const PatternDocument doc = test::loadExample("bodice_dart.json");
  Diagnostics diag;
  const GarmentMesh mesh = meshPattern(doc, {}, &diag);
  ASSERT_FALSE(diag.hasErrors()) << diag.items().front().location << ": " << diag.items().front().message;
  ASSERT_EQ(mesh.seams.size(), 3u);
  const SeamMatch& dart = mesh.seams[0];
  ASSERT_EQ(dart.kind, SeamKind::Dart);
  ASSERT_EQ(dart.sideA.size(), dart.sideB.size());
  EXPECT_EQ(dart.sideA.back(), dart.sideB.back());
  EXPECT_LT((mesh.points[static_cast<std::size_t>(dart.sideA.back())] - Vec2(100, 140)).norm(), 1e-9);
  EXPECT_LT((mesh.points[static_cast<std::size_t>(dart.sideA.front())] - Vec2(80, 0)).norm(), 1e-9);
  EXPECT_LT((mesh.points[static_cast<std::size_t>(dart.sideB.front())] - Vec2(120, 0)).norm(), 1e-9);
  // Only the tip is shared.
  const std::set<int> a(dart.sideA.begin(), dart.sideA.end());
  int shared = 0;
  for (int v : dart.sideB) shared += static_cast<int>(a.count(v));
  EXPECT_EQ(shared, 1);
}

TEST(MeshPattern, ThreePanelsMeetingAtACornerFormOneJunction) {
  // Three squares around their common corner (0,0): left side of each sewn to the bottom of the next.
  const std::vector<Vec2> square{{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  const auto around = [](const std::string& p, const std::string& q) {
    return test::seam(p + "-" + q, SeamKind::Sewing, {p, 3.0, 4.0, SeamDirection::Forward}, {q, 0.0, 1.0, SeamDirection::Reverse});
  };
  const PatternDocument doc = documentWith({polygonPanel("A", square), polygonPanel("B", square), polygonPanel("C", square)},
                                           {around("A", "B"), around("B", "C"), around("C", "A")});
  Diagnostics diag;
  const GarmentMesh mesh = meshPattern(doc, {}, &diag);
  ASSERT_FALSE(diag.hasErrors());
  ASSERT_EQ(mesh.junctions.size(), 1u);
  ASSERT_EQ(mesh.junctions[0].size(), 3u);
  std::set<int> panels;
  for (int v : mesh.junctions[0]) {
    panels.insert(mesh.panelOf[static_cast<std::size_t>(v)]);
    EXPECT_LT(mesh.points[static_cast<std::size_t>(v)].norm(), 1e-9);
  }
  EXPECT_EQ(panels.size(), 3u);
}

TEST(MeshPattern, InternalLinesAreMeshEdgesEndingOnBoundaryVertices) {
  Panel panel = polygonPanel("r", {{0, 0}, {300, 0}, {300, 200}, {0, 200}});
  panel.internalLines.push_back({"fold", InternalLineKind::Fold, Bezier{{{153, 0}, {153, 200}}}});
  panel.internalLines.push_back({"pocket", InternalLineKind::Placement, Bezier{{{40, 50}, {90, 120}}}});
  Diagnostics diag;
  const GarmentMesh mesh = meshPattern(documentWith({panel}), {}, &diag);
  ASSERT_FALSE(diag.hasErrors());
  const PanelMeshInfo& info = mesh.panels[0];
  ASSERT_EQ(info.internalLines.size(), 2u);
  for (const std::vector<int>& line : info.internalLines) {
    ASSERT_GE(line.size(), 2u);
    for (std::size_t i = 0; i + 1 < line.size(); ++i) EXPECT_TRUE(hasEdge(mesh, line[i], line[i + 1]));
  }
  const std::vector<int>& fold = info.internalLines[0];
  EXPECT_EQ(fold.size(), 21u);
  std::set<int> boundary;
  for (const BoundaryVertex& b : info.boundary) boundary.insert(b.vertex);
  EXPECT_TRUE(boundary.count(fold.front()));
  EXPECT_TRUE(boundary.count(fold.back()));
  EXPECT_LT((mesh.points[static_cast<std::size_t>(fold.front())] - Vec2(153, 0)).norm(), 1e-9);
  EXPECT_LT((mesh.points[static_cast<std::size_t>(info.internalLines[1].back())] - Vec2(90, 120)).norm(), 1e-9);
}

TEST(MeshPattern, SelfIntersectingOutlineIsRefusedWithItsLocation) {
  const PatternDocument doc = documentWith({polygonPanel("bow tie", {{0, 0}, {200, 200}, {200, 0}, {0, 200}})});
  Diagnostics diag;
  const GarmentMesh mesh = meshPattern(doc, {}, &diag);
  EXPECT_TRUE(diag.hasErrors());
  EXPECT_EQ(mesh.vertexCount(), 0);
  bool located = false;
  for (const Diagnostic& d : diag.items())
    if (d.severity == Severity::Error && d.location.rfind("/panels/0", 0) == 0) located = true;
  EXPECT_TRUE(located);
}

TEST(MeshPattern, InternalLineLeavingThePanelIsRefused) {
  Panel panel = polygonPanel("r", {{0, 0}, {100, 0}, {100, 100}, {0, 100}});
  panel.internalLines.push_back({"stray", InternalLineKind::Fold, Bezier{{{50, 50}, {150, 50}}}});
  Diagnostics diag;
  const GarmentMesh mesh = meshPattern(documentWith({panel}), {}, &diag);
  EXPECT_TRUE(diag.hasErrors());
  EXPECT_EQ(mesh.vertexCount(), 0);
}

TEST(MeshPattern, NonPositiveEdgeLengthIsAnError) {
  const PatternDocument doc = documentWith({polygonPanel("r", {{0, 0}, {100, 0}, {100, 100}, {0, 100}})});
  for (double h : {0.0, -5.0, std::nan("")}) {
    Diagnostics diag;
    MeshOptions options;
    options.edgeLength_mm = h;
    EXPECT_EQ(meshPattern(doc, options, &diag).vertexCount(), 0);
    EXPECT_TRUE(diag.hasErrors());
  }
}

TEST(MeshPattern, AttachingSeamsKeepTheirPairsButMergeNothing) {
  // A pocket attached by its bottom edge onto a panel, plus a sewing seam ending at the same pocket corner:
  // the attaching pairs are reported, but the corner forms no junction with the panel.
  const std::vector<Vec2> square{{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  const PatternDocument doc = documentWith(
      {polygonPanel("panel", {{0, 0}, {300, 0}, {300, 300}, {0, 300}}), polygonPanel("pocket", square), polygonPanel("flap", square)},
      {test::seam("pocket bottom", SeamKind::Attaching, {"pocket", 0.0, 1.0, SeamDirection::Forward}, {"panel", 0.0, 1.0 / 3.0, SeamDirection::Forward}),
       test::seam("flap", SeamKind::Sewing, {"pocket", 3.0, 4.0, SeamDirection::Forward}, {"flap", 1.0, 2.0, SeamDirection::Reverse})});
  Diagnostics diag;
  const GarmentMesh mesh = meshPattern(doc, {}, &diag);
  ASSERT_FALSE(diag.hasErrors());
  ASSERT_EQ(mesh.seams.size(), 2u);
  EXPECT_EQ(mesh.seams[0].kind, SeamKind::Attaching);
  EXPECT_EQ(mesh.seams[0].sideA.size(), mesh.seams[0].sideB.size());
  EXPECT_EQ(edgePairs(mesh.seams[0]).size(), mesh.seams[0].sideA.size() - 1);
  EXPECT_TRUE(mesh.junctions.empty());
}

TEST(MeshPattern, DocumentJunctionGroupsItsPoints) {
  const std::vector<Vec2> square{{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  PatternDocument doc = documentWith({polygonPanel("A", square), polygonPanel("B", square), polygonPanel("C", square)});
  doc.junctions.push_back({"armpit", {{"A", 1.0}, {"B", 2.0}, {"C", 2.5}}});
  Diagnostics diag;
  const GarmentMesh mesh = meshPattern(doc, {}, &diag);
  ASSERT_FALSE(diag.hasErrors());
  ASSERT_EQ(mesh.junctions.size(), 1u);
  ASSERT_EQ(mesh.junctions[0].size(), 3u);
  const Vec2 expected[] = {{100, 0}, {100, 100}, {50, 100}};
  for (int k = 0; k < 3; ++k)
    EXPECT_LT((mesh.points[static_cast<std::size_t>(mesh.junctions[0][static_cast<std::size_t>(k)])] - expected[k]).norm(), 1e-9);
}

TEST(MeshPattern, ReportGivesLengthsMismatchAndPairs) {
  const PatternDocument doc = documentWith(
      {polygonPanel("long", {{0, 0}, {100, 0}, {100, 300}, {0, 300}}), polygonPanel("short", {{0, 0}, {100, 0}, {100, 200}, {0, 200}})},
      {test::seam("s", SeamKind::Sewing, {"long", 1.0, 2.0, SeamDirection::Forward}, {"short", 3.0, 4.0, SeamDirection::Reverse})});
  const MeshReport r = reportMesh(meshPattern(doc));
  ASSERT_EQ(r.seams.size(), 1u);
  EXPECT_NEAR(r.seams[0].mismatch_pct, 100.0 / 3.0, 1e-9);
  EXPECT_EQ(r.seams[0].verticesA, 31);
  EXPECT_EQ(r.seams[0].verticesB, 31);
  EXPECT_EQ(r.seamPairs, 31);
  ASSERT_EQ(r.panels.size(), 2u);
  EXPECT_GE(r.panels[0].quality.mean, 0.9);
  EXPECT_EQ(r.vertices, r.panels[0].vertices + r.panels[1].vertices);
}

}  // namespace
}  // namespace seamster
