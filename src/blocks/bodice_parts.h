// The bodice block as parts: the two panels plus where their armholes run, so that the sleeve and the
// dress can be drafted to fit them. Internal to the blocks module.
#pragma once

#include <vector>

#include "seamster/blocks/bodice_block.h"
#include "seamster/core/types.h"

namespace seamster::blocks {

/// A range of one panel's outline, walked forward.
struct OutlineRange {
  int first_segment = 0;
  int end_segment = 0;  ///< one past the last segment
  bool runs_up = true;  ///< walked forward, an armhole range runs underarm → shoulder point
};

struct BodiceParts {
  Panel front, back;
  std::vector<Seam> seams;               ///< side, shoulder and dart seams
  OutlineRange front_armhole_left, front_armhole_right;  ///< body's left (+x) and right (−x) sides
  OutlineRange back_armhole_left, back_armhole_right;
  double front_armhole_mm = 0.0;         ///< one side's armhole length on the front
  double back_armhole_mm = 0.0;
  Vec3 left_shoulder_point_mm = Vec3::Zero();  ///< the body's left shoulder point, body coordinates
};

BodiceParts draftBodiceParts(const Measurements& m, const BodiceBlockOptions& options);

}  // namespace seamster::blocks
