// The trousers block (thesis §3.3.1: trousers front and back), drafted from waist and hip girths,
// inside leg and body rise after Aldrich's trouser block: a frame of a quarter hip plus ease per panel,
// the crotch extension 1/16 hip in front and 1/8 hip at the back, the back centre seam sloped and
// raised, the crease line midway across the crotch line. Four panels (front and back of each leg).
// See docs/blocks.md.
#pragma once

#include "seamster/body/measurements.h"
#include "seamster/pattern/document.h"

namespace seamster {

struct TrousersBlockOptions {
  double hip_ease_mm = 40.0;
  double waist_ease_mm = 10.0;
  double front_hem_width_mm = 200.0;  ///< across the front panel at the hem
  double hem_above_floor_mm = 40.0;
  double side_shaping_max_mm = 20.0;
  double back_rise_raise_mm = 25.0;   ///< centre back raised above the waist line
  double back_rise_slope_mm = 30.0;   ///< centre back moved in toward the side at the waist
};

/// Panels "trousers_front_left", "trousers_back_left", "trousers_front_right", "trousers_back_right"
/// (left = the body's left leg, at +x), outside and inside leg seams, front and back rise seams and a
/// waist dart per panel, placed round the legs, fabric "calico".
PatternDocument draftTrousersBlock(const Measurements& m, const TrousersBlockOptions& options = {});

}  // namespace seamster
