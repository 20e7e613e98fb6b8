// One property over a corpus (libigl's habit): every GarmentCode pattern in the shared data (made outside
// this project: shirt, hoody, flare skirt, t-shirt) meshes at 10 mm with Q ≥ 0.9, no angle under 20°, the
// panels' areas, and equal vertex counts on both sides of every stitch.
#include <gtest/gtest.h>

#include <filesystem>

#include "seamster/geometry/polygon.h"
#include "seamster/io/garmentcode.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/mesh/mesh_quality.h"
#include "seamster/pattern/panel_geometry.h"

namespace seamster {
namespace {

TEST(MeshGarmentCode, EveryPatternMeshesWellAtTenMillimetres) {
  const std::filesystem::path dir = std::filesystem::path(SEAMSTER_SHARED_DATA) / "patterns" / "garmentcode";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "shared GarmentCode patterns not found at " << dir;
  int meshed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    const std::string file = entry.path().filename().string();
    const PatternLoad load = importGarmentCodeFile(entry.path());
    ASSERT_TRUE(load.document) << file;
    const PatternDocument& doc = *load.document;
    Diagnostics diag;
    const GarmentMesh mesh = meshPattern(doc, {}, &diag);
    ASSERT_FALSE(diag.hasErrors()) << file << ": " << diag.items().front().location << " " << diag.items().front().message;
    ASSERT_EQ(mesh.panels.size(), doc.panels.size());
    for (std::size_t p = 0; p < doc.panels.size(); ++p) {
      const PanelMeshInfo& info = mesh.panels[p];
      const std::vector<Triangle> tris(mesh.triangles.begin() + info.firstTriangle,
                                       mesh.triangles.begin() + info.firstTriangle + info.triangleCount);
      const MeshQuality q = meshQuality(mesh.points, tris);
      EXPECT_GE(q.mean, 0.9) << file << " " << info.name;
      EXPECT_GE(q.minAngle_deg, 20.0) << file << " " << info.name;
      double area = 0.0;
      for (const Triangle& t : tris) {
        const double twice = orient2d(mesh.points[static_cast<std::size_t>(t[0])], mesh.points[static_cast<std::size_t>(t[1])],
                                      mesh.points[static_cast<std::size_t>(t[2])]);
        EXPECT_GT(twice, 0.0);
        area += 0.5 * twice;
      }
      EXPECT_NEAR(area, panelArea(doc.panels[p]), 0.01 * panelArea(doc.panels[p])) << file << " " << info.name;
    }
    ASSERT_EQ(mesh.seams.size(), doc.seams.size());
    for (const SeamMatch& m : mesh.seams) EXPECT_EQ(m.sideA.size(), m.sideB.size()) << file << " " << m.name;
    ++meshed;
  }
  EXPECT_GE(meshed, 1);
}

}  // namespace
}  // namespace seamster
