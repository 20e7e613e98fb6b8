#include "placement_fit.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>

#include "seamster/pattern/panel_geometry.h"

namespace seamster::app {

RigidMotion bestRigidMotion(const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    a += from[i];
    b += to[i];
  }
  a /= static_cast<double>(from.size());
  b /= static_cast<double>(to.size());
  Mat3 covariance = Mat3::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) covariance += (from[i] - a) * (to[i] - b).transpose();
  const Eigen::JacobiSVD<Mat3> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // A reflection fits a mirrored panel as well as a rotation fits the real one: flip the weakest axis.
  Mat3 d = Mat3::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  RigidMotion m;
  m.rotation = svd.matrixV() * d * svd.matrixU().transpose();
  m.translation = b - m.rotation * a;
  return m;
}

Placement placementOf(const Mat3& rotation, const Vec3& translation_mm) {
  // R = Rz(γ)·Ry(β)·Rx(α): Eigen's (2, 1, 0) Euler angles come back as (γ, β, α).
  const Vec3 zyx = rotation.eulerAngles(2, 1, 0);
  Placement p;
  p.rotation_deg = Vec3(zyx[2], zyx[1], zyx[0]) * (180.0 / M_PI);
  p.translation_mm = translation_mm;
  return p;
}

Placement movedPlacement(const Placement& p, const RigidMotion& motion) {
  return placementOf(motion.rotation * rotationMatrix(p), motion.apply(p.translation_mm));
}

RigidMotion turnAboutVertical(const Vec3& pivot, double angle) {
  RigidMotion m;
  m.rotation = Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix();
  m.translation = pivot - m.rotation * pivot;
  return m;
}

}  // namespace seamster::app
