// The straight skirt block (thesis §3.3.1: skirt front and back), drafted from waist and hip girths by
// the construction of Aldrich's close-fitting skirt block: a frame of half the hip girth plus ease,
// the side seam shaped from hip to waist, and the rest of the waist suppression taken out by one dart
// in each quarter. Front and back are whole panels (cut on the fold, unfolded). See docs/blocks.md.
#pragma once

#include "seamster/body/measurements.h"
#include "seamster/pattern/document.h"

namespace seamster {

struct SkirtBlockOptions {
  double hip_ease_mm = 30.0;    ///< added to the hip girth round the whole skirt
  double waist_ease_mm = 10.0;  ///< added to the waist girth round the whole skirt
  double length_mm = 0.0;       ///< waist to hem at the centre; 0 = waist to knee
  double side_shaping_max_mm = 40.0;  ///< most of a quarter's waist suppression the side seam takes
  double front_dart_depth_mm = 90.0;
  double back_dart_depth_mm = 140.0;
};

/// Panels "skirt_front" and "skirt_back", side seams and four waist darts, placed round the body
/// (waist line at the body's waist height), fabric "calico".
PatternDocument draftSkirtBlock(const Measurements& m, const SkirtBlockOptions& options = {});

}  // namespace seamster
