// Writing meshes for other programs (OBJ, binary glTF) through assimp. A garment is written as one mesh
// per panel, named after the panel, so every vertex carries its panel; texture coordinates are the 2D panel
// points, so a fabric texture maps onto the garment as it was drawn. Positions and UVs are in metres
// (glTF's unit): a UV step of 1 is 1 m of fabric.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "seamster/core/types.h"
#include "seamster/mesh/garment_mesh.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

/// Writes `mesh` to `path`; the format follows the extension (.obj, .glb, .gltf). `positions_mm`, when given,
/// are #V 3D positions (e.g. placedVertices() or a sewn garment's frame); otherwise the flat panels (z = 0).
/// Returns an empty string on success, otherwise what went wrong.
std::string exportGarmentMesh(const GarmentMesh& mesh, const std::filesystem::path& path,
                              const std::vector<Vec3>* positions_mm = nullptr);

/// Writes a plain mesh (positions in mm, written in metres), without texture coordinates.
std::string exportTriMesh(const TriMesh& mesh, const std::filesystem::path& path);

}  // namespace seamster
