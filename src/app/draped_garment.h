// The sewn result kept as the document's draped state (Sew → Keep Draped State) and its export to glTF
// binary or OBJ (File → Export Garment…) through io/garment_export.h, the writer `seamster-cli sew --out`
// uses: one mesh per panel, named after it, UVs from the flat panels. assimp writes straight to the file it
// is given, so a failure could leave half a file behind; the garment is written into a temporary folder
// first and then copied over the target atomically (io/atomic_file.h): the target is either the whole
// new file or untouched.
#pragma once

#include <QString>
#include <vector>

#include "seamster/mesh/garment_mesh.h"
#include "seamster/sim/sim_frame.h"

namespace seamster::app {

struct DrapedGarment {
  GarmentMesh mesh;                 ///< mm, the mesh the run was sewn from
  std::vector<Vec3> positions;      ///< #V sewn positions, m
  int frame = 0;
  sim::SimStatus status = sim::SimStatus::Running;
};

/// Writes the garment to `path` (.glb or .obj); an empty string on success, otherwise what went wrong.
QString exportDrapedGarment(const DrapedGarment& garment, const QString& path);

}  // namespace seamster::app
