// Morphological closing of the distance grid (see distance_field.h). The dilated solid is {φ < r}; the
// closing is the set of points at least r from the dilated solid's outside O = {φ ≥ r}, so its signed
// distance is r − D with D the distance to O. Every grid node q in O carries a ball of radius φ(q) − r
// inside O (φ is 1-Lipschitz), so D(p) ≤ |p − q| − (φ(q) − r) for each such q: the minimum over the nodes
// around p bounds D from above and meets it where the nodes sample O finely, which they do away from
// creases (a node's lateral offset s from the nearest point of O costs s²/2Δ, Δ its depth in O). A node
// takes the lower of its value and the closing's, so the field stays continuous where the bridge begins
// (a cut-off there left a step that kept the t-shirt's armpits trembling: it never settled).
#include <algorithm>
#include <cmath>
#include <limits>

#include "seamster/body/distance_field.h"

namespace seamster {

DistanceField DistanceField::closed(double radius) const {
  DistanceField out = *this;
  if (!(radius > 0.0) || empty()) return out;
  const double h = cell_;
  // Nodes of O up to this far away are searched; a crease's bridge reaches at most r + a cell below
  // the original surface where cloth or the interpolation can see it.
  const int reach = static_cast<int>(std::ceil((3.0 * radius + 2.0 * h) / h));
  const Eigen::Vector3i n = counts_;
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) {
        const double phi = nodeValue(i, j, k);
        if (phi >= radius || phi <= -2.0 * h) continue;  // outside the dilation, or deep inside the body
        double d = reach * h;  // no node of O in reach: at least this far from it
        for (int c = std::max(0, k - reach); c <= std::min(n.z() - 1, k + reach); ++c)
          for (int b = std::max(0, j - reach); b <= std::min(n.y() - 1, j + reach); ++b)
            for (int a = std::max(0, i - reach); a <= std::min(n.x() - 1, i + reach); ++a) {
              const double depth = nodeValue(a, b, c) - radius;
              if (depth < 0.0) continue;
              const double apart = h * std::sqrt(static_cast<double>((a - i) * (a - i) + (b - j) * (b - j) +
                                                                     (c - k) * (c - k)));
              d = std::min(d, std::max(0.0, apart - depth));
            }
        const double closedValue = radius - d;
        if (closedValue < phi) out.values_[index(i, j, k)] = static_cast<float>(closedValue);
      }
  return out;
}

}  // namespace seamster
