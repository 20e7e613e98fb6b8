// The sleeve block as parts, so that the dress can sew two sleeves into the bodice's armholes.
// Internal to the blocks module.
#pragma once

#include "seamster/blocks/sleeve_block.h"

namespace seamster::blocks {

enum class Arm { Left, Right };  ///< the body's left arm is at +x

struct SleeveParts {
  Panel panel;
  Seam underarm_seam;
  int head_first = 0;        ///< the sleeve head is segments head_first (underarm → crown) and its mirror
  int head_end = 0;          ///< one past the head's last segment
  double head_split = 0.0;   ///< where the part sewn to the +x half's side ends and the other begins
  double head_mm = 0.0;      ///< whole sleeve-head length
};

/// A sleeve whose head fits an armhole of these front and back lengths (one side), placed along `arm`.
/// The head is split in proportion to the two armhole lengths, so both parts carry the same ease.
SleeveParts draftSleeveParts(const Measurements& m, double frontArmhole_mm, double backArmhole_mm,
                             const Vec3& shoulderPoint_mm, Arm arm, const SleeveBlockOptions& options);

}  // namespace seamster::blocks
