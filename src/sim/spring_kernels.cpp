#include "seamster/sim/spring_kernels.h"

#include <algorithm>
#include <cmath>

namespace seamster::sim {
namespace {

// Below this length (m) a spring has no usable direction; its force and Jacobian fall back to the
// isotropic zero-rest form, which is what such a short spring is in the limit.
constexpr double kDegenerateLength = 1e-12;

}  // namespace

Vec3 springForce(const SpringParameters& s, const Vec3& xa, const Vec3& xb, const Vec3& va, const Vec3& vb) {
  const Vec3 d = xa - xb;
  const double len = d.norm();
  if (len < kDegenerateLength) return -s.stiffness * d - s.damping * (va - vb);
  const Vec3 u = d / len;
  return -(s.stiffness * (len - s.rest) + s.damping * (va - vb).dot(u)) * u;
}

double springEnergy(const SpringParameters& s, const Vec3& xa, const Vec3& xb) {
  const double stretch = (xa - xb).norm() - s.rest;
  return 0.5 * s.stiffness * stretch * stretch;
}

SpringBlock springPositionJacobian(const SpringParameters& s, const Vec3& xa, const Vec3& xb) {
  const Vec3 d = xa - xb;
  const double len = d.norm();
  if (len < kDegenerateLength) return {Vec3::UnitX(), -s.stiffness, -s.stiffness};
  const double transverse = std::max(0.0, 1.0 - s.rest / len);
  return {d / len, -s.stiffness, -s.stiffness * transverse};
}

SpringBlock springVelocityJacobian(const SpringParameters& s, const Vec3& xa, const Vec3& xb) {
  const Vec3 d = xa - xb;
  const double len = d.norm();
  if (len < kDegenerateLength) return {Vec3::UnitX(), -s.damping, -s.damping};
  return {d / len, -s.damping, 0.0};
}

double unfoldedOppositeDistance(const Vec2& p10, const Vec2& p11, const Vec2& p12, const Vec2& p20, const Vec2& p21,
                                const Vec2& p22) {
  // p20 in the seam edge's frame of B: parameter t along p21→p22 and height h off the edge.
  const Vec2 eB = p22 - p21;
  const double lenB = eB.norm();
  const Vec2 eA = p12 - p11;
  const double lenA = eA.norm();
  if (lenB <= 0.0 || lenA <= 0.0) return (p10 - p11).norm() + (p20 - p21).norm();
  const Vec2 tB = eB / lenB;
  const double t = (p20 - p21).dot(tB) / lenB;
  const double h = std::abs(tB.x() * (p20 - p21).y() - tB.y() * (p20 - p21).x());
  // The same frame on A's edge, the normal pointing away from p10.
  const Vec2 tA = eA / lenA;
  Vec2 nA(-tA.y(), tA.x());
  if (nA.dot(p10 - p11) > 0.0) nA = -nA;
  const Vec2 unfolded = p11 + t * eA + h * nA;
  return (p10 - unfolded).norm();
}

}  // namespace seamster::sim
