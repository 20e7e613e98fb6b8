// Candidate lists kept between cloth–cloth proximity passes: Verlet neighbour lists with a skin, as in
// molecular dynamics (Verlet 1967; Allen & Tildesley, "Computer Simulation of Liquids" §5.3). A list built
// on positions x₀ keeps every pair closer than the thickness plus the skin. The distance between a vertex
// and a triangle, or between two edges, is that between two points of the cloth, each a convex combination
// of its own vertices, so it shrinks by at most the sum of the two largest vertex displacements since x₀,
// less any displacement common to all vertices. While that sum stays below the skin, every pair now closer
// than the thickness is in the list, and only the listed pairs need the exact test; once it does not, the
// list is built afresh from the spatial hash.
#pragma once

#include <vector>

#include "seamster/core/types.h"

namespace seamster::sim {

class CandidateSkin {
 public:
  explicit CandidateSkin(double skin) : skin_(skin) {}
  double skin() const { return skin_; }
  /// The list was just built on x. `reusable` false: it holds for this pass only (see SelfCollision).
  void built(const std::vector<Vec3>& x, bool reusable);
  /// True when the list built on earlier positions holds every pair closer than the thickness at x.
  bool holds(const std::vector<Vec3>& x) const;

 private:
  double skin_;
  bool reusable_ = false;
  std::vector<Vec3> built_;  ///< the positions at the build
};

}  // namespace seamster::sim
