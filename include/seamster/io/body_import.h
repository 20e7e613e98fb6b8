// Loading a body mesh from OBJ, FBX, glTF/GLB, PLY or STL into the body conventions of body/body.h
// (metres, Y up, facing +Z, feet at y = 0), with every problem reported in the user's words.
#pragma once

#include <filesystem>
#include <optional>

#include "seamster/body/body.h"
#include "seamster/core/diagnostics.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

struct BodyLoad {
  std::optional<PreparedBody> body;  ///< set only when there is no error
  Diagnostics diagnostics;
};

/// Reads the file's triangles (quads and polygons triangulated, every mesh and node transform merged)
/// with vertices welded by position alone, so normals and UV seams do not open the surface.
/// Sets an error and returns nullopt for a missing file, an unsupported format or an unreadable file.
std::optional<TriMesh> readMeshFile(const std::filesystem::path& path, Diagnostics& diag);

/// readMeshFile() then prepareBody(). Never throws.
BodyLoad loadBody(const std::filesystem::path& path, const BodyPreparationOptions& options = {});

}  // namespace seamster
