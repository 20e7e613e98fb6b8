// The spring kernels against their equations: zero force at rest, energy ½kΔL², Jacobians against
// central differences, and the unfolded rest length of the fifth sewing spring on known shapes.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "seamster/sim/spring_kernels.h"

namespace seamster::sim {
namespace {

TEST(SpringKernels, NoForceAtRestAndHookeanOtherwise) {
  const SpringParameters s{0.02, 500.0, 0.0};
  EXPECT_NEAR(springForce(s, Vec3(0.02, 0, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()).norm(), 0.0, 1e-15);
  const Vec3 f = springForce(s, Vec3(0.03, 0, 0), Vec3::Zero(), Vec3::Zero(), Vec3::Zero());
  EXPECT_NEAR(f.x(), -500.0 * 0.01, 1e-12);  // pulled back towards b
  EXPECT_NEAR(springEnergy(s, Vec3(0.03, 0, 0), Vec3::Zero()), 0.5 * 500.0 * 1e-4, 1e-15);
}

TEST(SpringKernels, DampingActsAlongTheSpringOnly) {
  const SpringParameters s{0.02, 0.0, 3.0};
  const Vec3 f = springForce(s, Vec3(0.02, 0, 0), Vec3::Zero(), Vec3(1.0, 5.0, 0), Vec3::Zero());
  EXPECT_NEAR(f.x(), -3.0, 1e-12);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
}

TEST(SpringKernels, PositionJacobianMatchesCentralDifferencesWhenStretched) {
  const SpringParameters s{0.02, 800.0, 0.0};
  const Vec3 xa(0.021, 0.013, -0.004), xb(-0.002, 0.001, 0.003);
  const Mat3 J = springPositionJacobian(s, xa, xb).matrix();
  const double eps = 1e-7;
  for (int c = 0; c < 3; ++c) {
    Vec3 dp = Vec3::Zero();
    dp[c] = eps;
    const Vec3 numeric = (springForce(s, xa + dp, xb, Vec3::Zero(), Vec3::Zero()) -
                          springForce(s, xa - dp, xb, Vec3::Zero(), Vec3::Zero())) / (2 * eps);
    EXPECT_NEAR((J.col(c) - numeric).norm(), 0.0, 1e-5 * s.stiffness);
  }
}

TEST(SpringKernels, CompressedJacobianIsNegativeSemidefinite) {
  const SpringParameters s{0.05, 800.0, 0.0};
  const Mat3 J = springPositionJacobian(s, Vec3(0.01, 0.002, 0), Vec3::Zero()).matrix();
  Eigen::SelfAdjointEigenSolver<Mat3> eig(J);
  EXPECT_LE(eig.eigenvalues().maxCoeff(), 1e-9);
}

TEST(SpringKernels, BlockProductEqualsItsMatrixProduct) {
  // Implicit Euler multiplies with the five-number form; it must be the 3x3 block it stands for.
  const SpringParameters s{0.02, 800.0, 3.0};
  const Vec3 xa(0.021, 0.013, -0.004), xb(-0.002, 0.001, 0.003), p(0.3, -1.2, 0.7);
  const double h = 1.0 / 60.0;
  const SpringBlock dx = springPositionJacobian(s, xa, xb), dv = springVelocityJacobian(s, xa, xb);
  const SpringBlock step = dv.combinedWith(h, dx, h * h);
  const Mat3 expected = h * dv.matrix() + h * h * dx.matrix();
  EXPECT_NEAR((step * p - expected * p).norm(), 0.0, 1e-14);
  EXPECT_NEAR((step.matrix() - expected).norm(), 0.0, 1e-14);
  EXPECT_NEAR((dx.matrix() - dx.matrix().transpose()).norm(), 0.0, 0.0);  // symmetric, as CG needs
}

TEST(SpringKernels, UnfoldedDistanceOfTwoRightTrianglesIsTheSquaresDiagonal) {
  // A: (p10, p11, p12) = (0,0), (1,0), (1,1) in panel A; B mirrored in its own panel, seam edge (0,0)-(0,1).
  const double d = unfoldedOppositeDistance(Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(1, 1), Vec2(0, 1), Vec2(0, 0));
  // p20 sits 1 off B's seam edge, level with p21; laid onto A's edge beyond it, p20' = (2, 0).
  EXPECT_NEAR(d, 2.0, 1e-12);
}

TEST(SpringKernels, UnfoldedDistanceIgnoresBsOrientationAndPlacement) {
  const Vec2 p10(0.2, 0.5), p11(1, 0), p12(1, 1);
  // B: an equilateral-ish triangle in any frame; rotate and translate it, the answer must not change.
  const Vec2 p21(3, 4), p22(3, 5), p20(3.7, 4.4);
  const double ref = unfoldedOppositeDistance(p10, p11, p12, p20, p21, p22);
  const Eigen::Rotation2Dd r(1.1);
  const Vec2 t(-7, 2);
  const double moved = unfoldedOppositeDistance(p10, p11, p12, r * p20 + t, r * p21 + t, r * p22 + t);
  EXPECT_NEAR(moved, ref, 1e-12);
  // Mirroring B (the other face up) gives the same unfolded triangle too.
  const auto mirror = [](const Vec2& p) { return Vec2(-p.x(), p.y()); };
  EXPECT_NEAR(unfoldedOppositeDistance(p10, p11, p12, mirror(p20), mirror(p21), mirror(p22)), ref, 1e-12);
  // p20' sits 0.7 beyond the edge at x = 1.7, 0.4 up: distance from p10.
  EXPECT_NEAR(ref, std::hypot(1.7 - 0.2, 0.4 - 0.5), 1e-12);
}

}  // namespace
}  // namespace seamster::sim
