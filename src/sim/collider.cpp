#include "seamster/sim/collider.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace seamster::sim {
namespace {

// A unit vector perpendicular to `axis`, for points lying exactly on an axis where the radial direction
// is undefined.
Vec3 anyPerpendicular(const Vec3& axis) {
  const Vec3 trial = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return axis.cross(trial).normalized();
}

class Plane final : public Collider {
 public:
  Plane(const Vec3& point, const Vec3& normal) : point_(point), normal_(normal.normalized()) {}
  SurfaceSample sample(const Vec3& p) const override { return {(p - point_).dot(normal_), normal_}; }

 private:
  Vec3 point_, normal_;
};

class Sphere final : public Collider {
 public:
  Sphere(const Vec3& centre, double radius) : centre_(centre), radius_(radius) {}
  SurfaceSample sample(const Vec3& p) const override {
    const Vec3 d = p - centre_;
    const double r = d.norm();
    return {r - radius_, r > 0.0 ? Vec3(d / r) : Vec3::UnitY()};
  }

 private:
  Vec3 centre_;
  double radius_;
};

// Signed distance of a capped cylinder in its (radial, axial) half-plane: the 2D box distance
// d = (ρ − R, |a| − H/2), sdf = min(max(dx, dy), 0) + |max(d, 0)| (Quílez's exact formula).
class Cylinder final : public Collider {
 public:
  Cylinder(const Vec3& centre, const Vec3& axis, double radius, double length)
      : centre_(centre), axis_(axis.normalized()), radius_(radius), halfLength_(0.5 * length) {}

  SurfaceSample sample(const Vec3& p) const override {
    const Vec3 d = p - centre_;
    const double a = d.dot(axis_);
    const Vec3 radialVec = d - a * axis_;
    const double rho = radialVec.norm();
    const Vec3 radialDir = rho > 1e-12 ? Vec3(radialVec / rho) : anyPerpendicular(axis_);
    const double dr = rho - radius_;
    if (halfLength_ <= 0.0) return {dr, radialDir};
    const double da = std::abs(a) - halfLength_;
    const Vec3 axialDir = a >= 0.0 ? axis_ : Vec3(-axis_);
    if (dr <= 0.0 && da <= 0.0)  // inside: the nearer of side and cap
      return dr > da ? SurfaceSample{dr, radialDir} : SurfaceSample{da, axialDir};
    const double er = std::max(dr, 0.0), ea = std::max(da, 0.0);
    const double dist = std::hypot(er, ea);
    return {dist, ((er * radialDir + ea * axialDir) / dist).normalized()};
  }

 private:
  Vec3 centre_, axis_;
  double radius_, halfLength_;
};

class Torus final : public Collider {
 public:
  Torus(const Vec3& centre, const Vec3& axis, double major, double minor)
      : centre_(centre), axis_(axis.normalized()), major_(major), minor_(minor) {}

  SurfaceSample sample(const Vec3& p) const override {
    const Vec3 d = p - centre_;
    const double a = d.dot(axis_);
    const Vec3 radialVec = d - a * axis_;
    const double rho = radialVec.norm();
    const Vec3 radialDir = rho > 1e-12 ? Vec3(radialVec / rho) : anyPerpendicular(axis_);
    const Vec3 toTube = d - major_ * radialDir;  // from the nearest point of the tube's centre circle
    const double r = toTube.norm();
    return {r - minor_, r > 1e-12 ? Vec3(toTube / r) : axis_};
  }

 private:
  Vec3 centre_, axis_;
  double major_, minor_;
};

}  // namespace

ColliderPtr makePlane(const Vec3& point, const Vec3& normal) { return std::make_shared<Plane>(point, normal); }
ColliderPtr makeSphere(const Vec3& centre, double radius) { return std::make_shared<Sphere>(centre, radius); }
ColliderPtr makeCylinder(const Vec3& centre, const Vec3& axis, double radius, double length) {
  return std::make_shared<Cylinder>(centre, axis, radius, length);
}
ColliderPtr makeTorus(const Vec3& centre, const Vec3& axis, double majorRadius, double minorRadius) {
  return std::make_shared<Torus>(centre, axis, majorRadius, minorRadius);
}

}  // namespace seamster::sim
