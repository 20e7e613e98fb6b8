#include "seamster/io/garment_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <exception>

namespace seamster {
namespace {

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// Appends every mesh instance under `node` as a panel. Node transforms are applied here rather than by
/// aiProcess_PreTransformVertices, which would merge the panels (they share one material).
void gatherPanels(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, ImportedGarment& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& part = *scene.mMeshes[node.mMeshes[k]];
    const int panel = static_cast<int>(out.panelNames.size());
    out.panelNames.push_back(part.mName.length > 0 ? std::string(part.mName.C_Str())
                                                   : "panel " + std::to_string(panel));
    const int base = out.mesh.vertexCount();
    for (unsigned v = 0; v < part.mNumVertices; ++v) {
      const aiVector3D p = transform * part.mVertices[v];
      out.mesh.vertices.emplace_back(p.x, p.y, p.z);
      out.panelOf.push_back(panel);
    }
    for (unsigned f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not cloth
      out.mesh.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                    base + static_cast<int>(face.mIndices[1]),
                                    base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) gatherPanels(scene, *node.mChildren[c], transform, out);
}

}  // namespace

GarmentImport importGarmentMesh(const std::filesystem::path& path) {
  GarmentImport result;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    result.diagnostics.error("", "no such file");
    return result;
  }
  const std::string ext = lowerExtension(path);
  if (ext != ".obj" && ext != ".glb" && ext != ".gltf") {
    result.diagnostics.error("", "unsupported garment format '" + ext + "': use OBJ or glTF/GLB");
    return result;
  }
  if (std::filesystem::file_size(path, ec) == 0) {
    result.diagnostics.error("", "the file is empty");
    return result;
  }
  try {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(
        path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode) {
      result.diagnostics.error("", std::string("cannot read the file: ") + importer.GetErrorString());
      return result;
    }
    ImportedGarment garment;
    gatherPanels(*scene, *scene->mRootNode, aiMatrix4x4(), garment);
    if (garment.mesh.triangles.empty()) {
      result.diagnostics.error("", "the file has no triangles");
      return result;
    }
    result.garment = std::move(garment);
  } catch (const std::exception& e) {
    // assimp throws on some malformed files (e.g. DeadlyImportError escaping a reader).
    result.diagnostics.error("", std::string("cannot read the file: ") + e.what());
  }
  return result;
}

}  // namespace seamster
