// Semantic checks of a pattern document: closed non-degenerate outlines, seams that refer to real
// panels and do not overlap, plausible sizes. Each problem carries a JSON pointer into the document's
// file form (e.g. "/panels/2/segments/4"), so the same messages serve the CLI and the app.
#pragma once

#include "seamster/core/diagnostics.h"
#include "seamster/pattern/document.h"

namespace seamster {

struct ValidationLimits {
  double joinTolerance_mm = 1e-3;      ///< segment ends closer than this meet
  double minSegmentLength_mm = 1e-3;   ///< shorter segments are degenerate
  double maxCoordinate_mm = 1e5;       ///< 100 m: anything larger is a unit mistake
  double maxPanelExtent_mm = 1e4;      ///< a 10 m panel is absurd
  double minPanelArea_mm2 = 1.0;
  double seamMismatchWarning = 0.10;   ///< relative length difference of a seam's sides worth a warning
};

Diagnostics validateDocument(const PatternDocument& doc, const ValidationLimits& limits = {});

/// Relative mismatch |la − lb| / max(la, lb) of a seam's two side lengths (0 when both are empty).
double seamMismatch(const PatternDocument& doc, const Seam& seam);

}  // namespace seamster
