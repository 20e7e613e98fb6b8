// Seam pairs snapped shut (thesis §4.4.1): once a pair's gap falls under the snap distance its points are
// forced to coincide for the rest of the run (union–find, so multi-panel junctions weld transitively).
// After every step each welded group moves as one: mass-weighted mean position and velocity.
#pragma once

#include <vector>

#include "cloth_model.h"
#include "cloth_state.h"

namespace seamster::sim {

class SeamWelds {
 public:
  explicit SeamWelds(int vertexCount);

  /// Welds every weldable pair whose points are closer than `snapDistance`; returns how many were new.
  int snap(const std::vector<SeamPair>& pairs, const std::vector<Vec3>& x, double snapDistance);
  /// Moves each welded group to its mass-weighted mean (a pinned member holds the group in place).
  void enforce(ClothState& state, const std::vector<double>& mass, const std::vector<char>& pinned) const;
  int root(int v) const;
  bool welded(int a, int b) const { return root(a) == root(b); }

 private:
  std::vector<int> parent_;
  std::vector<std::vector<int>> groups_;  ///< groups of two or more, members ascending
};

}  // namespace seamster::sim
