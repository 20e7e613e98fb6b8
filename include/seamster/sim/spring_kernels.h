// Stateless spring kernels of the mass-spring cloth (thesis §4.2): force, energy and Jacobians of one
// spring between mass points a and b. Inputs in, forces and 3x3 blocks out; the solver gathers them.
#pragma once

#include "seamster/core/types.h"

namespace seamster::sim {

/// One spring's parameters: rest length L (m), stiffness k (N/m), damping d along the spring (kg/s).
struct SpringParameters {
  double rest = 0.0;
  double stiffness = 0.0;
  double damping = 0.0;
};

/// Force on a (the force on b is its negative):
///   F_a = −k (|x_a − x_b| − L) u − d ((v_a − v_b)·u) u,   u = (x_a − x_b)/|x_a − x_b|   (§4.2).
/// A zero-rest spring (the constraint-force method, §4.3) is linear in the gap, F_a = −k (x_a − x_b) − d (v_a − v_b)·uu;
/// coincident points give zero force.
Vec3 springForce(const SpringParameters& s, const Vec3& xa, const Vec3& xb, const Vec3& va, const Vec3& vb);

/// Elastic energy ½ k (|x_a − x_b| − L)² (J).
double springEnergy(const SpringParameters& s, const Vec3& xa, const Vec3& xb);

/// A spring's 3x3 Jacobian block: one stiffness along its direction u and one across it,
///   B = along uuᵀ + across (I − uuᵀ).
/// Every spring block (position, velocity, and the implicit step's h ∂F/∂v + h² ∂F/∂x) has this form, and
/// kept so it is five numbers instead of nine and its product with a vector costs 10 flops instead of 15:
/// the product is most of implicit Euler's CG (docs/performance.md).
struct SpringBlock {
  Vec3 u = Vec3::UnitX();
  double along = 0.0, across = 0.0;
  Vec3 operator*(const Vec3& p) const { return across * p + ((along - across) * u.dot(p)) * u; }
  Mat3 matrix() const {
    const Mat3 uu = u * u.transpose();  // formed first, so the block is symmetric to the last bit
    return across * Mat3::Identity() + (along - across) * uu;
  }
  /// a·this + b·other, for blocks of the same spring (the same u).
  SpringBlock combinedWith(double a, const SpringBlock& other, double b) const {
    return {u, a * along + b * other.along, a * across + b * other.across};
  }
};

/// ∂F_a/∂x_a = −k [ uuᵀ + max(0, 1 − L/l) (I − uuᵀ) ], l = |x_a − x_b|. The transverse term is dropped for a
/// compressed spring (Baraff & Witkin 1998, Choi & Ko 2002) so the block stays negative semidefinite and
/// the implicit system stays positive definite. ∂F_a/∂x_b is its negative.
SpringBlock springPositionJacobian(const SpringParameters& s, const Vec3& xa, const Vec3& xb);

/// ∂F_a/∂v_a = −d uuᵀ (damping along the spring only). ∂F_a/∂v_b is its negative.
SpringBlock springVelocityJacobian(const SpringParameters& s, const Vec3& xa, const Vec3& xb);

/// Rest length of the fifth sewing spring p10–p20 (§4.4.1): triangle B = (p20, p21, p22) unfolded into the
/// plane of triangle A = (p10, p11, p12) across the seam edge, p21 laid on p11 and p22 on p12, on the side
/// opposite p10. All points are in their own panel's flat 2D coordinates; when the two seam edges differ in
/// length, B's edge is stretched onto A's (the seam's length mismatch is eased in evenly).
double unfoldedOppositeDistance(const Vec2& p10, const Vec2& p11, const Vec2& p12, const Vec2& p20, const Vec2& p21,
                                const Vec2& p22);

}  // namespace seamster::sim
