#include "seamster/io/garment_export.h"

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <memory>

namespace seamster {
namespace {

constexpr double kMetresPerMillimetre = 1e-3;

struct MeshPart {
  std::string name;
  std::vector<Vec3> positions_mm;
  std::vector<Vec2> uv_mm;  ///< empty: no texture coordinates
  std::vector<Triangle> triangles;
};

std::string formatFor(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj") return "objnomtl";
  if (ext == ".glb") return "glb2";
  if (ext == ".gltf") return "gltf2";
  return {};
}

aiVector3D metres(const Vec3& p) {
  return {static_cast<ai_real>(p.x() * kMetresPerMillimetre), static_cast<ai_real>(p.y() * kMetresPerMillimetre),
          static_cast<ai_real>(p.z() * kMetresPerMillimetre)};
}

// aiScene owns everything below it and frees it with delete[] / delete, so all of it is allocated with new.
std::unique_ptr<aiScene> buildScene(const std::vector<MeshPart>& parts) {
  auto scene = std::make_unique<aiScene>();
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial*[1]{new aiMaterial()};
  scene->mNumMeshes = static_cast<unsigned>(parts.size());
  scene->mMeshes = new aiMesh*[parts.size()];
  scene->mRootNode = new aiNode("garment");
  scene->mRootNode->mNumChildren = static_cast<unsigned>(parts.size());
  scene->mRootNode->mChildren = new aiNode*[parts.size()];
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const MeshPart& part = parts[i];
    auto* m = new aiMesh();
    scene->mMeshes[i] = m;
    m->mName = part.name;
    m->mMaterialIndex = 0;
    m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    m->mNumVertices = static_cast<unsigned>(part.positions_mm.size());
    m->mVertices = new aiVector3D[part.positions_mm.size()];
    for (std::size_t v = 0; v < part.positions_mm.size(); ++v) m->mVertices[v] = metres(part.positions_mm[v]);
    if (!part.uv_mm.empty()) {
      m->mNumUVComponents[0] = 2;
      m->mTextureCoords[0] = new aiVector3D[part.uv_mm.size()];
      for (std::size_t v = 0; v < part.uv_mm.size(); ++v)
        m->mTextureCoords[0][v] = metres(Vec3(part.uv_mm[v].x(), part.uv_mm[v].y(), 0.0));
    }
    m->mNumFaces = static_cast<unsigned>(part.triangles.size());
    m->mFaces = new aiFace[part.triangles.size()];
    for (std::size_t t = 0; t < part.triangles.size(); ++t) {
      aiFace& f = m->mFaces[t];
      f.mNumIndices = 3;
      f.mIndices = new unsigned[3];
      for (std::size_t k = 0; k < 3; ++k) f.mIndices[k] = static_cast<unsigned>(part.triangles[t][k]);
    }
    auto* node = new aiNode(part.name);
    node->mParent = scene->mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{static_cast<unsigned>(i)};
    scene->mRootNode->mChildren[i] = node;
  }
  return scene;
}

std::string write(const std::vector<MeshPart>& parts, const std::filesystem::path& path) {
  const std::string format = formatFor(path);
  if (format.empty()) return "cannot write '" + path.string() + "': use a .obj, .glb or .gltf file name";
  if (parts.empty()) return "nothing to write: the mesh is empty";
  const std::unique_ptr<aiScene> scene = buildScene(parts);
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), format, path.string()) != aiReturn_SUCCESS)
    return "cannot write '" + path.string() + "': " + exporter.GetErrorString();
  return {};
}

}  // namespace

std::string exportGarmentMesh(const GarmentMesh& mesh, const std::filesystem::path& path,
                              const std::vector<Vec3>* positions_mm) {
  if (positions_mm && positions_mm->size() != mesh.points.size())
    return "cannot write '" + path.string() + "': " + std::to_string(positions_mm->size()) + " positions for " +
           std::to_string(mesh.points.size()) + " vertices";
  std::vector<MeshPart> parts;
  for (const PanelMeshInfo& info : mesh.panels) {
    MeshPart part;
    part.name = info.name;
    for (int v = info.firstVertex; v < info.firstVertex + info.vertexCount; ++v) {
      const Vec2& p = mesh.points[static_cast<std::size_t>(v)];
      part.positions_mm.push_back(positions_mm ? (*positions_mm)[static_cast<std::size_t>(v)] : Vec3(p.x(), p.y(), 0.0));
      part.uv_mm.push_back(p);
    }
    for (int t = info.firstTriangle; t < info.firstTriangle + info.triangleCount; ++t) {
      const Triangle& g = mesh.triangles[static_cast<std::size_t>(t)];
      part.triangles.push_back({g[0] - info.firstVertex, g[1] - info.firstVertex, g[2] - info.firstVertex});
    }
    parts.push_back(std::move(part));
  }
  return write(parts, path);
}

std::string exportTriMesh(const TriMesh& mesh, const std::filesystem::path& path) {
  return write({MeshPart{"mesh", mesh.vertices, {}, mesh.triangles}}, path);
}

}  // namespace seamster
