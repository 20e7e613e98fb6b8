// A structured test mesh: an n × m grid of unit squares, each split by the diagonal from its lower-left to
// its upper-right corner, so shortest paths have known lengths (diagonal steps √2, axis steps 1).
#pragma once

#include "seamster/mesh/tri_mesh.h"

namespace seamster::test {

inline int gridVertex(int n, int i, int j) { return j * (n + 1) + i; }

inline TriMesh gridMesh(int n, int m, double z = 0.0) {
  TriMesh mesh;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) mesh.vertices.emplace_back(i, j, z);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = gridVertex(n, i, j), b = gridVertex(n, i + 1, j), c = gridVertex(n, i + 1, j + 1),
                d = gridVertex(n, i, j + 1);
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, d});
    }
  return mesh;
}

}  // namespace seamster::test
