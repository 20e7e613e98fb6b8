// Reading a garment mesh back from the OBJ or glTF/GLB files io/garment_export.h writes: one mesh per
// panel, named after the panel, positions in metres. The panel of every vertex is the mesh it came from.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "seamster/core/diagnostics.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

struct ImportedGarment {
  TriMesh mesh;                         ///< metres, every panel's triangles in one vertex numbering
  std::vector<int> panelOf;             ///< #V panel index of each vertex
  std::vector<std::string> panelNames;  ///< per panel, its mesh's name in the file ("panel N" when unnamed)
};

struct GarmentImport {
  std::optional<ImportedGarment> garment;  ///< set only when there is no error
  Diagnostics diagnostics;
};

/// Reads every mesh of the file (node transforms applied, polygons triangulated, vertices shared within a
/// panel). Errors for a missing, empty, unreadable or unsupported file (use .obj, .glb or .gltf) and for
/// a file without triangles. Never throws.
GarmentImport importGarmentMesh(const std::filesystem::path& path);

}  // namespace seamster
