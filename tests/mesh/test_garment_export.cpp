// Garment export round trips: written OBJ and GLB files read back with one mesh per panel, the panel's
// vertex and triangle counts, positions and UVs in metres.
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <unistd.h>

#include <filesystem>

#include "mesh_fixtures.h"
#include "seamster/io/garment_export.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/mesh/mesh_report.h"

namespace seamster {
namespace {

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("seamster_export_" + std::to_string(::getpid()) + "_" + name);
}

class ExportFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(ExportFormat, RoundTripsPanelsCountsAndUVs) {
  const PatternDocument doc = test::loadExample("bodice_dart.json");
  const GarmentMesh mesh = meshPattern(doc);
  const std::vector<Vec3> placed = placedVertices(mesh, doc);
  const std::filesystem::path file = scratch("bodice" + GetParam());
  ASSERT_EQ(exportGarmentMesh(mesh, file, &placed), "");
  Assimp::Importer importer;
  // JoinIdenticalVertices: OBJ stores positions and UVs separately and comes back one vertex per corner.
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_JoinIdenticalVertices);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumMeshes, mesh.panels.size());
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    const PanelMeshInfo* info = nullptr;
    for (const PanelMeshInfo& p : mesh.panels)
      if (p.name == m->mName.C_Str()) info = &p;
    ASSERT_NE(info, nullptr) << m->mName.C_Str();
    EXPECT_EQ(m->mNumFaces, static_cast<unsigned>(info->triangleCount));
    EXPECT_EQ(m->mNumVertices, static_cast<unsigned>(info->vertexCount));
    ASSERT_TRUE(m->HasTextureCoords(0));
    // Each written vertex is some panel vertex: its position and its UV (the 2D point) in metres.
    for (unsigned v = 0; v < m->mNumVertices; v += 97) {
      const Vec2 uv(m->mTextureCoords[0][v].x * 1000.0, m->mTextureCoords[0][v].y * 1000.0);
      const Vec3 p(m->mVertices[v].x * 1000.0, m->mVertices[v].y * 1000.0, m->mVertices[v].z * 1000.0);
      bool found = false;
      for (int k = info->firstVertex; k < info->firstVertex + info->vertexCount && !found; ++k)
        found = (mesh.points[static_cast<std::size_t>(k)] - uv).norm() < 1e-3 &&
                (placed[static_cast<std::size_t>(k)] - p).norm() < 1e-3;
      EXPECT_TRUE(found) << "vertex " << v << " of " << info->name;
    }
  }
  std::filesystem::remove(file);
}

INSTANTIATE_TEST_SUITE_P(Formats, ExportFormat, ::testing::Values(std::string(".obj"), std::string(".glb")));

TEST(GarmentExport, UnknownExtensionOrWrongPositionCountIsAnError) {
  const GarmentMesh mesh = meshPattern(test::loadExample("rectangle_pair.json"));
  EXPECT_NE(exportGarmentMesh(mesh, scratch("x.stl-nope")), "");
  const std::vector<Vec3> few(3, Vec3::Zero());
  EXPECT_NE(exportGarmentMesh(mesh, scratch("x.obj"), &few), "");
  EXPECT_NE(exportGarmentMesh(mesh, "/nonexistent-dir/x.glb"), "");
}

}  // namespace
}  // namespace seamster
