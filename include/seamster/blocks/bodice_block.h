// The bodice block (thesis §3.3.1: front and back bodice), drafted from bust, waist and neck-base girths
// and the back waist length after Aldrich's bodice block: a frame of half the bust plus ease, neck and
// shoulder from the neck girth and shoulder length, armholes through the chest and back widths, and
// the waist suppression shared between the side seams and one waist dart per quarter.
// Front and back are whole panels (cut on the fold, unfolded). See docs/blocks.md.
#pragma once

#include "seamster/body/measurements.h"
#include "seamster/pattern/document.h"

namespace seamster {

struct BodiceBlockOptions {
  double bust_ease_mm = 100.0;   ///< round the whole bodice at the bust line (Aldrich: half bust + 5 cm)
  double waist_ease_mm = 40.0;   ///< round the whole bodice at the waist
  double armhole_ease_mm = 10.0; ///< the underarm point sits this much below the armscye depth
  double side_shaping_max_mm = 20.0;
};

/// Panels "bodice_front" and "bodice_back", side and shoulder seams and four waist darts, placed
/// round the body (waist line at the body's waist height), fabric "calico".
PatternDocument draftBodiceBlock(const Measurements& m, const BodiceBlockOptions& options = {});

}  // namespace seamster
