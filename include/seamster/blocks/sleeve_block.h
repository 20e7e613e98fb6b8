// The one-piece sleeve block (thesis §3.3.1), drafted to fit the bodice block's armhole: the sleeve head
// is as long as the front plus back armhole plus the sleeve-head ease, its crown height a third of the
// armhole, the length the arm length. The sleeve is one panel closed by its underarm seam.
// See docs/blocks.md.
#pragma once

#include "seamster/blocks/bodice_block.h"
#include "seamster/body/measurements.h"
#include "seamster/pattern/document.h"

namespace seamster {

struct SleeveBlockOptions {
  double head_ease_mm = 20.0;   ///< sleeve head longer than the armhole, eased in when sewn
  double wrist_ease_mm = 80.0;  ///< round the wrist: the hand must pass
  BodiceBlockOptions bodice;    ///< the bodice whose armhole the sleeve fits
};

/// One panel "sleeve" with its underarm seam, placed along the A-pose left arm.
PatternDocument draftSleeveBlock(const Measurements& m, const SleeveBlockOptions& options = {});

/// The dress block of the thesis: bodice front and back and two sleeves sewn into the armholes.
PatternDocument draftDressBlock(const Measurements& m, const SleeveBlockOptions& options = {});

}  // namespace seamster
