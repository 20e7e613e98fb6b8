// The numbers a pattern maker checks after meshing: per panel the element counts and quality, per seam both
// side lengths, their mismatch and the vertex counts on each side (equal by construction), and the totals.
#pragma once

#include <string>
#include <vector>

#include "seamster/mesh/garment_mesh.h"
#include "seamster/mesh/mesh_quality.h"
#include "seamster/pattern/document.h"

namespace seamster {

struct PanelReport {
  std::string name;
  int vertices = 0, triangles = 0;
  MeshQuality quality;
};

struct SeamReport {
  std::string name;
  SeamKind kind = SeamKind::Sewing;
  double lengthA_mm = 0.0, lengthB_mm = 0.0;
  double mismatch_pct = 0.0;  ///< 100·|la − lb| / max(la, lb)
  int verticesA = 0, verticesB = 0;
};

struct MeshReport {
  std::vector<PanelReport> panels;
  std::vector<SeamReport> seams;
  int vertices = 0, triangles = 0;
  int seamPairs = 0;  ///< vertex pairs the solver sews, over all seams
  int junctions = 0;
};

MeshReport reportMesh(const GarmentMesh& mesh);

/// Each vertex placed in 3D by its panel's placement (mm): the pre-positioned garment before sewing (§3.5).
std::vector<Vec3> placedVertices(const GarmentMesh& mesh, const PatternDocument& doc);

}  // namespace seamster
