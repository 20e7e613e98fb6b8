// Private to the mesh module: where the mesh vertices on a panel's outline go, decided before the panel is
// triangulated. Seam ranges get their seam's common vertex count spread by arc length; the rest of the
// outline is sampled by arc length at the target edge length; corners, seam ends, junction points and
// internal-line end points are vertices.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "seamster/core/types.h"
#include "seamster/pattern/document.h"

namespace seamster::mesh_detail {

/// A boundary range that must carry exactly `edges` edges, spread by arc length from `from` to `to`.
struct FixedRange {
  BoundaryPosition from = 0.0, to = 0.0;
  int edges = 1;
};

/// A boundary position that must be a vertex; `required` ones (junctions, internal-line ends) that cannot
/// be placed are reported, corners that fall inside a seam range just snap to its nearest sample.
struct Anchor {
  BoundaryPosition at = 0.0;
  bool required = false;
};

struct BoundarySamples {
  std::vector<BoundaryPosition> positions;  ///< ascending in [0, n), counter-clockwise loop order
  std::vector<Vec2> points;
  /// For each input range, the index into `positions` of its first vertex; the range's vertices are the
  /// next edges + 1 entries, wrapping around the loop.
  std::vector<int> rangeStart;
  std::vector<std::string> warnings;
};

BoundarySamples sampleBoundary(const Panel& panel, const std::vector<FixedRange>& ranges,
                               const std::vector<Anchor>& anchors, double edgeLength);

/// The boundary position of a point on the outline, if it lies within `tolerance` mm of it.
std::optional<BoundaryPosition> boundaryPositionOf(const Panel& panel, const Vec2& p, double tolerance);

}  // namespace seamster::mesh_detail
