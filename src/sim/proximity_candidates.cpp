#include "proximity_candidates.h"

#include <algorithm>
#include <cmath>

namespace seamster::sim {

void CandidateSkin::built(const std::vector<Vec3>& x, bool reusable) {
  built_ = x;
  reusable_ = reusable;
}

bool CandidateSkin::holds(const std::vector<Vec3>& x) const {
  if (!reusable_ || built_.size() != x.size() || x.empty()) return false;
  // A distance is the same after the whole cloth moved by any c, so the displacements count less c: their
  // mean, which takes out the garment swinging or sliding as a whole.
  Vec3 common = Vec3::Zero();
  for (size_t v = 0; v < x.size(); ++v) common += x[v] - built_[v];
  common /= static_cast<double>(x.size());
  // The two largest displacements (of distinct vertices: a pair sharing a vertex is never pushed apart).
  double first = 0.0, second = 0.0, largest = 0.0;
  for (size_t v = 0; v < x.size(); ++v) {
    const double moved = (x[v] - built_[v] - common).squaredNorm();
    if (moved > second) {
      second = std::min(moved, first);
      first = std::max(moved, first);
    }
    largest = std::max(largest, x[v].cwiseAbs().maxCoeff());
  }
  // The margin covers the error of the computed distances: rounding (10⁻¹² of the largest coordinate is
  // thousands of times it), the closest points of edges within 10⁻⁶ rad of parallel, which the segment
  // test takes at an end (10⁻⁶ of the edge length, nanometres for cloth edges of centimetres), and those
  // of triangles that are no needles (SelfCollision::trianglesWellShaped): a micrometre exceeds them all.
  const double margin = 1e-6 + 1e-12 * largest;
  return std::sqrt(first) + std::sqrt(second) < skin_ - margin;
}

}  // namespace seamster::sim
