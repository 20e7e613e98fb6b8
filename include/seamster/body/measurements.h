// The thesis's eight control sizes of a body (§3.2), in millimetres. Measured from a body mesh by
// body/measure.h, fed to the parametric mannequin and to the block drafting in blocks/.
#pragma once

namespace seamster {

struct Measurements {
  double bust_girth = 0.0;
  double waist_girth = 0.0;
  double hip_girth = 0.0;
  double neck_base_girth = 0.0;
  double back_waist_length = 0.0;  ///< nape (cervicale) to waist line, along the back
  double inside_leg_length = 0.0;  ///< crotch to floor
  double arm_length = 0.0;         ///< shoulder point to wrist, over the elbow
  double height = 0.0;

  bool operator==(const Measurements&) const = default;
};

}  // namespace seamster
