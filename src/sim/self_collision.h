// Cloth–cloth proximity (thesis §3.5: all panels form one mesh, so panel–panel contact is self-collision).
// Vertex–triangle pairs closer than the cloth thickness are found through a uniform spatial hash of the
// triangles and pushed apart: the vertex moves half the missing thickness away from the triangle, the
// triangle's vertices the other half (weighted by the closest point's barycentric coordinates), and their
// approaching relative velocity is removed the same way (Bridson, Fedkiw & Anderson 2002 §6, as a
// position-level repulsion that conserves momentum). Only panel pairs listed as
// able to touch are tested, and no vertex is pushed from a triangle it belongs to, is welded to or is to
// be sewn to (its seam partners must be free to close the gap).
#pragma once

#include <cstdint>
#include <vector>

#include "cloth_model.h"
#include "cloth_state.h"
#include "seam_welds.h"

namespace seamster::sim {

class SelfCollision {
 public:
  SelfCollision(const SimSetup& setup, const ClothModel& model);
  /// Returns how many vertices were pushed.
  int resolve(ClothState& state, const SeamWelds& welds, WorkerPool& pool);

 private:
  std::int64_t cellKey(int i, int j, int k) const;

  std::vector<Triangle> triangles_;
  std::vector<int> trianglePanel_, vertexPanel_;
  std::vector<char> mayTouch_;  ///< panel × panel
  int panelCount_ = 0;
  double thickness_ = 0.0;
  double cell_ = 0.0;
  std::vector<std::pair<std::int64_t, int>> entries_;  ///< (cell, triangle), sorted
  std::vector<std::vector<int>> contacts_;  ///< #V triangles each vertex is too close to
  std::vector<std::vector<int>> partners_;  ///< #V the vertices each vertex is sewn to
};

}  // namespace seamster::sim
