// The women's size chart Seamster drafts and builds mannequins from (sizes 34–48, German/EU "Normalgrößen",
// body height 168 cm), and the secondary proportions a block or a mannequin needs beyond the thesis's
// eight control sizes (§3.2), graded from the bust girth as the chart's source grades them.
// Sources are named in docs/mannequin.md.
#pragma once

#include <optional>
#include <vector>

#include "seamster/body/measurements.h"

namespace seamster {

struct SizeChartEntry {
  int size = 0;  ///< EU/German size label (34, 36, … 48)
  Measurements measurements;
};

/// The chart, smallest size first. Girths and lengths in millimetres.
const std::vector<SizeChartEntry>& womenSizeChart();
/// The entry of one size label, or nothing when the chart has no such size.
std::optional<Measurements> measurementsForSize(int size);
/// Size 38: the size of the shipped default mannequin and blocks.
inline constexpr int kDefaultSize = 38;
Measurements defaultMeasurements();

/// Secondary body proportions (mm), graded linearly in the bust girth like the chart's source
/// (Aldrich, Metric Pattern Cutting for Women's Wear, size table), anchored at size 38.
struct BodyProportions {
  double waist_to_hip = 0.0;     ///< waist line down to the hip line (fullest seat)
  double body_rise = 0.0;        ///< waist line down to the crotch, seated measure
  double waist_height = 0.0;     ///< floor to waist line = inside leg + body rise
  double armscye_depth = 0.0;    ///< nape down to the bust/underarm line, along the back
  double back_width = 0.0;       ///< across the back between the arm creases
  double shoulder_length = 0.0;  ///< side neck point to shoulder point
  double bust_span = 0.0;        ///< between the two bust points
  double waist_to_knee = 0.0;
  double top_arm_girth = 0.0;
  double wrist_girth = 0.0;
};
BodyProportions proportionsFor(const Measurements& m);

}  // namespace seamster
