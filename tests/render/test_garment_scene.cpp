// A garment becomes what the renderer draws: a meshed pattern at its placements in metres with both sides
// of every seam as polylines, or an exported garment read back with its panels, seams found where
// panels meet.
#include <gtest/gtest.h>

#include <fstream>

#include "render_fixtures.h"
#include "seamster/io/garment_export.h"
#include "seamster/io/garment_import.h"
#include "seamster/io/pattern_json.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/mesh/mesh_report.h"
#include "seamster/render/garment_scene.h"

namespace seamster {
namespace {

struct PlacedSkirt {
  GarmentMesh mesh;
  std::vector<Vec3> positions_mm;
};

const PlacedSkirt& skirt() {
  static const PlacedSkirt placed = [] {
    const PatternLoad load = loadPattern(std::filesystem::path(SEAMSTER_PATTERNS) / "skirt_two_panel.json");
    PlacedSkirt s;
    if (!load.document) return s;
    s.mesh = meshPattern(*load.document);
    s.positions_mm = placedVertices(s.mesh, *load.document);
    return s;
  }();
  return placed;
}

std::vector<Vec3> metres(const std::vector<Vec3>& mm) {
  std::vector<Vec3> m = mm;
  for (Vec3& p : m) p /= 1000.0;
  return m;
}

TEST(GarmentScene, MeshedPatternSeamsBecomeOnePolylinePerSide) {
  const PlacedSkirt& s = skirt();
  ASSERT_GT(s.mesh.vertexCount(), 0);
  RenderScene scene;
  setGarment(scene, s.mesh, metres(s.positions_mm));
  EXPECT_EQ(scene.garment.vertexCount(), s.mesh.vertexCount());
  EXPECT_EQ(scene.garment.triangles, s.mesh.triangles);
  EXPECT_EQ(scene.garmentPanel, s.mesh.panelOf);
  ASSERT_EQ(scene.seamLines.size(), 2 * s.mesh.seams.size());
  for (std::size_t k = 0; k < s.mesh.seams.size(); ++k) {
    EXPECT_EQ(scene.seamLines[2 * k].size(), s.mesh.seams[k].sideA.size());
    EXPECT_EQ(scene.seamLines[2 * k + 1].size(), s.mesh.seams[k].sideB.size());
    // The polyline through the side's vertices is as long as the side (straight side seams here).
    double length = 0.0;
    for (std::size_t i = 1; i < scene.seamLines[2 * k].size(); ++i)
      length += (scene.seamLines[2 * k][i] - scene.seamLines[2 * k][i - 1]).norm();
    EXPECT_NEAR(length * 1000.0, s.mesh.seams[k].lengthA_mm, 1e-6 * s.mesh.seams[k].lengthA_mm);
  }
}

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "seamster_test_render";
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(GarmentImport, ExportedSkirtReadsBackWithItsPanelsInMetres) {
  const PlacedSkirt& s = skirt();
  ASSERT_GT(s.mesh.vertexCount(), 0);
  for (const char* name : {"skirt.glb", "skirt.obj"}) {
    SCOPED_TRACE(name);
    const std::filesystem::path file = scratch(name);
    ASSERT_EQ(exportGarmentMesh(s.mesh, file, &s.positions_mm), "");
    const GarmentImport load = importGarmentMesh(file);
    ASSERT_TRUE(load.garment) << (load.diagnostics.empty() ? "" : load.diagnostics.items().front().message);
    const ImportedGarment& g = *load.garment;
    ASSERT_EQ(g.panelNames.size(), s.mesh.panels.size());
    EXPECT_EQ(g.mesh.triangleCount(), s.mesh.triangleCount());
    EXPECT_EQ(g.mesh.vertexCount(), s.mesh.vertexCount());
    // Panel by panel, the same vertex count and the same bounding box (float precision, metres).
    for (std::size_t p = 0; p < g.panelNames.size(); ++p) {
      Vec3 lo = Vec3::Constant(1e9), hi = -lo, loRef = lo, hiRef = hi;
      int count = 0;
      for (int v = 0; v < g.mesh.vertexCount(); ++v)
        if (g.panelOf[static_cast<std::size_t>(v)] == static_cast<int>(p)) {
          lo = lo.cwiseMin(g.mesh.vertices[static_cast<std::size_t>(v)]);
          hi = hi.cwiseMax(g.mesh.vertices[static_cast<std::size_t>(v)]);
          ++count;
        }
      const PanelMeshInfo& info = *std::find_if(s.mesh.panels.begin(), s.mesh.panels.end(),
                                                [&](const PanelMeshInfo& i) { return i.name == g.panelNames[p]; });
      for (int v = info.firstVertex; v < info.firstVertex + info.vertexCount; ++v) {
        loRef = loRef.cwiseMin(s.positions_mm[static_cast<std::size_t>(v)] / 1000.0);
        hiRef = hiRef.cwiseMax(s.positions_mm[static_cast<std::size_t>(v)] / 1000.0);
      }
      EXPECT_EQ(count, info.vertexCount) << g.panelNames[p];
      EXPECT_LT((lo - loRef).norm(), 1e-6);
      EXPECT_LT((hi - hiRef).norm(), 1e-6);
    }
    // Laid out flat, the panels do not touch: no seam is found.
    EXPECT_TRUE(sewnEdges(g.mesh, g.panelOf).empty());
  }
}

TEST(GarmentImport, BadFilesAreReportedNotRead) {
  EXPECT_EQ(importGarmentMesh(scratch("missing.glb")).diagnostics.items().at(0).message, "no such file");
  const std::filesystem::path text = scratch("garment.txt");
  std::ofstream(text) << "v 0 0 0\n";
  EXPECT_NE(importGarmentMesh(text).diagnostics.items().at(0).message.find("unsupported garment format"),
            std::string::npos);
  const std::filesystem::path empty = scratch("empty.obj");
  std::ofstream{empty};
  EXPECT_EQ(importGarmentMesh(empty).diagnostics.items().at(0).message, "the file is empty");
  const std::filesystem::path garbage = scratch("garbage.glb");
  std::ofstream(garbage) << "glTF but not really";
  const GarmentImport bad = importGarmentMesh(garbage);
  EXPECT_FALSE(bad.garment);
  EXPECT_TRUE(bad.diagnostics.hasErrors());
  const std::filesystem::path points = scratch("points.obj");
  std::ofstream(points) << "v 0 0 0\nv 1 0 0\nl 1 2\n";
  const GarmentImport noTriangles = importGarmentMesh(points);
  EXPECT_FALSE(noTriangles.garment);
  EXPECT_TRUE(noTriangles.diagnostics.hasErrors());
}

TEST(GarmentScene, SewnEdgesAreWherePanelBoundariesMeet) {
  // Two quads side by side, each with its own vertices, meeting along x = 0: one sewn edge there.
  TriMesh mesh;
  test::addQuad(mesh, -0.2, 0.0, 0.0, 0.3, 0.0);
  test::addQuad(mesh, 0.0005, 0.2, 0.0, 0.3, 0.0);  // half a millimetre of sewing gap
  const std::vector<int> twoPanels = {0, 0, 0, 0, 1, 1, 1, 1};
  const std::vector<std::vector<Vec3>> seams = sewnEdges(mesh, twoPanels);
  ASSERT_EQ(seams.size(), 1u);
  EXPECT_NEAR(seams[0][0].x(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(seams[0][1].y() - seams[0][0].y()), 0.3, 1e-12);
  // The same quads as one panel, or further apart than the tolerance, are not sewn.
  EXPECT_TRUE(sewnEdges(mesh, std::vector<int>(8, 0)).empty());
  EXPECT_TRUE(sewnEdges(mesh, twoPanels, 0.0004).empty());
}

}  // namespace
}  // namespace seamster
