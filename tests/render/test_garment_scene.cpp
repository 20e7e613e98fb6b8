// A meshed pattern becomes a garment in metres at its panels' placements, coloured by panel, with both
// sides of every seam as polylines.
#include <gtest/gtest.h>

#include "seamster/io/pattern_json.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/render/garment_scene.h"

namespace seamster {
namespace {

TEST(GarmentScene, SkirtPanelsSitAtTheirPlacementsInMetres) {
  const PatternLoad load = loadPattern(std::filesystem::path(SEAMSTER_PATTERNS) / "skirt_two_panel.json");
  ASSERT_TRUE(load.document);
  const PatternDocument& doc = *load.document;
  const GarmentMesh garment = meshPattern(doc);
  ASSERT_GT(garment.vertexCount(), 0);
  const std::vector<Vec3> positions = placedPanelPositions(garment, doc);
  ASSERT_EQ(positions.size(), garment.points.size());
  for (int v = 0; v < garment.vertexCount(); ++v) {
    const Panel& panel = *doc.findPanel(garment.panels[static_cast<std::size_t>(garment.panelOf[v])].name);
    const Vec3 mm = placePoint(panel.placement, garment.points[static_cast<std::size_t>(v)]);
    EXPECT_LT((positions[static_cast<std::size_t>(v)] - mm / 1000.0).norm(), 1e-12);
  }

  RenderScene scene;
  setGarment(scene, garment, positions);
  EXPECT_EQ(scene.garment.vertexCount(), garment.vertexCount());
  EXPECT_EQ(scene.garment.triangles, garment.triangles);
  EXPECT_EQ(scene.garmentPanel, garment.panelOf);
  ASSERT_EQ(scene.seamLines.size(), 2 * garment.seams.size());
  for (std::size_t s = 0; s < garment.seams.size(); ++s) {
    EXPECT_EQ(scene.seamLines[2 * s].size(), garment.seams[s].sideA.size());
    EXPECT_EQ(scene.seamLines[2 * s + 1].size(), garment.seams[s].sideB.size());
    // A seam polyline is as long as its side (the mesh samples the side's curve).
    double length = 0.0;
    for (std::size_t i = 1; i < scene.seamLines[2 * s].size(); ++i)
      length += (scene.seamLines[2 * s][i] - scene.seamLines[2 * s][i - 1]).norm();
    EXPECT_NEAR(length * 1000.0, garment.seams[s].lengthA_mm, 0.01 * garment.seams[s].lengthA_mm);
  }
}

}  // namespace
}  // namespace seamster
