// Rigid motions of placed panels, Qt-free: the best rigid fit of a panel's flat points to a bent
// position (Kabsch 1976: the rotation from the SVD of the cross-covariance), a rotation matrix back as
// the X-then-Y-then-Z angles of pattern/document.h's Placement, and a placement moved by a motion in 3D
// (the 3D view's drags). Everything in millimetres, like the document.
#pragma once

#include <vector>

#include "seamster/core/types.h"
#include "seamster/pattern/document.h"

namespace seamster::app {

/// p ↦ rotation·p + translation.
struct RigidMotion {
  Mat3 rotation = Mat3::Identity();
  Vec3 translation = Vec3::Zero();
  Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
};

/// The proper rotation and translation taking `from` closest to `to` in least squares (same sizes, at
/// least three points not on one line).
RigidMotion bestRigidMotion(const std::vector<Vec3>& from, const std::vector<Vec3>& to);

/// The placement with this rotation and translation (degrees about X, then Y, then Z).
Placement placementOf(const Mat3& rotation, const Vec3& translation_mm);

/// The placement of a panel placed at `p` and then moved by `motion`.
Placement movedPlacement(const Placement& p, const RigidMotion& motion);

/// A turn by `angle` (radians) about the vertical line (Y) through `pivot`.
RigidMotion turnAboutVertical(const Vec3& pivot, double angle);

}  // namespace seamster::app
