#include "seamster/io/body_import.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <exception>
#include <string>
#include <unordered_map>

namespace seamster {
namespace {

// The formats a body may come in (issue #4); assimp reads many more, but these are the ones tested.
constexpr std::array<const char*, 6> kBodyExtensions{".obj", ".fbx", ".gltf", ".glb", ".ply", ".stl"};

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// Bitwise key of a position: vertices are welded only when exactly equal, as in the file.
struct PositionKey {
  float x, y, z;
  bool operator==(const PositionKey& o) const { return std::memcmp(this, &o, sizeof o) == 0; }
};
struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint32_t bits[3];
    std::memcpy(bits, &k, sizeof bits);
    return (std::size_t{bits[0]} * 73856093u) ^ (std::size_t{bits[1]} * 19349663u) ^ (std::size_t{bits[2]} * 83492791u);
  }
};

}  // namespace

std::optional<TriMesh> readMeshFile(const std::filesystem::path& path, Diagnostics& diag) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    diag.error("", "no such file");
    return std::nullopt;
  }
  const std::string ext = lowerExtension(path);
  if (std::find(kBodyExtensions.begin(), kBodyExtensions.end(), ext) == kBodyExtensions.end()) {
    diag.error("", "unsupported body format '" + ext + "': use OBJ, FBX, glTF/GLB, PLY or STL");
    return std::nullopt;
  }
  if (std::filesystem::file_size(path, ec) == 0) {
    diag.error("", "the file is empty");
    return std::nullopt;
  }
  Assimp::Importer importer;
  // Drop everything but positions before welding, so vertices split by normals or UVs rejoin.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                          aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                                          aiComponent_TEXTURES | aiComponent_LIGHTS |
                                                          aiComponent_CAMERAS | aiComponent_MATERIALS);
  const aiScene* scene = importer.ReadFile(
      path.string(), aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene) {
    diag.error("", std::string("cannot read the file: ") + importer.GetErrorString());
    return std::nullopt;
  }
  TriMesh mesh;
  std::unordered_map<PositionKey, int, PositionHash> weld;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    std::vector<int> index(part->mNumVertices);
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      const auto [it, inserted] = weld.try_emplace(PositionKey{p.x, p.y, p.z}, mesh.vertexCount());
      if (inserted) mesh.vertices.emplace_back(p.x, p.y, p.z);
      index[v] = it->second;
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not surface
      mesh.triangles.push_back({index[face.mIndices[0]], index[face.mIndices[1]], index[face.mIndices[2]]});
    }
  }
  return mesh;
}

BodyLoad loadBody(const std::filesystem::path& path, const BodyPreparationOptions& options) {
  BodyLoad load;
  try {
    std::optional<TriMesh> mesh = readMeshFile(path, load.diagnostics);
    if (mesh) load.body = prepareBody(std::move(*mesh), options, load.diagnostics);
  } catch (const std::exception& e) {
    // assimp throws on some malformed files (e.g. DeadlyImportError escaping a reader).
    load.diagnostics.error("", std::string("cannot read the file: ") + e.what());
    load.body.reset();
  }
  return load;
}

}  // namespace seamster
