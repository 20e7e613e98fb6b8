// Size chart values and proportion grading. See docs/mannequin.md for the sources of every column.
#include "seamster/body/size_chart.h"

namespace seamster {
namespace {

Measurements entry(double bust, double waist, double hip, double neck, double backWaist, double insideLeg,
                   double arm) {
  Measurements m;
  m.bust_girth = bust;
  m.waist_girth = waist;
  m.hip_girth = hip;
  m.neck_base_girth = neck;
  m.back_waist_length = backWaist;
  m.inside_leg_length = insideLeg;
  m.arm_length = arm;
  // German "Normalgrößen" keep the body height constant across the whole size range.
  m.height = 1680.0;
  return m;
}

// One grade step of Aldrich's table is 40 mm of bust girth; proportions move linearly with it.
double gradeSteps(const Measurements& m) { return (m.bust_girth - 880.0) / 40.0; }

}  // namespace

const std::vector<SizeChartEntry>& womenSizeChart() {
  // Bust, waist, hip: DOB/Burda normal sizes (bust = 2 × (size + 6) cm). Neck base, nape to waist and
  // sleeve (arm) length: Aldrich's table, UK size = EU size − 26. Inside leg: the waist held at 1050 mm
  // (5/8 of the constant 168 cm height) less Aldrich's body rise, which grows 7 mm a size, so the crotch
  // drops as the size grows while the height stays.
  static const std::vector<SizeChartEntry> chart = {
      {34, entry(800, 620, 860, 350, 400, 784, 572)},   {36, entry(840, 660, 900, 360, 405, 777, 578)},
      {38, entry(880, 700, 940, 370, 410, 770, 584)},   {40, entry(920, 740, 980, 380, 415, 763, 590)},
      {42, entry(960, 780, 1020, 392, 420, 756, 596)},  {44, entry(1000, 820, 1060, 404, 425, 749, 602)},
      {46, entry(1040, 860, 1100, 416, 430, 742, 608)}, {48, entry(1080, 900, 1140, 428, 435, 735, 614)},
  };
  return chart;
}

std::optional<Measurements> measurementsForSize(int size) {
  for (const SizeChartEntry& e : womenSizeChart())
    if (e.size == size) return e.measurements;
  return std::nullopt;
}

Measurements defaultMeasurements() { return *measurementsForSize(kDefaultSize); }

BodyProportions proportionsFor(const Measurements& m) {
  const double g = gradeSteps(m);
  BodyProportions p;
  p.waist_to_hip = 206.0 + 3.0 * g;
  p.body_rise = 280.0 + 7.0 * g;
  p.waist_height = m.inside_leg_length + p.body_rise;
  p.armscye_depth = 210.0 + 5.0 * g;
  p.back_width = 344.0 + 10.0 * g;
  p.shoulder_length = 122.5 + 2.5 * g;
  p.bust_span = 180.0 + 5.0 * g;
  p.waist_to_knee = 590.0 + 5.0 * g;
  p.top_arm_girth = 284.0 + 12.0 * g;
  p.wrist_girth = 160.0 + 5.0 * g;
  return p;
}

}  // namespace seamster
