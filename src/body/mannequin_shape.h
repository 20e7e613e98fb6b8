// The parametric mannequin as an implicit surface: a torso of stacked superelliptic cross-sections
// along a vertical spine, smoothly united with a neck, a head, A-pose arms and legs (tapered capsules)
// and feet (ellipsoids). value(p) < 0 inside, > 0 outside, roughly a distance in millimetres.
// The torso owns every cross-section at the bust, waist and hip lines (limbs do not reach them), so
// each of those girths is the exact perimeter of one superellipse and is set by scaling it.
// Internal to the body module; the public entry point is body/mannequin.h.
#pragma once

#include <vector>

#include "seamster/core/types.h"

namespace seamster::mannequin {

/// One torso cross-section: |x/a|^n + |(z − zc)/b|^n = 1 at height y (mm).
struct TorsoSection {
  double y = 0.0;
  double half_width = 0.0;  ///< a
  double half_depth = 0.0;  ///< b
  double centre_z = 0.0;    ///< zc
  double exponent = 2.0;    ///< n
};

/// A capsule whose radius varies linearly from `r0` at `p0` to `r1` at `p1` (mm).
struct Limb {
  Vec3 p0, p1;
  double r0 = 0.0, r1 = 0.0;
  double cut_above_y = 1e9;  ///< the limb is cut flat above this height (inside the torso)
  double depth_scale = 1.0;  ///< sections are ellipses this much deeper (z) than wide: a thigh is
  double blend_mm = 0.0;     ///< smooth-union radius with the rest; 0 = the shape's default
};

struct Ellipsoid {
  Vec3 centre;
  Vec3 radii;
};

struct BodyShape {
  std::vector<TorsoSection> torso;  ///< ascending in y; cut flat above the last
  double bottom_cap_mm = 50.0;      ///< below the first section the torso rounds off over this height
                                    ///< (half an ellipsoid); its lowest point is the crotch
  std::vector<Limb> limbs;
  std::vector<Ellipsoid> blobs;
  double blend_mm = 15.0;           ///< smooth-union radius between parts

  double value(const Vec3& p) const;
};

/// Perimeter of the superellipse |x/a|^n + |z/b|^n = 1 (mm), by fine polygon sampling.
double superellipsePerimeter(double a, double b, double n);

}  // namespace seamster::mannequin
