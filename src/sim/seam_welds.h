// Seam pairs snapped shut (thesis §4.4.1): once a pair's gap falls under the snap distance its points are
// forced to coincide for the rest of the run (union–find, so multi-panel junctions weld transitively).
// After every step each welded group moves as one: mass-weighted mean position and velocity. Pairs the
// springs leave open are zipped: a gap limit that shrinks every frame (see SewingSettings).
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
  /// The zipper, once a frame: every open weldable pair closer than `reach` gets a gap limit, starting at
  /// its current gap and shrinking by `rate` each later frame, so it reaches the snap distance and welds.
  void tighten(const std::vector<SeamPair>& pairs, const std::vector<Vec3>& x, double rate, double reach);
  /// After every step: a zipped pair wider than its limit is drawn in to it (split by inverse mass, so its
  /// centre of mass stays put) and loses the velocity that would open it again.
  void holdZipped(const std::vector<SeamPair>& pairs, ClothState& state, const std::vector<double>& mass,
                  const std::vector<char>& pinned) const;
  /// Moves each welded group to its mass-weighted mean (a pinned member holds the group in place).
  void enforce(ClothState& state, const std::vector<double>& mass, const std::vector<char>& pinned) const;
  int root(int v) const;
  bool welded(int a, int b) const { return root(a) == root(b); }

 private:
  std::vector<int> parent_;
  std::vector<std::vector<int>> groups_;  ///< groups of two or more, members ascending
  std::vector<double> gapLimit_;         ///< per seam pair, m; infinite until the zipper takes it
};

}  // namespace seamster::sim
