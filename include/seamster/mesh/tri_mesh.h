// A triangle mesh: vertex positions and counter-clockwise triangles. The common currency between
// meshing, bodies, the solver and export. Positions are 3D; 2D panel meshes keep z = 0.
#pragma once

#include <array>
#include <vector>

#include "seamster/core/types.h"

namespace seamster {

using Triangle = std::array<int, 3>;

struct TriMesh {
  std::vector<Vec3> vertices;      ///< #V positions
  std::vector<Triangle> triangles; ///< #T vertex index triples, counter-clockwise seen from the front

  int vertexCount() const { return static_cast<int>(vertices.size()); }
  int triangleCount() const { return static_cast<int>(triangles.size()); }
};

}  // namespace seamster
