// Eigen aliases used across the core. Pattern space is 2D millimetres; simulation space is 3D metres.
#pragma once

#include <Eigen/Core>

namespace seamster {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

}  // namespace seamster
